#pragma once
// Output files are written whole or not at all: into a temporary beside the target, then
// renamed over it.
#include <string>

namespace rrtbench::cli {

/// Throws std::runtime_error naming the path when writing or renaming fails.
void write_file_atomically(const std::string& path, const std::string& contents);

}  // namespace rrtbench::cli
