# rrtbench-ompl: the same scenarios planned by OMPL's control::RRT and control::SST. Built only
# when the top level found a usable OMPL (OMPL_INCLUDE_DIRS, OMPL_LIBRARIES from Debian's omplConfig.cmake).
add_library(rrtbench_ompl STATIC
  compare_command.cpp
  msl_select_input.cpp
  ompl_planner.cpp
  ompl_sst_planner.cpp
  plan_command.cpp
  space_information.cpp
  tolerance_goal.cpp
)
# SYSTEM: OMPL's and Boost's headers are not ours to keep warning-free.
target_include_directories(rrtbench_ompl SYSTEM PUBLIC ${OMPL_INCLUDE_DIRS})
target_link_libraries(rrtbench_ompl PUBLIC rrtbench_cli ${OMPL_LIBRARIES})

add_executable(rrtbench-ompl main.cpp)
target_link_libraries(rrtbench-ompl PRIVATE rrtbench_ompl)
