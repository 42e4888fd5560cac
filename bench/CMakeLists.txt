# porosph-bench: times a case's steps (total and per stage) on one backend.
add_executable(porosph-bench sph_bench.cpp)
target_link_libraries(porosph-bench PRIVATE porosph_core CLI11::CLI11 porosph_warnings)
