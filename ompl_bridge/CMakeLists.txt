# OMPL's planners over rrtbench's problems (control::RRT and control::SST), and rrtbench-ompl, the
# side-by-side comparison. Built only when the top level found a usable OMPL (OMPL_INCLUDE_DIRS,
# OMPL_LIBRARIES from Debian's omplConfig.cmake). The planners are registered in the runner
# (ompl_planner_specs.cpp, compiled into rrtbench_cli: runner/CMakeLists.txt), so every command
# names them as it names rrtbench's own.
add_library(rrtbench_ompl_planners STATIC
  msl_select_input.cpp
  ompl_planner.cpp
  ompl_sst_planner.cpp
  space_information.cpp
  tolerance_goal.cpp
)
# SYSTEM: OMPL's and Boost's headers are not ours to keep warning-free.
target_include_directories(rrtbench_ompl_planners SYSTEM PUBLIC ${OMPL_INCLUDE_DIRS})
target_link_libraries(rrtbench_ompl_planners PUBLIC rrtbench_core ${OMPL_LIBRARIES})

add_library(rrtbench_ompl STATIC
  compare_command.cpp
  plan_command.cpp
)
target_link_libraries(rrtbench_ompl PUBLIC rrtbench_cli rrtbench_ompl_planners)

add_executable(rrtbench-ompl main.cpp)
target_link_libraries(rrtbench-ompl PRIVATE rrtbench_ompl)
