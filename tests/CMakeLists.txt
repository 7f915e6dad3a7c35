find_package(Catch2 2 CONFIG REQUIRED)

# Shared by every test executable: Catch2's main, procedural meshes, real-mesh paths.
file(GLOB support_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/support/*.cpp")
add_library(semiwave_test_support STATIC ${support_sources})
target_link_libraries(semiwave_test_support PUBLIC Catch2::Catch2 semiwave_common semiwave_mesh)
target_include_directories(semiwave_test_support PUBLIC ${PROJECT_SOURCE_DIR})
semiwave_warnings(semiwave_test_support)

# One executable per source folder, mirroring the tree.
semiwave_test(test_common codec/common DEPS semiwave_common)
semiwave_test(test_format format DEPS semiwave_format)
semiwave_test(test_decoder codec/decoder DEPS semiwave_decoder)
semiwave_test(test_mesh codec/encoder/mesh DEPS semiwave_mesh)
semiwave_test(test_param codec/encoder/param DEPS semiwave_param)
semiwave_test(test_tiling codec/encoder/tiling DEPS semiwave_tiling semiwave_mesh)
semiwave_test(test_base_domain codec/encoder/base_domain DEPS semiwave_base_domain semiwave_mesh)
semiwave_test(test_remesh codec/encoder/remesh DEPS semiwave_remesh semiwave_metric semiwave_mesh)
semiwave_test(test_metric codec/encoder/metric DEPS semiwave_metric)
semiwave_test(test_wavelet codec/encoder/wavelet DEPS semiwave_wavelet semiwave_mesh semiwave_remesh)
semiwave_test(test_stream codec/encoder/stream DEPS semiwave_stream semiwave_decoder semiwave_mesh)
find_package(nlohmann_json CONFIG REQUIRED)  # test_tools parses `semiwave info --json`
# test_rd parses `semiwave rd --json` (Semiwave against the baselines).
semiwave_test(test_rd codec/encoder/rd DEPS semiwave_rd semiwave_mesh nlohmann_json::nlohmann_json)
semiwave_test(test_tools tools DEPS semiwave_mesh nlohmann_json::nlohmann_json)

# The installed decoder alone (cmake --install; find_package(Semiwave) and pkg-config).
add_test(NAME install_tree_example
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DBUILD_DIR=${PROJECT_BINARY_DIR}
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install_tree
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/install/check_install.cmake)
set_tests_properties(install_tree_example PROPERTIES TIMEOUT 300)

# The WebAssembly decoder in Node, bit for bit against native_decode (tests/wasm).
add_test(NAME wasm_decoder_node
         COMMAND ${PROJECT_SOURCE_DIR}/tests/wasm/run_node_tests.sh ${PROJECT_SOURCE_DIR}/build-wasm
                 $<TARGET_FILE:native_decode>)
set_tests_properties(wasm_decoder_node PROPERTIES TIMEOUT 900 SKIP_RETURN_CODE 77)

# glibc's cos is correctly rounded where the wasm module's is (tests/wasm/cos_check.c).
find_library(SEMIWAVE_MPFR mpfr)
find_library(SEMIWAVE_GMP gmp)
if(SEMIWAVE_MPFR AND SEMIWAVE_GMP)
  add_executable(wasm_cos_check wasm/cos_check.c)
  target_link_libraries(wasm_cos_check PRIVATE ${SEMIWAVE_MPFR} ${SEMIWAVE_GMP} m)
  target_compile_options(wasm_cos_check PRIVATE -fno-builtin -Wall -Wextra
                         $<$<BOOL:${SEMIWAVE_WERROR}>:-Werror>)
  add_test(NAME wasm_cos_agreement COMMAND wasm_cos_check)
endif()
