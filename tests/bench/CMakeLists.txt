# golem-bench: benchmarks that print their numbers (never timed assertions).
add_executable(golem-bench main.cpp)
target_link_libraries(golem-bench PRIVATE golem::golem golem_internal swipl::libswipl)
target_compile_definitions(golem-bench PRIVATE
  GOLEM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  GOLEM_BENCH_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
  GOLEM_CLI="$<TARGET_FILE:golem-cli>"
  GOLEM_SWIPL="${SWIPL_EXECUTABLE}")
add_dependencies(golem-bench golem-cli)
golem_strict_warnings(golem-bench)
# A run with tiny sizes keeps it working; its numbers mean nothing.
add_test(NAME bench_runs COMMAND golem-bench --smoke)
golem_test_timeouts()
