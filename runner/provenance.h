#pragma once
// Where results came from: the machine, and the commit of the source tree the binary was built
// from (RRTBENCH_SOURCE_DIR), for manifests.
#include <string>

#include "core/json_reader.h"

namespace rrtbench::cli {

/// System, host, hardware threads and CPU model.
OrderedJson machine_json();
/// HEAD of the source tree, or "" when it is not a git checkout.
std::string git_commit();
/// Whether tracked files of the source tree have uncommitted changes (new untracked files, such
/// as fresh results, do not count).
bool git_dirty();

}  // namespace rrtbench::cli
