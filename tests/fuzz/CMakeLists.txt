# libFuzzer targets (clang, -DGOLEM_FUZZ=ON); see docs/robustness.md.
foreach(target program exogenous domain)
  add_executable(golem-fuzz-${target} fuzz_${target}.cpp)
  target_link_libraries(golem-fuzz-${target} PRIVATE golem::golem swipl::libswipl)
  target_compile_definitions(golem-fuzz-${target} PRIVATE GOLEM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_compile_options(golem-fuzz-${target} PRIVATE -fsanitize=fuzzer)
  target_link_options(golem-fuzz-${target} PRIVATE -fsanitize=fuzzer)
endforeach()
