find_package(Catch2 2 REQUIRED)
include(Catch)

add_executable(golem_tests
  main.cpp
  support/prolog_test.cpp
  test_bad_input.cpp
  test_book_idioms.cpp
  test_budgets.cpp
  test_build.cpp
  test_check.cpp
  test_cli.cpp
  test_conditions.cpp
  test_domain_loading.cpp
  test_domain_sandbox.cpp
  test_errors.cpp
  test_heap.cpp
  test_input_limits.cpp
  test_interactive_exogenous.cpp
  test_interpreters.cpp
  test_monitor.cpp
  test_native_evaluator.cpp
  test_names.cpp
  test_native_memory.cpp
  test_observed_fluents.cpp
  test_paper_trace.cpp
  test_programs.cpp
  test_progress.cpp
  test_progression.cpp
  test_queue_exogenous.cpp
  test_recovery_differential.cpp
  test_replay.cpp
  test_report.cpp
  test_verify.cpp
  test_runaways.cpp
  test_recovery_search.cpp
  test_random_adversary.cpp
  test_signals.cpp
  test_stepping.cpp
  test_long_runs.cpp
  test_congolog.cpp
  test_action_handlers.cpp
  test_world_traces.cpp
  test_diagnoses.cpp
  test_term.cpp
  test_threads.cpp
  test_transitions.cpp
  test_symmetry.cpp
  test_check_memo.cpp)
target_include_directories(golem_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(golem_tests PRIVATE golem::golem golem_internal Catch2::Catch2 swipl::libswipl nlohmann_json::nlohmann_json)
target_compile_definitions(golem_tests PRIVATE
  GOLEM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  GOLEM_CLI="$<TARGET_FILE:golem-cli>"
  GOLEM_SWIPL="${SWIPL_EXECUTABLE}"
  GOLEM_TEST_WORK_DIR="${CMAKE_CURRENT_BINARY_DIR}")
# The long runs (test_long_runs.cpp): 50,000 steps, and 20,000 under the
# sanitizers, which run them 5 to 10 times slower (still past the 18,000
# actions at which printing a situation used to crash).
# The replay test (test_replay.cpp) records and replays 20 seeded runs,
# and 5 under the sanitizers, where each CLI run starts in a second or so:
# what they check there is memory and threads, not more seeds.  The deep
# recoveries' differential (test_recovery_differential.cpp) runs all its
# disturbances (0: no limit), and 12 under the sanitizers.
if(GOLEM_SANITIZE)
  target_compile_definitions(golem_tests PRIVATE GOLEM_TEST_LONG_RUN_STEPS=20000 GOLEM_TEST_REPLAY_SEEDS=5
                                                 GOLEM_TEST_DEEP_THROWS=12)
else()
  target_compile_definitions(golem_tests PRIVATE GOLEM_TEST_LONG_RUN_STEPS=50000 GOLEM_TEST_REPLAY_SEEDS=20
                                                 GOLEM_TEST_DEEP_THROWS=0)
endif()
golem_strict_warnings(golem_tests)
# The test files took two thirds of a build (117 s of 177 here): Catch2's
# single header and golem's API are now parsed once, not per file, and the
# tests' own code is not optimized (the library they drive is); 59 s.
# main.cpp compiles Catch2's implementation, which the precompiled header
# would hide.
target_precompile_headers(golem_tests PRIVATE <catch2/catch.hpp> <nlohmann/json.hpp> "support/prolog_test.hpp" <golem/golem.hpp>
  <sstream> <fstream> <string> <memory> <vector> <map>)
set_source_files_properties(main.cpp PROPERTIES SKIP_PRECOMPILE_HEADERS ON)
target_compile_options(golem_tests PRIVATE -O0)
add_dependencies(golem_tests golem-cli)
catch_discover_tests(golem_tests PROPERTIES TIMEOUT ${GOLEM_TEST_TIMEOUT})

# The installed CLI, moved away from the build tree, still finds its
# Prolog sources.
add_test(NAME installed_cli_finds_its_prolog_sources
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/installed_cli -DSTATE=${GOLEM_PROLOG_STATE}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/installed_cli.cmake)

# An application outside the tree, built against an installed golem with
# find_package(golem CONFIG), reproduces the Section 5.2 trace.
if(GOLEM_SANITIZE STREQUAL "address")
  set(consumer_flags "-fsanitize=address,undefined")
elseif(GOLEM_SANITIZE STREQUAL "thread")
  set(consumer_flags "-fsanitize=thread")
else()
  set(consumer_flags "")
endif()
add_test(NAME installed_package_builds_an_application
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                 "-DSANITIZER_FLAGS=${consumer_flags}"
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/package_consumer -P ${CMAKE_CURRENT_SOURCE_DIR}/package_consumer.cmake)
add_subdirectory(bench)

# Prolog unit tests of the semantics modules (plunit), in plain swipl:
# someone editing a .pl file can run them without C++.  --on-error=status
# makes a test file that does not load fail too.
file(GLOB prolog_suites CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/prolog/test_*.pl)
foreach(suite ${prolog_suites})
  get_filename_component(name ${suite} NAME_WE)
  add_test(NAME prolog_${name} COMMAND ${SWIPL_EXECUTABLE} --on-error=status -g run_tests -t halt ${suite})
endforeach()

# golem serve from a client in Python (the standard library only), and
# example 6, which drives the paper trace over it.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME serve_from_a_python_client
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/serve_test.py $<TARGET_FILE:golem-cli>)
add_test(NAME example_06_python_client
         COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/examples/06_python_client/client.py $<TARGET_FILE:golem-cli>)

# No command waits at its end: wall time within CPU time plus a small
# constant (issue 13).  Alone, so that other tests do not delay its runs.
add_test(NAME no_command_waits_at_its_end
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/exit_time_test.py $<TARGET_FILE:golem-cli>
                 ${SWIPL_EXECUTABLE})
set_tests_properties(no_command_waits_at_its_end PROPERTIES RUN_SERIAL TRUE)

# The run report in headless Chromium (skipped, saying so, where it is
# missing); it leaves its screenshot in the build tree (docs/report.png is
# one such screenshot).
add_test(NAME report_in_a_browser
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/report_test.py $<TARGET_FILE:golem-cli>
                 ${CMAKE_CURRENT_BINARY_DIR}/report.png)
set_tests_properties(report_in_a_browser PROPERTIES SKIP_RETURN_CODE 77)
golem_test_timeouts()
