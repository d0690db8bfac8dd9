#include "runner/command_table.h"

#include <iostream>

#include "runner/args.h"

namespace rrtbench::cli {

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
  const std::string name = argv[1];
  if (name == "--help" || name == "-h" || name == "help") {
    usage(std::cout);
    return 0;
  }
  const auto it = commands.find(name);
  if (it == commands.end()) {
    std::cerr << program << ": unknown command \"" << name << "\"\n";
    usage(std::cerr);
    return 2;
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
