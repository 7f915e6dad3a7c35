# The decoder as a WebAssembly module (wasm32-wasi, reactor), built from the very CMake
# definitions of the native build: format/ and codec/ are added as they are (encoder off),
# so their source lists stay theirs. Draco's decoder and zstd's decompressor are compiled in
# from Debian's source packages (tools/build_wasm.sh fetches them; never committed).
#   cmake -S codec/decoder/wasm -B build-wasm \
#     -DCMAKE_TOOLCHAIN_FILE=codec/decoder/wasm/wasi_toolchain.cmake \
#     -DSEMIWAVE_DRACO_SOURCE=... -DSEMIWAVE_ZSTD_SOURCE=...
cmake_minimum_required(VERSION 3.18)
project(semiwave_wasm C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
option(SEMIWAVE_WERROR "Treat compiler warnings as errors (our code only)" OFF)
set(SEMIWAVE_BUILD_ENCODER OFF)
set(SEMIWAVE_DRACO_SOURCE "" CACHE PATH "Draco 1.5.5 source tree (Debian's draco source package)")
set(SEMIWAVE_ZSTD_SOURCE "" CACHE PATH "zstd 1.5.4 source tree (Debian's libzstd source package)")

get_filename_component(SEMIWAVE_ROOT "${CMAKE_CURRENT_SOURCE_DIR}/../../.." ABSOLUTE)
include(${SEMIWAVE_ROOT}/cmake/SemiwaveModule.cmake)
# Same arithmetic as the native build (bit-identical output); no threads, no exceptions.
add_compile_options(-ffp-contract=off -fno-exceptions)
# simd128 runs the decoder's lanes two at a time (IEEE f64x2, the same bits); engines
# without WebAssembly SIMD (Safari before 16.4) cannot load such a module, so it is opt-in.
option(SEMIWAVE_WASM_SIMD "Build the module with WebAssembly SIMD (-msimd128)" OFF)
if(SEMIWAVE_WASM_SIMD)
  add_compile_options(-msimd128)
endif()
include_directories(${SEMIWAVE_ROOT})

include(${CMAKE_CURRENT_SOURCE_DIR}/third_party.cmake)  # draco::draco, zstd::libzstd_shared

add_subdirectory(${SEMIWAVE_ROOT}/format format)
add_subdirectory(${SEMIWAVE_ROOT}/codec codec)
target_compile_options(semiwave_decoder PRIVATE
                       -include ${CMAKE_CURRENT_SOURCE_DIR}/no_exceptions.h)

# The module: the C API of semiwave_decoder.h plus malloc/free for the JS side's buffers.
set(exports swv_limits_default swv_decoder_create swv_decoder_destroy swv_decoder_feed
    swv_decoder_finish swv_decoder_levels_ready swv_decoder_level_count
    swv_decoder_header_info swv_decoder_complete swv_decoder_mesh swv_decoder_mesh_double
    swv_decoder_predicted_mesh swv_decoder_predicted_mesh_double swv_decoder_error
    swv_decoder_error_message swv_decoder_error_name swv_decoder_region_index
    swv_decoder_region swv_decoder_indexed_chunk swv_decoder_skip_to swv_decoder_adaptive_mesh
    malloc free)
add_executable(semiwave_decoder_wasm ${CMAKE_CURRENT_SOURCE_DIR}/module.c
               ${CMAKE_CURRENT_SOURCE_DIR}/correctly_rounded_cos.c)
target_link_libraries(semiwave_decoder_wasm PRIVATE semiwave_decoder)
set_target_properties(semiwave_decoder_wasm PROPERTIES OUTPUT_NAME semiwave_decoder SUFFIX .wasm
                      LINKER_LANGUAGE CXX)
target_link_options(semiwave_decoder_wasm PRIVATE -mexec-model=reactor
                    -Wl,-z,stack-size=1048576 -Wl,--strip-debug)
foreach(symbol ${exports})
  target_link_options(semiwave_decoder_wasm PRIVATE -Wl,--export=${symbol})
endforeach()
