#pragma once
// Output files are written whole or not at all: into a temporary beside the target, synced to
// disk, then renamed over it, and the directory synced, so neither a kill nor a power loss
// leaves a partial file. The temporary is PATH.tmp.PID: a write killed midway leaves it behind.
#include <optional>
#include <string>

namespace rrtbench::cli {

/// Throws std::runtime_error naming the path when writing or renaming fails.
void write_file_atomically(const std::string& path, const std::string& contents);

/// When `file_name` is the name of such a temporary ("runs.csv.tmp.4242"), the name of the file
/// it was written for ("runs.csv").
std::optional<std::string> atomic_write_target(const std::string& file_name);

}  // namespace rrtbench::cli
