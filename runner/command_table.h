#pragma once
// A program's subcommands by name, with their usage lines, and the dispatch every rrtbench
// program shares: usage on no arguments or --help, usage errors exit 2 with the usage line,
// other errors exit 2 with their message.
#include <functional>
#include <map>
#include <string>
#include <vector>

namespace rrtbench::cli {

struct Command {
  std::string usage;
  std::function<int(const std::vector<std::string>&)> run;
};

using CommandTable = std::map<std::string, Command>;

int dispatch(const std::string& program, const std::string& overview, const CommandTable& commands,
             int argc, char** argv);

}  // namespace rrtbench::cli
