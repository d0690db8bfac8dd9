# Learners (core/learning/) are globbed: a new learner adds its files and its registry line,
# no build edit (docs/EXTENDING.md, "A learner").
file(GLOB RRTBENCH_LEARNERS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/learning/*.cpp)
add_library(rrtbench_core
  collect.cpp
  distribution.cpp
  distribution_file.cpp
  gaussian_mixture.cpp
  json_reader.cpp
  kernel_density.cpp
  ${RRTBENCH_LEARNERS}
  metric.cpp
  nearest_kdtree.cpp
  polygon.cpp
  scenario.cpp
  stats.cpp
  text_file.cpp
  world.cpp
  models/dynamic_bicycle.cpp
  models/estimated_sincos.cpp
  models/edge_path.cpp
  models/kinematic_car.cpp
  models/model_registry.cpp
  planning/planner.cpp
  planning/planner_registry.cpp
  planning/problem.cpp
  planning/rrt.cpp
  planning/select_input.cpp
  planning/sst.cpp
  run_metrics/best_cost.cpp
  run_metrics/first_solution.cpp
  run_metrics/outcome_metrics.cpp
  run_metrics/path_metrics.cpp
  run_metrics/run_metric_registry.cpp
  run_metrics/summary.cpp
  run_metrics/tree_metrics.cpp
  samplers/discrete_draw.cpp
  samplers/sampler_registry.cpp
)
target_include_directories(rrtbench_core PUBLIC ${PROJECT_SOURCE_DIR})
target_include_directories(rrtbench_core SYSTEM PRIVATE ${BOOST_MATH_INCLUDE_DIR})
# sqrt never sees a negative argument here; without errno to set, loops over it vectorise.
set_source_files_properties(nearest_kdtree.cpp PROPERTIES COMPILE_OPTIONS -fno-math-errno)
# Box2D is an implementation detail of world.cpp: no public header includes it.
target_link_libraries(rrtbench_core PRIVATE box2d::box2d Eigen3::Eigen PUBLIC nlohmann_json::nlohmann_json)
# Eigen (used here only) stays inside this file: its template instantiations are hidden, so an
# executable that also links OMPL, which instantiates the same Eigen templates in libompl.so,
# never lends OMPL ours. Exported, a sanitized build's handmade-aligned allocator (Eigen picks
# it under ASan) served OMPL's allocations, which OMPL's own build then freed with free():
# "attempting free on address which was not malloc()-ed" in rrtbench-ompl.
set_source_files_properties(gaussian_mixture.cpp PROPERTIES COMPILE_OPTIONS -fvisibility=hidden)
