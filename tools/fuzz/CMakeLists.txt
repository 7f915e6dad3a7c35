# libFuzzer targets (clang; configured by tools/fuzz.sh with
# -DSEMIWAVE_SANITIZE=fuzzer-no-link,address,undefined so the libraries are instrumented).
add_executable(fuzz_decoder fuzz_decoder.cpp)
target_link_libraries(fuzz_decoder PRIVATE semiwave_decoder)
target_compile_options(fuzz_decoder PRIVATE -fsanitize=fuzzer)
target_link_options(fuzz_decoder PRIVATE -fsanitize=fuzzer)
