# A C program using only the decoder library: proof that viewers can embed it without the
# encoder's dependencies. Built in every configuration, including -DSEMIWAVE_BUILD_ENCODER=OFF.
add_executable(decode_example decode_example.c)
target_link_libraries(decode_example PRIVATE semiwave_decoder)
if(CMAKE_C_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(decode_example PRIVATE -Wall -Wextra -Wpedantic
                         $<$<BOOL:${SEMIWAVE_WERROR}>:-Werror>)
endif()

# The native side of the WebAssembly tests and benchmarks (tests/wasm, tools/viewer_test.sh,
# tools/bench_wasm.sh): level hashes, the C library's messages, decode timings.
add_executable(native_decode native_decode.c)
target_link_libraries(native_decode PRIVATE semiwave_decoder)
if(CMAKE_C_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(native_decode PRIVATE -Wall -Wextra -Wpedantic
                         $<$<BOOL:${SEMIWAVE_WERROR}>:-Werror>)
endif()

# The check that the decoder-only configuration builds and links (configures the project in a
# temporary directory with the encoder off; see check_decoder_only.cmake).
if(SEMIWAVE_BUILD_ENCODER AND SEMIWAVE_BUILD_TESTS)
  enable_testing()
  add_test(NAME decoder_only_build
           COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                   -DBINARY_DIR=${CMAKE_CURRENT_BINARY_DIR}/decoder-only
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/check_decoder_only.cmake)
  set_tests_properties(decoder_only_build PROPERTIES TIMEOUT 900)
endif()
