#include "runner/run_outputs.h"

#include <algorithm>
#include <array>

#include "runner/atomic_file.h"

namespace rrtbench::cli {
namespace {

namespace fs = std::filesystem;

// (.ompl.new and .ompl.old: the OMPL logs' set while it is swapped, runner/ompl_log.h)
constexpr std::array<const char*, 21> kOutputs = {
    "runs.csv",       "table.csv",     "comparison.csv", "claims.csv", "transfer_claims.csv", "sampler_claims.csv",
    "collection.csv", "manifest.json", "metrics.json",   "REPORT.md",  "figures",
    "variants",       "sensitivity.csv", "fit.csv",      "SENSITIVITY.md",
    "learning_curve.csv", "learning_pairs.csv", "LEARNING.md", "ompl", ".ompl.new", ".ompl.old"};

bool is_output_name(const std::string& name) {
  return std::find(kOutputs.begin(), kOutputs.end(), name) != kOutputs.end();
}

bool is_distribution_name(const std::string& name) { return fs::path(name).extension() == ".json"; }

// The files of `dir` whose names pass `is_output`, or are temporaries of such names; sorted.
template <class IsOutput>
std::vector<fs::path> matching(const fs::path& dir, IsOutput is_output) {
  std::vector<fs::path> found;
  if (!fs::is_directory(dir)) return found;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    const auto target = atomic_write_target(name);
    if ((target && is_output(*target)) || (!target && is_output(name)))
      found.push_back(e.path());
  }
  std::sort(found.begin(), found.end());
  return found;
}

}  // namespace

std::vector<fs::path> run_outputs(const std::string& dir) {
  const fs::path d(dir);
  std::vector<fs::path> found = matching(d, is_output_name);
  std::stable_partition(found.begin(), found.end(), [](const fs::path& p) { return p.filename() == "runs.csv"; });
  for (const fs::path& p : matching(d / "distributions", is_distribution_name)) found.push_back(p);
  // A plan variant's distributions, in distributions/VARIANT/.
  if (fs::is_directory(d / "distributions"))
    for (const auto& e : fs::directory_iterator(d / "distributions"))
      if (e.is_directory()) found.push_back(e.path());
  return found;
}

std::string output_names(const std::string& dir, const std::vector<fs::path>& outputs) {
  constexpr std::size_t kNamed = 10;
  std::string names;
  for (std::size_t i = 0; i < outputs.size() && i < kNamed; ++i)
    names += (i ? ", " : "") + outputs[i].lexically_relative(dir).generic_string();
  if (outputs.size() > kNamed) names += " and " + std::to_string(outputs.size() - kNamed) + " more";
  return names;
}

bool remove_run_outputs(const std::string& dir) {
  const std::vector<fs::path> outputs = run_outputs(dir);
  for (const fs::path& p : outputs) fs::remove_all(p);
  return !outputs.empty();
}

}  // namespace rrtbench::cli
