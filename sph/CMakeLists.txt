# SPDX-License-Identifier: BSD-3-Clause
configure_file(core/surge_version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/surge_version.hpp)

add_library(surge_sph
  boundaries/dummy_particles.cpp
  boundaries/wall_geometry.cpp
  device/device_physics.cpp
  io/build_id.cpp
  io/checkpoint.cpp
  io/csv_series.cpp
  io/output_folder.cpp
  io/run_record.cpp
  io/vtk_series.cpp
  scene/geometry_checks.cpp
  scene/sensor_face.cpp
  scene/read_scene.cpp
  scene/table_reader.cpp
  solver/initial_state.cpp
  solver/resource_check.cpp
  solver/resume.cpp
  solver/run_on_device.cpp
  solver/run_scene.cpp
  solver/run_scene_2d.cpp
  solver/run_scene_3d.cpp
  solver/startup_checks.cpp
)
# The device pipeline for CUDA (issue 14), or the file that says this build has none.
if(SURGE_CUDA)
  # One file per physics and dimension, so that they compile in parallel.
  target_sources(surge_sph PRIVATE device/cuda_runtime_info.cu device/make_cuda_pipeline_baseline_2d.cu
    device/make_cuda_pipeline_baseline_3d.cu device/make_cuda_pipeline_modern_2d.cu device/make_cuda_pipeline_modern_3d.cu)
  target_compile_definitions(surge_sph PUBLIC SURGE_CUDA=1)
  # nvcc passes the OpenMP flag on to the host compiler for the host code it includes.
  target_compile_options(surge_sph PRIVATE $<$<COMPILE_LANGUAGE:CUDA>:--extended-lambda --expt-relaxed-constexpr
    -diag-suppress=20012 -Xcompiler=-fopenmp>)
  target_link_libraries(surge_sph PUBLIC CUDA::cudart)
else()
  target_sources(surge_sph PRIVATE device/cuda_unavailable.cpp)
endif()
target_include_directories(surge_sph PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/generated)
# -Wno-restrict: GCC 12 reports a false overlap in std::string concatenation (GCC bug 105329).
target_compile_options(surge_sph PUBLIC -Wall -Wextra $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict>)
target_link_libraries(surge_sph PUBLIC Eigen3::Eigen tomlplusplus::tomlplusplus OpenMP::OpenMP_CXX
  PRIVATE VTK::CommonCore VTK::CommonDataModel VTK::IOXML)
vtk_module_autoinit(TARGETS surge_sph MODULES VTK::CommonCore VTK::CommonDataModel VTK::IOXML)

add_executable(surge app/main.cpp app/stop_signals.cpp)
target_link_libraries(surge PRIVATE surge_sph CLI11::CLI11)
