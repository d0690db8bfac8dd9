add_library(rrtbench_cli STATIC
  args.cpp
  atomic_file.cpp
  batch_command.cpp
  claims.cpp
  collection_table.cpp
  csv.cpp
  dir_lock.cpp
  collect_command.cpp
  command_table.cpp
  experiment.cpp
  experiment_plan.cpp
  export_ompl_command.cpp
  journal.cpp
  list_command.cpp
  marginals_command.cpp
  manifest.cpp
  ompl_log.cpp
  paper_files.cpp
  describe_command.cpp
  engine/collection.cpp
  engine/engine.cpp
  engine/experiment_run.cpp
  engine/planners.cpp
  engine/run_result.cpp
  engine/sinks.cpp
  plan_command.cpp
  plan_request.cpp
  provenance.cpp
  reproduce_command.cpp
  run_outputs.cpp
  runs_csv.cpp
  sampler_choice.cpp
  table_command.cpp
  table_csv.cpp
  tables.cpp
  tree_csv.cpp
  validate_command.cpp
)
target_link_libraries(rrtbench_cli PUBLIC rrtbench_core Threads::Threads)
# Peer libraries' planners, registered beside rrtbench's own (engine/peer_planners.h).
if(TARGET rrtbench_ompl_planners)
  target_sources(rrtbench_cli PRIVATE ${PROJECT_SOURCE_DIR}/ompl_bridge/ompl_planner_specs.cpp)
  target_link_libraries(rrtbench_cli PUBLIC rrtbench_ompl_planners)
else()
  target_sources(rrtbench_cli PRIVATE engine/no_peer_planners.cpp)
endif()
# The manifest records the commit of the source tree the binary was built from.
target_compile_definitions(rrtbench_cli PRIVATE RRTBENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                RRTBENCH_VERSION="${PROJECT_VERSION}")

add_executable(rrtbench main.cpp)
target_link_libraries(rrtbench PRIVATE rrtbench_cli)
