# ctest decoder_only_build: configure the project with the encoder off, build the C example
# against semiwave_decoder alone, check its link line has no encoder-only library, and run it
# on a golden stream. Arguments: -DSOURCE_DIR=... -DBINARY_DIR=...
file(REMOVE_RECURSE "${BINARY_DIR}")
execute_process(COMMAND "${CMAKE_COMMAND}" -S "${SOURCE_DIR}" -B "${BINARY_DIR}"
                        -DCMAKE_BUILD_TYPE=Release -DSEMIWAVE_BUILD_ENCODER=OFF -DSEMIWAVE_WERROR=ON
                RESULT_VARIABLE rc OUTPUT_QUIET)
if(rc)
  message(FATAL_ERROR "configuring with SEMIWAVE_BUILD_ENCODER=OFF failed")
endif()
execute_process(COMMAND "${CMAKE_COMMAND}" --build "${BINARY_DIR}" --target decode_example -j 2
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
if(rc)
  message(FATAL_ERROR "building decode_example failed:\n${out}")
endif()
file(GLOB_RECURSE link_files "${BINARY_DIR}/tools/examples/*link.txt")
foreach(f ${link_files})
  file(READ "${f}" line)
  string(TOLOWER "${line}" line)
  foreach(bad eigen openmesh cgal gmp mpfr catch2 semiwave_stream semiwave_wavelet semiwave_mesh)
    if(line MATCHES "${bad}")
      message(FATAL_ERROR "decode_example links '${bad}': ${line}")
    endif()
  endforeach()
endforeach()
file(READ "${BINARY_DIR}/CMakeCache.txt" cache)
foreach(bad Eigen3_DIR OpenMesh_DIR CGAL_DIR)
  if(cache MATCHES "${bad}:PATH=/")
    message(FATAL_ERROR "the decoder-only configuration looked for ${bad}")
  endif()
endforeach()
execute_process(COMMAND "${BINARY_DIR}/tools/examples/decode_example"
                        "${SOURCE_DIR}/tests/codec/decoder/golden/ico_loop_j3.swv"
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
message("${out}")
if(rc OR NOT out MATCHES "levels ready: 4 of 4" OR NOT out MATCHES "level 3 ready: 642 vertices, 1280 triangles")
  message(FATAL_ERROR "decode_example failed (${rc}):\n${out}${err}")
endif()
