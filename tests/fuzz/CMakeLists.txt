# libFuzzer targets (RRTBENCH_BUILD_FUZZ, clang only): tests/fuzz/NAME.cpp -> NAME, one
# LLVMFuzzerTestOneInput each, linked with the core and the CLI library built with
# -fsanitize=fuzzer-no-link,address,undefined (top-level CMakeLists.txt). `make fuzz` runs them.
function(rrtbench_fuzz_target name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE rrtbench_cli)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_compile_definitions(${name} PRIVATE RRTBENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endfunction()

rrtbench_fuzz_target(scenario_fuzz)
rrtbench_fuzz_target(distribution_fuzz)
rrtbench_fuzz_target(experiment_plan_fuzz)
rrtbench_fuzz_target(csv_fuzz)
rrtbench_fuzz_target(plan_fuzz)
