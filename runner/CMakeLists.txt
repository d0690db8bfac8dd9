add_library(rrtbench_cli STATIC args.cpp atomic_file.cpp batch_command.cpp plan_command.cpp validate_command.cpp)
target_link_libraries(rrtbench_cli PUBLIC rrtbench_core Threads::Threads)
target_sources(rrtbench_cli PRIVATE describe_command.cpp)

add_executable(rrtbench main.cpp)
target_link_libraries(rrtbench PRIVATE rrtbench_cli)
