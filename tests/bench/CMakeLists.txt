add_executable(rrtbench_bench
  planner_bench.cpp
  distribution_bench.cpp
)
target_link_libraries(rrtbench_bench PRIVATE rrtbench_core benchmark::benchmark_main)
target_compile_definitions(rrtbench_bench PRIVATE RRTBENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Smoke run in the test suite: every benchmark's set-up checks (e.g. that a pose really is near
# an obstacle) still hold. Timings are not judged here.
if(RRTBENCH_BUILD_TESTS)
  add_test(NAME bench_smoke COMMAND rrtbench_bench --benchmark_min_time=0.001)
  set_tests_properties(bench_smoke PROPERTIES FAIL_REGULAR_EXPRESSION "ERROR OCCURRED" TIMEOUT 120)
endif()

# rrtbench against OMPL's control::RRT on identical work, when OMPL was found.
if(TARGET rrtbench_ompl)
  add_executable(rrtbench_ompl_bench ompl_bench.cpp)
  target_link_libraries(rrtbench_ompl_bench PRIVATE rrtbench_ompl benchmark::benchmark_main)
  target_compile_definitions(rrtbench_ompl_bench PRIVATE RRTBENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  if(RRTBENCH_BUILD_TESTS)
    add_test(NAME ompl_bench_smoke COMMAND rrtbench_ompl_bench --benchmark_min_time=0.001)
    set_tests_properties(ompl_bench_smoke PROPERTIES FAIL_REGULAR_EXPRESSION "ERROR OCCURRED" TIMEOUT 120)
  endif()
endif()
