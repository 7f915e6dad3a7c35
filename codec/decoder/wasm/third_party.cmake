# zstd's decompressor and Draco's mesh decoder as wasm static libraries, under the target
# names the native build gets from find_package (draco::draco, zstd::libzstd_shared), so
# codec/CMakeLists.txt links them unchanged. Only the decoding halves are compiled.
if(NOT EXISTS "${SEMIWAVE_ZSTD_SOURCE}/lib/zstd.h" OR
   NOT EXISTS "${SEMIWAVE_DRACO_SOURCE}/src/draco/compression/decode.h")
  message(FATAL_ERROR "set SEMIWAVE_ZSTD_SOURCE and SEMIWAVE_DRACO_SOURCE (tools/build_wasm.sh)")
endif()

# zstd: common + decompress, no threads (pool.c, threading.c) and no x86 assembly.
file(GLOB zstd_sources "${SEMIWAVE_ZSTD_SOURCE}/lib/common/*.c"
     "${SEMIWAVE_ZSTD_SOURCE}/lib/decompress/*.c")
list(FILTER zstd_sources EXCLUDE REGEX "/(pool|threading)\\.c$")
add_library(zstd_wasm STATIC ${zstd_sources})
target_include_directories(zstd_wasm SYSTEM PUBLIC "${SEMIWAVE_ZSTD_SOURCE}/lib")
target_compile_definitions(zstd_wasm PRIVATE ZSTD_DISABLE_ASM ZSTD_MULTITHREAD=0
                           ZSTD_LEGACY_SUPPORT=0)
add_library(zstd::libzstd_shared ALIAS zstd_wasm)

# Draco: every library source that is not an encoder, a test, I/O or a tool. The feature
# set is the native package's (draco_features.h) less the transcoder, which only adds
# scene and material types the base mesh does not use.
set(draco_src "${SEMIWAVE_DRACO_SOURCE}/src")
file(GLOB_RECURSE draco_sources "${draco_src}/draco/*.cc")
list(FILTER draco_sources EXCLUDE REGEX
     "_test(_utils)?\\.cc$|/(io|tools|javascript|maya|unity|animation|scene|material|texture)/|encod")
set(draco_generated "${CMAKE_CURRENT_BINARY_DIR}/draco_generated")
# Written through configure_file so that a reconfigure leaves its timestamp (and Draco's
# objects) alone when nothing changed.
file(WRITE "${draco_generated}/draco_features.h.new"
     "#ifndef DRACO_FEATURES_H_\n#define DRACO_FEATURES_H_\n"
     "#define DRACO_POINT_CLOUD_COMPRESSION_SUPPORTED\n#define DRACO_MESH_COMPRESSION_SUPPORTED\n"
     "#define DRACO_NORMAL_ENCODING_SUPPORTED\n#define DRACO_STANDARD_EDGEBREAKER_SUPPORTED\n"
     "#define DRACO_PREDICTIVE_EDGEBREAKER_SUPPORTED\n"
     "#define DRACO_BACKWARDS_COMPATIBILITY_SUPPORTED\n"
     "#define DRACO_ATTRIBUTE_INDICES_DEDUPLICATION_SUPPORTED\n"
     "#define DRACO_ATTRIBUTE_VALUES_DEDUPLICATION_SUPPORTED\n#endif\n")
configure_file("${draco_generated}/draco_features.h.new" "${draco_generated}/draco/draco_features.h"
               COPYONLY)
add_library(draco_wasm STATIC ${draco_sources})
target_include_directories(draco_wasm SYSTEM PUBLIC "${draco_src}" "${draco_generated}")
target_compile_options(draco_wasm PRIVATE -w)  # third-party code: its warnings are not ours
add_library(draco::draco ALIAS draco_wasm)
