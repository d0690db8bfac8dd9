#pragma once
// Output files are written whole or not at all: into a temporary beside the target, synced to
// disk, then renamed over it, and the directory synced, so neither a kill nor a power loss
// leaves a partial file.
#include <string>

namespace rrtbench::cli {

/// Throws std::runtime_error naming the path when writing or renaming fails.
void write_file_atomically(const std::string& path, const std::string& contents);

}  // namespace rrtbench::cli
