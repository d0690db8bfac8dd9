add_library(rrtbench_cli STATIC args.cpp atomic_file.cpp plan_command.cpp validate_command.cpp)
target_link_libraries(rrtbench_cli PUBLIC rrtbench_core)

add_executable(rrtbench main.cpp)
target_link_libraries(rrtbench PRIVATE rrtbench_cli)
