# libFuzzer targets (clang only): configured by setup/fuzz.sh, which builds and runs them for a bounded
# time with the corpus in tests/fuzz/corpus.
add_executable(fuzz_case_reader fuzz_case_reader.cpp)
target_link_libraries(fuzz_case_reader PRIVATE porosph_case)
add_executable(fuzz_particle_files fuzz_particle_files.cpp)
target_link_libraries(fuzz_particle_files PRIVATE porosph_io)
foreach(target fuzz_case_reader fuzz_particle_files)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()
