# The numbered examples, read in order.  Each is a small program; each is
# also run as a test, so that they keep working.
function(golem_example name)
  add_executable(golem-example-${name} ${name}/main.cpp)
  target_link_libraries(golem-example-${name} PRIVATE golem::golem)
  target_compile_definitions(golem-example-${name} PRIVATE GOLEM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  golem_strict_warnings(golem-example-${name})
  if(GOLEM_BUILD_TESTS)
    add_test(NAME example_${name} COMMAND golem-example-${name})
  endif()
endfunction()

golem_example(01_paper_trace)
golem_example(02_sensor_thread)
golem_example(03_simulated_world)
golem_example(04_your_domain)
golem_example(05_robot_loop)
