#pragma once
// Errors found in an input file: which file, where in it (a JSON pointer), and what is wrong.
#include <string>
#include <vector>

namespace rrtbench {

struct Diagnostic {
  std::string file;
  std::string pointer;  // RFC 6901, "" for the whole document
  std::string message;
  std::string str() const { return file + ": " + (pointer.empty() ? "/" : pointer) + ": " + message; }
};

using Diagnostics = std::vector<Diagnostic>;

}  // namespace rrtbench
