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

/// Every diagnostic's str(), one per line (no final line break): the text of the error a
/// command stops with.
inline std::string diagnostics_text(const Diagnostics& diags) {
  std::string text;
  for (const Diagnostic& d : diags) {
    if (!text.empty()) text += '\n';
    text += d.str();
  }
  return text;
}

}  // namespace rrtbench
