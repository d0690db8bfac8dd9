#pragma once
// A program's subcommands by name, with their usage lines, what each does and its options, and
// the dispatch every rrtbench program shares (GNU conventions):
//   PROGRAM --help | -h | help       the overview and every command's usage, exit 0
//   PROGRAM help CMD | CMD --help    the command's usage, what it does and each option with its
//                                    meaning and default, exit 0
//   PROGRAM --version                the version and the source tree's commit (HEAD), exit 0
// No arguments print the overview to stderr and exit 2; usage errors exit 2 with the usage line,
// other errors exit 2 with their message.
#include <functional>
#include <map>
#include <string>
#include <vector>

namespace rrtbench::cli {

/// One option as its help lists it: "--seed N" with its meaning, the default last ("default 1").
struct OptionHelp {
  std::string flag;
  std::string meaning;
};

struct Command {
  std::string usage;
  std::function<int(const std::vector<std::string>&)> run;
  std::string summary;               // what the command does, one or two sentences
  std::vector<OptionHelp> options;   // every option it takes
};

using CommandTable = std::map<std::string, Command>;

int dispatch(const std::string& program, const std::string& overview, const CommandTable& commands,
             int argc, char** argv);

/// The help `PROGRAM help NAME` prints.
std::string command_help(const Command& command);

}  // namespace rrtbench::cli
