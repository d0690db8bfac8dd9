#include "runner/manifest.h"

#include <cstdio>
#include <filesystem>

#include "core/json_reader.h"
#include "core/text_file.h"
#include "core/run_metrics/run_metric.h"
#include "core/world.h"
#include "runner/atomic_file.h"
#include "runner/provenance.h"

namespace rrtbench::cli {

void write_manifest(const std::string& dir, const ManifestInputs& in, bool resumed) {
  OrderedJson manifest;
  manifest["rrtbench"] = "reproduce";
  manifest["git_commit"] = git_commit();
  manifest["git_dirty"] = git_dirty();
  manifest["config"] = in.config;
  manifest["machine"] = machine_json();
  manifest["jobs"] = in.jobs;
  manifest["dependencies"] = {{"box2d", box2d_version()},
                              {"nlohmann_json", std::to_string(NLOHMANN_JSON_VERSION_MAJOR) + "." +
                                                    std::to_string(NLOHMANN_JSON_VERSION_MINOR) + "." +
                                                    std::to_string(NLOHMANN_JSON_VERSION_PATCH)},
                              {"compiler", __VERSION__}};
  double earlier_wall = 0.0;
  if (resumed) {
    // An earlier invocation's manifest adds its wall time; one that is unreadable only loses that.
    const std::string file = dir + "/manifest.json";
    // None when the earlier invocation was killed before its end.
    const auto text = std::filesystem::exists(file) ? read_text_file(file) : std::variant<std::string, TextFileError>{""};
    const std::string* content = std::get_if<std::string>(&text);
    Diagnostics diags;
    const auto previous = content ? parse_json(*content, file, diags) : std::nullopt;
    if (previous && previous->is_object() && previous->contains("wall_time_s") && (*previous)["wall_time_s"].is_number())
      earlier_wall = (*previous)["wall_time_s"].get<double>();
    else if (!content || !content->empty())
      std::fprintf(stderr, "warning: %s: no earlier wall_time_s (%s), so wall_time_s counts this invocation only\n",
                   file.c_str(), content ? "not in the file" : std::get<TextFileError>(text).message.c_str());
  }
  const double total_wall = earlier_wall + in.wall_s;
  manifest["runs"] = in.runs;
  manifest["runs_this_invocation"] = in.runs_this_invocation;
  manifest["wall_time_s"] = total_wall;
  manifest["wall_time_this_invocation_s"] = in.wall_s;
  manifest["runs_per_s"] = total_wall > 0 ? static_cast<double>(in.runs) / total_wall : 0.0;
  manifest["planner_time_s"] = in.planner_time_s;
  write_file_atomically(dir + "/manifest.json", manifest.dump(2) + "\n");
}

OrderedJson run_metrics_json() {
  auto kind = [](MetricKind k) { return k == MetricKind::kBoolean ? "boolean" : k == MetricKind::kInteger ? "integer" : "real"; };
  auto summary = [](MetricSummary s) {
    return s == MetricSummary::kProportion ? "proportion" : s == MetricSummary::kMean ? "mean" : "mean_over_successes";
  };
  OrderedJson list = OrderedJson::array();
  for (const RunMetricSpec& m : run_metrics()) {
    OrderedJson j;
    j["column"] = m.column;
    j["table_name"] = m.table_name;
    j["label"] = m.label;
    j["description"] = m.description;
    j["kind"] = kind(m.kind);
    j["summary"] = summary(m.summary);
    j["timing"] = m.timing;
    list.push_back(j);
  }
  return list;
}

void write_metrics_description(const std::string& dir) {
  write_file_atomically(dir + "/metrics.json", run_metrics_json().dump(2) + "\n");
}

}  // namespace rrtbench::cli
