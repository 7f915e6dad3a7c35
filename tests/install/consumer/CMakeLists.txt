# A project outside the tree that embeds the installed decoder (tests/install/check_install.cmake):
# tools/examples/decode_example.c built against find_package(Semiwave) alone.
cmake_minimum_required(VERSION 3.18)
project(semiwave_consumer C CXX)
find_package(Semiwave 0.1 REQUIRED)
add_executable(decode_example "${EXAMPLE_SOURCE}")
target_link_libraries(decode_example PRIVATE Semiwave::decoder)
