# `cmake --install BUILD [--prefix DIR]`: the decoder library for embedding, the CMake way
# and the pkg-config way. Installs the static libraries semiwave_decoder, semiwave_common and
# semiwave_format, the C API and its C++ wrapper under include/semiwave/, a CMake package
#   find_package(Semiwave)  ->  Semiwave::decoder  (pulls draco and zstd through their own
#                                                   CMake packages)
# and semiwave.pc (pkg-config --cflags --libs semiwave). Nothing of the encoder.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(semiwave_cmake_dir "${CMAKE_INSTALL_LIBDIR}/cmake/Semiwave")
set(semiwave_include_dir "${CMAKE_INSTALL_INCLUDEDIR}/semiwave")
foreach(lib decoder common format)
  set_target_properties(semiwave_${lib} PROPERTIES EXPORT_NAME ${lib})
endforeach()
target_include_directories(semiwave_decoder INTERFACE
                           $<INSTALL_INTERFACE:${semiwave_include_dir}>)
install(TARGETS semiwave_decoder semiwave_common semiwave_format EXPORT SemiwaveTargets
        ARCHIVE DESTINATION "${CMAKE_INSTALL_LIBDIR}")
install(FILES "${PROJECT_SOURCE_DIR}/codec/decoder/semiwave_decoder.h"
              "${PROJECT_SOURCE_DIR}/codec/decoder/semiwave_decoder.hpp"
        DESTINATION "${semiwave_include_dir}/codec/decoder")
install(EXPORT SemiwaveTargets NAMESPACE Semiwave:: DESTINATION "${semiwave_cmake_dir}")

configure_package_config_file("${CMAKE_CURRENT_LIST_DIR}/SemiwaveConfig.cmake.in"
  "${PROJECT_BINARY_DIR}/SemiwaveConfig.cmake" INSTALL_DESTINATION "${semiwave_cmake_dir}")
write_basic_package_version_file("${PROJECT_BINARY_DIR}/SemiwaveConfigVersion.cmake"
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMajorVersion)
install(FILES "${PROJECT_BINARY_DIR}/SemiwaveConfig.cmake"
              "${PROJECT_BINARY_DIR}/SemiwaveConfigVersion.cmake"
        DESTINATION "${semiwave_cmake_dir}")

# The .pc file finds its prefix from its own place, so any --prefix works.
file(RELATIVE_PATH semiwave_pc_prefix "/prefix/${CMAKE_INSTALL_LIBDIR}/pkgconfig" "/prefix")
configure_file("${CMAKE_CURRENT_LIST_DIR}/semiwave.pc.in" "${PROJECT_BINARY_DIR}/semiwave.pc" @ONLY)
install(FILES "${PROJECT_BINARY_DIR}/semiwave.pc" DESTINATION "${CMAKE_INSTALL_LIBDIR}/pkgconfig")
