# Helpers shared by every target of the project.
#
# semiwave_warnings(target): the project's warning set, errors under SEMIWAVE_WERROR.
# semiwave_module(NAME dir DEPS ...): a static library from every .cpp directly in `dir`;
#   every dependency must already be a target.
#   Each module is its own library so that one module's work in progress cannot break
#   another's build, and so that the decoder side never links encoder-only dependencies.
# semiwave_test(NAME dir DEPS ...): a Catch2 executable from every .cpp in `dir`, one ctest.

function(semiwave_warnings target)
  if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow
                                             -Wnon-virtual-dtor -Wcast-align -Wunused
                                             -Woverloaded-virtual)
    if(SEMIWAVE_WERROR)
      target_compile_options(${target} PRIVATE -Werror)
    endif()
  endif()
endfunction()

function(semiwave_module name dir)
  cmake_parse_arguments(ARG "" "" "DEPS;PRIVATE_DEPS" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS "${dir}/*.cpp" "${dir}/*.c")
  if(NOT sources)
    message(FATAL_ERROR "module ${name}: no sources in ${dir}")
  endif()
  # Modules are defined in dependency order: a dependency that is not a target yet would
  # otherwise be taken for a plain library name and fail only at link time.
  foreach(dep ${ARG_DEPS})
    if(NOT TARGET ${dep})
      message(FATAL_ERROR "module ${name}: dependency ${dep} is not defined (yet)")
    endif()
  endforeach()
  add_library(${name} STATIC ${sources})
  target_include_directories(${name} PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
  target_link_libraries(${name} PUBLIC ${ARG_DEPS} PRIVATE ${ARG_PRIVATE_DEPS})
  set_target_properties(${name} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  semiwave_warnings(${name})
endfunction()

function(semiwave_test name dir)
  cmake_parse_arguments(ARG "" "" "DEPS" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS "${dir}/*.cpp")
  if(NOT sources)
    return()
  endif()
  add_executable(${name} ${sources})
  foreach(dep ${ARG_DEPS})
    if(NOT TARGET ${dep})
      return()  # the module under test is not written yet
    endif()
  endforeach()
  target_link_libraries(${name} PRIVATE semiwave_test_support ${ARG_DEPS})
  semiwave_warnings(${name})
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES
    ENVIRONMENT "SEMIWAVE_DATA_DIR=${SEMIWAVE_DATA_DIR};SEMIWAVE_CLI=$<TARGET_FILE:semiwave>;SEMIWAVE_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
endfunction()
