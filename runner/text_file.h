#pragma once
// Reading a whole file for the run directory's own files (journal, run_config.json), with
// messages that say what is wrong with the path rather than a stream's internal error.
#include <string>

namespace rrtbench::cli {

/// The file's bytes. Throws std::runtime_error "PATH: is a directory, not a file" or
/// "PATH: cannot read: <errno text>" (a missing file included).
std::string read_text_file(const std::string& path);

}  // namespace rrtbench::cli
