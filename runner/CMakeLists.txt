add_library(rrtbench_cli STATIC
  args.cpp
  atomic_file.cpp
  batch_command.cpp
  collect_command.cpp
  describe_command.cpp
  plan_command.cpp
  sampler_choice.cpp
  validate_command.cpp
)
target_link_libraries(rrtbench_cli PUBLIC rrtbench_core Threads::Threads)

add_executable(rrtbench main.cpp)
target_link_libraries(rrtbench PRIVATE rrtbench_cli)
