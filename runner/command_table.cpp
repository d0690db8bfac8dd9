#include "runner/command_table.h"

#include <algorithm>
#include <iostream>

#include "runner/args.h"
#include "runner/provenance.h"

namespace rrtbench::cli {

std::string command_help(const Command& command) {
  std::string out = "usage: " + command.usage + "\n";
  if (!command.summary.empty()) out += "\n" + command.summary + "\n";
  if (!command.options.empty()) {
    std::size_t width = 0;
    for (const OptionHelp& o : command.options) width = std::max(width, o.flag.size());
    out += "\noptions:\n";
    for (const OptionHelp& o : command.options)
      out += "  " + o.flag + std::string(width - o.flag.size() + 2, ' ') + o.meaning + "\n";
  }
  return out;
}

int dispatch(const std::string& program, const std::string& overview, const CommandTable& commands,
             int argc, char** argv) {
  auto usage = [&](std::ostream& out) {
    out << overview << "\nusage:\n";
    for (const auto& [name, c] : commands) out << "  " << c.usage << "\n";
  };
  if (argc < 2) {
    usage(std::cerr);
    return 2;
  }
  const std::string first = argv[1];
  if (first == "--version" || first == "-V") {
    const std::string commit = git_commit();
    std::cout << program << " " << RRTBENCH_VERSION << " (commit " << (commit.empty() ? "unknown" : commit) << ")\n";
    return 0;
  }
  if ((first == "--help" || first == "-h" || first == "help") && argc == 2) {
    usage(std::cout);
    return 0;
  }
  const bool help = first == "help" || first == "--help" || first == "-h";
  const std::string name = help ? argv[2] : first;
  const auto it = commands.find(name);
  if (it == commands.end()) {
    std::cerr << program << ": unknown command \"" << name << "\"\n";
    usage(std::cerr);
    return 2;
  }
  const std::vector<std::string> rest(argv + 2, argv + argc);
  if (help || std::any_of(rest.begin(), rest.end(), [](const std::string& a) { return a == "--help" || a == "-h"; })) {
    std::cout << command_help(it->second);
    return 0;
  }
  try {
    return it->second.run(std::vector<std::string>(argv + 2, argv + argc));
  } catch (const UsageError& e) {
    std::cerr << program << " " << name << ": " << e.what() << "\nusage: " << it->second.usage << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << program << " " << name << ": " << e.what() << "\n";
    return 2;
  }
}

}  // namespace rrtbench::cli
