# Decoder side: standard library, Draco and zstd only, so viewers can embed it cheaply.
semiwave_module(semiwave_common common)
# The decoder's lane loops vectorize their square roots only without errno (same values).
set_source_files_properties(common/lattice_vertex_batch.cpp PROPERTIES
                            COMPILE_OPTIONS -fno-math-errno)
semiwave_module(semiwave_decoder decoder
  DEPS semiwave_common semiwave_format draco::draco zstd::libzstd_shared)

if(NOT SEMIWAVE_BUILD_ENCODER)
  return()
endif()

# Encoder side: one static library per stage (see cmake/SemiwaveModule.cmake).
find_package(Eigen3 3.3 CONFIG REQUIRED)
find_package(OpenMesh CONFIG REQUIRED)
find_package(CGAL CONFIG REQUIRED)
find_package(TinyGLTF CONFIG REQUIRED)  # glTF 2.0 / GLB input and output (libtinygltf-dev)

semiwave_module(semiwave_mesh encoder/mesh DEPS semiwave_common
  PRIVATE_DEPS CGAL::CGAL TinyGLTF::TinyGLTF)
semiwave_module(semiwave_param encoder/param DEPS semiwave_common Eigen3::Eigen)
semiwave_module(semiwave_tiling encoder/tiling DEPS semiwave_common semiwave_mesh
  PRIVATE_DEPS OpenMeshCore OpenMeshTools)
semiwave_module(semiwave_base_domain encoder/base_domain
  DEPS semiwave_common semiwave_mesh semiwave_param semiwave_tiling Eigen3::Eigen)
semiwave_module(semiwave_remesh encoder/remesh
  DEPS semiwave_common semiwave_mesh semiwave_param semiwave_base_domain Eigen3::Eigen)
semiwave_module(semiwave_metric encoder/metric DEPS semiwave_common PRIVATE_DEPS CGAL::CGAL)
semiwave_module(semiwave_wavelet encoder/wavelet DEPS semiwave_common semiwave_decoder)
semiwave_module(semiwave_stream encoder/stream
  DEPS semiwave_common semiwave_format semiwave_decoder semiwave_wavelet semiwave_mesh
       semiwave_base_domain semiwave_remesh semiwave_metric draco::draco zstd::libzstd_shared)

# Rate-distortion suite and its baselines (Draco, simplify + Draco, Draco LOD chain).
find_package(meshoptimizer CONFIG REQUIRED)
semiwave_module(semiwave_rd encoder/rd DEPS semiwave_common semiwave_metric semiwave_stream
  semiwave_decoder draco::draco
  PRIVATE_DEPS meshoptimizer::meshoptimizer OpenMeshCore OpenMeshTools)

# Everything the encoder has, for the CLI and the tests.
add_library(semiwave_encoder INTERFACE)
foreach(lib semiwave_mesh semiwave_param semiwave_tiling semiwave_base_domain semiwave_remesh semiwave_metric semiwave_rd
            semiwave_wavelet semiwave_stream)
  if(TARGET ${lib})
    target_link_libraries(semiwave_encoder INTERFACE ${lib})
  endif()
endforeach()
