cmake_minimum_required(VERSION 3.25)
project(PoroSPH VERSION 0.1.0 DESCRIPTION "Pore-scale multiphase flow and transport with SPH" LANGUAGES CXX)

option(POROSPH_ENABLE_CUDA "Build the CUDA backend when nvcc is found" ON)
option(POROSPH_BUILD_TESTS "Build the test suite" ON)
option(POROSPH_BUILD_BENCH "Build the benchmarks" ON)
option(POROSPH_ENABLE_GMSH "Build porosph-mesh when gmsh's C++ API is found" ON)
set(POROSPH_CUDA_ARCHITECTURES "90" CACHE STRING "GPU architectures for the CUDA backend (90: H100/H200)")
# Loops kept for comparison, compiled into the CUDA sweeps only on request; each was timed slower than
# the default build's on a GPU (bench/README.md).
option(POROSPH_GPU_X_ORDER_SWEEP "CUDA 2D sweeps can walk x-ordered rows too (--x-order; neighbour_loop.hpp)" OFF)
option(POROSPH_GPU_ROW_MASK_SWEEP "CUDA sweeps can test rows into bit masks before summing (--row-masks)" OFF)
option(POROSPH_GPU_BATCHED_SWEEP
       "CUDA fluid and wall sweeps batch each warp's accepted pairs (neighbours/batched_neighbour_loop.hpp)" OFF)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

set(POROSPH_HAVE_CUDA OFF)
if(POROSPH_ENABLE_CUDA)
  if(NOT CMAKE_CUDA_COMPILER AND EXISTS /usr/local/cuda/bin/nvcc)
    set(CMAKE_CUDA_COMPILER /usr/local/cuda/bin/nvcc)
  endif()
  include(CheckLanguage)
  check_language(CUDA)
  if(CMAKE_CUDA_COMPILER)
    set(CMAKE_CUDA_ARCHITECTURES ${POROSPH_CUDA_ARCHITECTURES})
    enable_language(CUDA)
    # CMake 3.25 does not know nvcc's C++20 flag; teach it (newer CMake sets these itself).
    if(NOT CMAKE_CUDA20_STANDARD_COMPILE_OPTION)
      set(CMAKE_CUDA20_STANDARD_COMPILE_OPTION "-std=c++20")
      set(CMAKE_CUDA20_EXTENSION_COMPILE_OPTION "-std=c++20")
    endif()
    find_package(CUDAToolkit REQUIRED)
    set(POROSPH_HAVE_CUDA ON)
  else()
    message(STATUS "PoroSPH: nvcc not found, building without the CUDA backend")
  endif()
endif()
message(STATUS "PoroSPH: CUDA backend ${POROSPH_HAVE_CUDA}")

find_package(OpenMP REQUIRED)
find_package(toml11 REQUIRED)
find_package(CLI11 REQUIRED)

# Warnings for our own targets only.
add_library(porosph_warnings INTERFACE)
target_compile_options(porosph_warnings INTERFACE
  $<$<COMPILE_LANGUAGE:CXX>:-Wall -Wextra -Wpedantic>
  $<$<COMPILE_LANGUAGE:CUDA>:-Xcompiler=-Wall,-Wextra>)

add_subdirectory(solver)
add_subdirectory(meshing)  # sets POROSPH_HAVE_GMSH
add_subdirectory(foamTools)

option(POROSPH_BUILD_FUZZERS "Build the libFuzzer targets (clang; see setup/fuzz.sh)" OFF)
if(POROSPH_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(POROSPH_BUILD_FUZZERS)
  add_subdirectory(tests/fuzz)
endif()
if(POROSPH_BUILD_BENCH)
  add_subdirectory(bench)
endif()
