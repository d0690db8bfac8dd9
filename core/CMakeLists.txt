add_library(rrtbench_core
  collect.cpp
  distribution.cpp
  json_reader.cpp
  metric.cpp
  nearest_kdtree.cpp
  polygon.cpp
  record.cpp
  rrt.cpp
  scenario.cpp
  stats.cpp
  world.cpp
  models/dynamic_bicycle.cpp
  models/kinematic_car.cpp
  models/model_registry.cpp
  samplers/discrete_draw.cpp
  samplers/sampler_registry.cpp
)
target_include_directories(rrtbench_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(rrtbench_core PUBLIC box2d::box2d nlohmann_json::nlohmann_json)
