# ctest install_tree_example: `cmake --install` the build into a fresh prefix, then build
# tools/examples/decode_example.c against the installed tree only, twice: as a CMake project
# (find_package(Semiwave), Semiwave::decoder) and with pkg-config's flags; run both on a
# golden stream. Arguments: -DSOURCE_DIR=... -DBUILD_DIR=... -DWORK_DIR=...
file(REMOVE_RECURSE "${WORK_DIR}")
set(prefix "${WORK_DIR}/prefix")
set(example "${SOURCE_DIR}/tools/examples/decode_example.c")
set(stream "${SOURCE_DIR}/tests/codec/decoder/golden/ico_loop_j3.swv")

function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(rc)
    string(REPLACE ";" " " command "${ARGN}")
    message(FATAL_ERROR "${command} failed (${rc}):\n${out}${err}")
  endif()
  set(out "${out}" PARENT_SCOPE)
endfunction()

function(check_decodes binary)
  run("${binary}" "${stream}")
  if(NOT out MATCHES "levels ready: 4 of 4" OR NOT out MATCHES "level 3 ready: 642 vertices")
    message(FATAL_ERROR "${binary}: unexpected output:\n${out}")
  endif()
endfunction()

run("${CMAKE_COMMAND}" --install "${BUILD_DIR}" --prefix "${prefix}")
file(GLOB_RECURSE installed RELATIVE "${prefix}" "${prefix}/*")
message("installed: ${installed}")
foreach(bad semiwave_stream semiwave_mesh semiwave_wavelet stream_decoder.h)
  if(installed MATCHES "${bad}")
    message(FATAL_ERROR "the install holds ${bad}")
  endif()
endforeach()

# 1. CMake: the consumer project sees only the prefix (and the system's draco and zstd).
run("${CMAKE_COMMAND}" -S "${SOURCE_DIR}/tests/install/consumer" -B "${WORK_DIR}/consumer"
    -DCMAKE_BUILD_TYPE=Release "-DCMAKE_PREFIX_PATH=${prefix}" "-DEXAMPLE_SOURCE=${example}")
run("${CMAKE_COMMAND}" --build "${WORK_DIR}/consumer")
file(GLOB_RECURSE flags "${WORK_DIR}/consumer/*flags.make")
file(READ "${flags}" flags_text)
if(flags_text MATCHES "${SOURCE_DIR}/codec" OR NOT flags_text MATCHES "${prefix}/include/semiwave")
  message(FATAL_ERROR "the consumer's include path is not the installed tree:\n${flags_text}")
endif()
check_decodes("${WORK_DIR}/consumer/decode_example")

# 2. pkg-config.
file(GLOB_RECURSE pc_file "${prefix}/*/semiwave.pc")
get_filename_component(pc_dir "${pc_file}" DIRECTORY)
set(ENV{PKG_CONFIG_PATH} "${pc_dir}")
run(pkg-config --cflags --libs semiwave)
string(STRIP "${out}" pc_flags)
separate_arguments(pc_flags UNIX_COMMAND "${pc_flags}")
run(cc "${example}" -o "${WORK_DIR}/decode_example_pc" ${pc_flags})
check_decodes("${WORK_DIR}/decode_example_pc")
message("install_tree_example: find_package and pkg-config builds both decode ${stream}")
