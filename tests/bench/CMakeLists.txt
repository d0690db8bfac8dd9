# One benchmark executable with Google Benchmark's main, and its smoke run in the test suite:
# every benchmark's set-up checks (e.g. that a pose really is near an obstacle, or that two
# planners grew the same tree) still hold. Timings are not judged there.
function(rrtbench_benchmark name smoke_test library)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE ${library} benchmark::benchmark_main)
  target_compile_definitions(${name} PRIVATE RRTBENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  if(RRTBENCH_BUILD_TESTS)
    add_test(NAME ${smoke_test} COMMAND ${name} --benchmark_min_time=0.001)
    set_tests_properties(${smoke_test} PROPERTIES FAIL_REGULAR_EXPRESSION "ERROR OCCURRED" TIMEOUT 120)
  endif()
endfunction()

rrtbench_benchmark(rrtbench_bench bench_smoke rrtbench_core iteration_bench.cpp planner_bench.cpp distribution_bench.cpp
                   world_bench.cpp model_bench.cpp)
# rrtbench against OMPL's control::RRT on identical work, when OMPL was found.
if(TARGET rrtbench_ompl)
  rrtbench_benchmark(rrtbench_ompl_bench ompl_bench_smoke rrtbench_ompl ompl_bench.cpp)
endif()
