#pragma once
// The CLI's subcommands; each returns the process exit code.
#include <string>
#include <vector>

namespace rrtbench::cli {

int validate_command(const std::vector<std::string>& args);
int describe_command(const std::vector<std::string>& args);
int plan_command(const std::vector<std::string>& args);
int batch_command(const std::vector<std::string>& args);
int collect_command(const std::vector<std::string>& args);
int reproduce_command(const std::vector<std::string>& args);
int table_command(const std::vector<std::string>& args);
int list_command(const std::vector<std::string>& args);
int marginals_command(const std::vector<std::string>& args);
int export_ompl_command(const std::vector<std::string>& args);

}  // namespace rrtbench::cli
