# libFuzzer targets (clang only): configured by setup/fuzz.sh, which builds and runs them for a bounded
# time with the corpus in tests/fuzz/corpus.
foreach(target fuzz_case_reader fuzz_particle_files)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE porosph_core)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()
