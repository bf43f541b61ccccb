# SPDX-License-Identifier: BSD-3-Clause
cmake_minimum_required(VERSION 3.20)
project(surge VERSION 0.1.0 DESCRIPTION "Weakly compressible SPH for free-surface flows" LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")

# Target instruction set: x86-64-v3 (AVX2, FMA, BMI2: x86 servers and desktops since about 2015) when the
# building machine has it, else the compiler's baseline; SURGE_MARCH=native or "" to choose. Results stay
# bit-identical across these choices: -ffp-contract=off keeps a*b+c two roundings (no fused multiply-add)
# and nothing here reassociates; -fno-math-errno only lets sqrt inline (the guard rails test values,
# never errno); -fno-trapping-math lets GCC turn conditional contributions (select(c, a, b) in the pair
# terms) into blends instead of branches, since nothing here traps on floating-point exceptions (the values
# are IEEE's either way). Global fast-math is not used: it would remove the NaN checks.
include(CheckCXXSourceRuns)
set(CMAKE_REQUIRED_FLAGS "-march=x86-64-v3")
check_cxx_source_runs("int main() { return __builtin_cpu_supports(\"avx2\") && __builtin_cpu_supports(\"fma\") ? 0 : 1; }"
  SURGE_HOST_HAS_X86_64_V3)
unset(CMAKE_REQUIRED_FLAGS)
if(SURGE_HOST_HAS_X86_64_V3)
  set(SURGE_MARCH "x86-64-v3" CACHE STRING "-march for the engine (empty: the compiler's baseline)")
else()
  set(SURGE_MARCH "" CACHE STRING "-march for the engine (empty: the compiler's baseline)")
endif()
if(SURGE_MARCH)
  add_compile_options($<$<COMPILE_LANGUAGE:CXX>:-march=${SURGE_MARCH}>)
endif()
add_compile_options($<$<COMPILE_LANGUAGE:CXX>:-ffp-contract=off> $<$<COMPILE_LANGUAGE:CXX>:-fno-math-errno>
                    $<$<COMPILE_LANGUAGE:CXX>:-fno-trapping-math>)
message(STATUS "surge: -march=${SURGE_MARCH} -ffp-contract=off -fno-math-errno -fno-trapping-math")

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(VTK 9 REQUIRED COMPONENTS CommonCore CommonDataModel IOXML)
find_package(tomlplusplus REQUIRED)
find_package(CLI11 REQUIRED)
find_package(OpenMP REQUIRED)

# The CUDA sources (issue 14): off by default, so neither the build nor `make test` needs nvcc or a GPU.
# `make` turns it on where nvcc is on PATH, so the device code is compiled wherever it can be; its
# tests skip, saying so, on a machine without a GPU. Architectures: A100 (80) and H100 / H200 (90).
option(SURGE_CUDA "Build the CUDA sources (needs nvcc)" OFF)
if(SURGE_CUDA)
  if(NOT DEFINED CMAKE_CUDA_ARCHITECTURES)
    set(CMAKE_CUDA_ARCHITECTURES 80 90)
  endif()
  enable_language(CUDA)
  # CMake 3.25 does not know nvcc 13's C++20 flag; tell it.
  set(CMAKE_CUDA20_STANDARD_COMPILE_OPTION "-std=c++20")
  set(CMAKE_CUDA20_EXTENSION_COMPILE_OPTION "-std=c++20")
  set(CMAKE_CUDA_STANDARD 20)
  find_package(CUDAToolkit REQUIRED)
  message(STATUS "surge: CUDA ${CMAKE_CUDA_COMPILER_VERSION}, architectures ${CMAKE_CUDA_ARCHITECTURES}")
endif()

add_subdirectory(sph)
add_subdirectory(bench)

enable_testing()
find_package(GTest REQUIRED)
add_subdirectory(tests)
