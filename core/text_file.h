#pragma once
// Reads an input file whole, or says why not in words a user can act on: the path is a
// directory, a device or pipe, does not exist, cannot be read (with the system's reason), or
// is larger than any input rrtbench reads (so a hostile file cannot exhaust memory).
#include <cstddef>
#include <string>
#include <variant>

namespace rrtbench {

/// Far beyond any scenario, plan, distribution or journal rrtbench writes (the largest, a
/// paper-scale journal, is about 1 MB).
inline constexpr std::size_t kMaxInputFileBytes = std::size_t{1} << 30;

struct TextFileError {
  std::string message;  // e.g. "is a directory", "cannot open: No such file or directory"
};

/// The file's bytes, or why they cannot be had.
std::variant<std::string, TextFileError> read_text_file(const std::string& path);

/// read_text_file for callers that stop at the first problem: std::runtime_error "PATH: why".
std::string read_text_file_or_throw(const std::string& path);

}  // namespace rrtbench
