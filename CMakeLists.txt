cmake_minimum_required(VERSION 3.18)
project(semiwave VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(SEMIWAVE_WERROR "Treat compiler warnings as errors (CI turns this on)" OFF)
option(SEMIWAVE_BUILD_ENCODER "Build the encoder, the CLI and the tests (needs Eigen, OpenMesh, CGAL)" ON)
option(SEMIWAVE_BUILD_TESTS "Build the Catch2 tests" ON)
option(SEMIWAVE_FUZZ "Build libFuzzer targets (clang only)" OFF)
set(SEMIWAVE_SANITIZE "" CACHE STRING
    "Comma-separated sanitizers for every target, e.g. address,undefined (tools/sanitize_test.sh)")
if(SEMIWAVE_SANITIZE)
  add_compile_options(-fsanitize=${SEMIWAVE_SANITIZE} -fno-omit-frame-pointer
                      -fno-sanitize-recover=all)
  add_link_options(-fsanitize=${SEMIWAVE_SANITIZE})
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    add_compile_options(-Wno-maybe-uninitialized)  # GCC 12 false positives under ASan
  endif()
endif()
set(SEMIWAVE_DATA_DIR "$ENV{HOME}/.cache/semiwave/meshes" CACHE PATH
    "Folder holding the real test meshes (filled by tools/fetch_test_data.sh)")

include(cmake/SemiwaveModule.cmake)

# The encoder runs the decoder's reconstruction in its closed loop and both must agree bit
# for bit: no fused multiply-add contraction anywhere.
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  add_compile_options(-ffp-contract=off)
endif()

# The decoder side needs only Draco, zstd and the standard library.
find_package(draco CONFIG REQUIRED)
find_package(zstd CONFIG REQUIRED)

add_subdirectory(format)
add_subdirectory(codec)
add_subdirectory(tools/examples)  # decode_example.c: the decoder from C, alone
include(cmake/SemiwaveInstall.cmake)  # cmake --install: the decoder, find_package, pkg-config
if(SEMIWAVE_FUZZ)
  add_subdirectory(tools/fuzz)  # libFuzzer targets over the decoder (tools/fuzz.sh)
endif()
if(SEMIWAVE_BUILD_ENCODER)
  add_subdirectory(tools)
  if(SEMIWAVE_BUILD_TESTS)
    enable_testing()
    add_subdirectory(tests)
  endif()
endif()
