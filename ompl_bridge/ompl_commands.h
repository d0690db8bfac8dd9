#pragma once
// rrtbench-ompl's subcommands; each returns the process exit code.
#include <string>
#include <vector>

namespace rrtbench::omplbridge {

int plan_command(const std::vector<std::string>& args);
int compare_command(const std::vector<std::string>& args);

/// "ompl::control::RRT (OMPL 1.5.2)", for records and tables.
std::string planner_name();

}  // namespace rrtbench::omplbridge
