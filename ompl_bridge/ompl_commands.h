#pragma once
// rrtbench-ompl's subcommands; each returns the process exit code.
#include <string>
#include <vector>

namespace rrtbench::omplbridge {

int plan_command(const std::vector<std::string>& args);
int compare_command(const std::vector<std::string>& args);

}  // namespace rrtbench::omplbridge
