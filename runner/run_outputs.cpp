#include "runner/run_outputs.h"

#include <filesystem>

namespace rrtbench::cli {

bool remove_run_outputs(const std::string& dir) {
  namespace fs = std::filesystem;
  const fs::path d(dir);
  bool removed = false;
  for (const char* name : {"runs.csv", "table.csv", "comparison.csv", "claims.csv", "transfer_claims.csv",
                           "collection.csv", "manifest.json", "metrics.json", "REPORT.md", "figures"})
    removed = fs::remove_all(d / name) > 0 || removed;
  if (fs::is_directory(d / "distributions"))
    for (const auto& e : fs::directory_iterator(d / "distributions"))
      if (e.path().extension() == ".json") removed = fs::remove(e.path()) || removed;
  return removed;
}

}  // namespace rrtbench::cli
