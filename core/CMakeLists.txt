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
# sqrt never sees a negative argument here; without errno to set, loops over it vectorise.
set_source_files_properties(nearest_kdtree.cpp PROPERTIES COMPILE_OPTIONS -fno-math-errno)
target_link_libraries(rrtbench_core PUBLIC box2d::box2d nlohmann_json::nlohmann_json)
