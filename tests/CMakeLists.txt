# SPDX-License-Identifier: BSD-3-Clause
include(GoogleTest)

add_executable(surge_tests
  test_kernels.cpp
  test_tait.cpp
  test_cell_list.cpp
  test_pair_terms.cpp
  test_pair_arithmetic.cpp
  test_ghosts.cpp
  test_scene_errors.cpp
  test_vtk_output.cpp
  test_runs.cpp
  test_dam_break_front.cpp
  test_measurements.cpp
  test_guard_rails.cpp
  test_stability.cpp
  test_modern_options.cpp
  test_particle_shifting.cpp
  test_wall_force_sensor.cpp
  test_checkpoint_resume.cpp
  test_device_pipeline.cpp
  test_pairwise_rates.cpp
  test_pair_run.cpp
  test_bad_input.cpp
  test_time_schemes.cpp
  test_verlet_lists.cpp
  test_neighbour_list.cpp
  test_surge_front.cpp
  test_gauge_reader.cpp
  test_guard_predicate.cpp
  test_profile.cpp
)
target_link_libraries(surge_tests PRIVATE surge_sph GTest::gtest_main VTK::CommonCore VTK::CommonDataModel VTK::IOXML)
target_include_directories(surge_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(surge_tests PRIVATE
  SURGE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  SURGE_TEST_OUTPUT="${CMAKE_CURRENT_BINARY_DIR}/output")
vtk_module_autoinit(TARGETS surge_tests MODULES VTK::CommonCore VTK::CommonDataModel VTK::IOXML)
# One CTest entry per test, so `ctest -j` spreads them over the cores.
gtest_discover_tests(surge_tests PROPERTIES ENVIRONMENT "OMP_NUM_THREADS=1" DISCOVERY_TIMEOUT 60)

# The interFoam reference cases (validation/openfoam_cases/tests): checkMesh on every case, the
# converter on stored function-object output, the x1 2D case end to end. Debian's python3 carries
# numpy and pytest (scripts/install-deps).
add_test(NAME openfoam_cases
  COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider validation/openfoam_cases/tests
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(openfoam_cases PROPERTIES TIMEOUT 900)

# The comparison package (compare/tests): alignment and metrics on synthetic series, readers on stored
# samples, plots and report.
add_test(NAME compare
  COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider compare/tests
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(compare PROPERTIES TIMEOUT 300)

# The command line with real signals (SIGTERM, SIGKILL) and --resume, and the exit code of bad input.
add_test(NAME cli_signals_and_exit_codes
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/signals_and_exit_codes.sh $<TARGET_FILE:surge> ${PROJECT_SOURCE_DIR}
          ${CMAKE_CURRENT_BINARY_DIR}/output/cli_signals)
set_tests_properties(cli_signals_and_exit_codes PROPERTIES TIMEOUT 300)

# The CUDA sources against the host (tests/cuda/): the pair terms compiled for the device
# (test_device_pairs.cu), and the CUDA backend's primitives with the cell list and ghosts built on them
# (test_device_primitives.cu); they skip without a GPU. --expt-relaxed-constexpr: Eigen's and
# std::array's constexpr functions in device code; 20012: Eigen's defaulted functions carry
# __host__ __device__, which nvcc ignores and warns about.
if(SURGE_CUDA)
  add_executable(surge_cuda_tests cuda/test_device_pairs.cu cuda/test_device_primitives.cu)
  target_include_directories(surge_cuda_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/sph)
  target_link_libraries(surge_cuda_tests PRIVATE surge_sph GTest::gtest_main CUDA::cudart)
  target_compile_options(surge_cuda_tests PRIVATE --extended-lambda --expt-relaxed-constexpr -diag-suppress=20012
    -Xcompiler=-fopenmp)
  add_test(NAME cuda_device COMMAND surge_cuda_tests)
  set_tests_properties(cuda_device PROPERTIES SKIP_REGULAR_EXPRESSION "\\[  SKIPPED \\]")
endif()
