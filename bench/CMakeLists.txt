# porosph-bench: times a case's steps (total and per stage) on one backend.
add_executable(porosph-bench sph_bench.cpp)
target_link_libraries(porosph-bench PRIVATE porosph_core CLI11::CLI11 porosph_warnings)

if(POROSPH_HAVE_CUDA)
  add_executable(gpu-roofline gpu_roofline.cu)
  set_target_properties(gpu-roofline PROPERTIES CUDA_STANDARD 20)
  target_link_libraries(gpu-roofline PRIVATE CUDA::cudart_static)
endif()
