add_executable(rrtbench_bench
  planner_bench.cpp
)
target_link_libraries(rrtbench_bench PRIVATE rrtbench_core benchmark::benchmark_main)
target_compile_definitions(rrtbench_bench PRIVATE RRTBENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
