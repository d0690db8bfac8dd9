include(GoogleTest)

# One executable per test file: tests/NAME.cpp -> NAME, linked with the core and the CLI library.
function(rrtbench_test name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE rrtbench_cli GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    RRTBENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    RRTBENCH_EXE="$<TARGET_FILE:rrtbench>")
  gtest_discover_tests(${name} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_TIMEOUT 60)
endfunction()

rrtbench_test(kinematic_car_test)
rrtbench_test(metric_test)
rrtbench_test(world_test)
rrtbench_test(nearest_test)
rrtbench_test(rrt_test)
rrtbench_test(scenario_validation_test)
rrtbench_test(cli_test)
rrtbench_test(random_queries_test)
