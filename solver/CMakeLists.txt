# The SPH library, in three layers: particle and result files (io/), case files and the particles they
# build (case/), and the physics' backends with the run driver (the rest). The fuzzers link only the
# first two, so their sanitizer build compiles no stepper.
add_library(porosph_io STATIC
  io/atomic_file.cpp
  io/vtu.cpp
  io/pvd.cpp
  io/history.cpp
  io/particle_io.cpp
  io/line_probe.cpp
  io/checkpoint.cpp)
target_include_directories(porosph_io PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(porosph_io PUBLIC toml11::toml11 PRIVATE porosph_warnings)
target_compile_definitions(porosph_io PUBLIC TOML11_ERROR_MESSAGE_COLORIZED=false)

add_library(porosph_case STATIC
  case/toml_table.cpp
  case/case_reader.cpp
  case/multiphase_reader.cpp
  case/hydrostatic.cpp
  case/species_reader.cpp
  case/particle_builder.cpp)
target_link_libraries(porosph_case PUBLIC porosph_io PRIVATE porosph_warnings)

add_library(porosph_core STATIC
  run/progress.cpp
  run/signals.cpp
  run/simulation.cpp
  backends/backend_factory.cpp
  backends/cpu/cpu_backend.cpp
  backends/cpu/omp_stepper_2d_double.cpp
  backends/cpu/omp_stepper_3d_double.cpp
  backends/cpu/omp_stepper_2d_float.cpp
  backends/cpu/omp_stepper_3d_float.cpp)
find_package(Threads REQUIRED)
target_link_libraries(porosph_core PUBLIC porosph_case OpenMP::OpenMP_CXX Threads::Threads PRIVATE porosph_warnings)

if(POROSPH_HAVE_CUDA)
  # Same Stepper and functors as the CPU backend, compiled by nvcc.
  add_library(porosph_cuda STATIC backends/cuda/cuda_backend.cu)
  set_target_properties(porosph_cuda PROPERTIES CUDA_STANDARD 20 CUDA_STANDARD_REQUIRED ON
                                                 POSITION_INDEPENDENT_CODE ON)
  target_include_directories(porosph_cuda PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_options(porosph_cuda PRIVATE $<$<COMPILE_LANGUAGE:CUDA>:--use_fast_math -lineinfo>)
  target_link_libraries(porosph_cuda PUBLIC CUDA::cudart_static PRIVATE porosph_warnings)
  if(POROSPH_GPU_BATCHED_SWEEP)
    target_compile_definitions(porosph_cuda PRIVATE POROSPH_GPU_BATCHED_SWEEP=1)
  endif()
  if(POROSPH_GPU_ROW_MASK_SWEEP)
    target_compile_definitions(porosph_cuda PRIVATE POROSPH_GPU_ROW_MASK_SWEEP=1)
  endif()
  if(POROSPH_GPU_X_ORDER_SWEEP)
    target_compile_definitions(porosph_cuda PRIVATE POROSPH_GPU_X_ORDER_SWEEP=1)
  endif()
  target_link_libraries(porosph_core PUBLIC porosph_cuda)
else()
  target_sources(porosph_core PRIVATE backends/cuda/no_cuda.cpp)
endif()

add_executable(porosph app/main.cpp)
target_link_libraries(porosph PRIVATE porosph_core CLI11::CLI11 porosph_warnings)
target_compile_definitions(porosph PRIVATE POROSPH_VERSION="${PROJECT_VERSION}")
install(TARGETS porosph)
