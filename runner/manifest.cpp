#include "runner/manifest.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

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
  manifest["runs_csv_version"] = runs_csv_version();
  write_file_atomically(dir + "/manifest.json", manifest.dump(2) + "\n");
}

namespace {

OrderedJson read_ordered_json(const std::filesystem::path& file) {
  const std::string text = read_text_file_or_throw(file.string());
  try {
    return OrderedJson::parse(text);
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(file.string() + ": not JSON (" + e.what() + ")");
  }
}

// The values of `key` in `objects`, each once, in order, joined with " + ".
std::string joined(const std::vector<OrderedJson>& objects, const std::string& key) {
  std::vector<std::string> seen;
  for (const OrderedJson& o : objects) {
    if (!o.is_object() || !o.contains(key)) continue;
    const std::string v = o[key].is_string() ? o[key].get<std::string>() : o[key].dump();
    if (std::find(seen.begin(), seen.end(), v) == seen.end()) seen.push_back(v);
  }
  std::string out;
  for (const std::string& v : seen) out += (out.empty() ? "" : " + ") + v;
  return out;
}

}  // namespace

bool write_merge_manifest(const std::string& dir, const std::vector<std::string>& inputs, std::size_t runs) {
  namespace fs = std::filesystem;
  const fs::path first_config = fs::path(inputs.front()) / "run_config.json";
  if (!fs::exists(first_config)) return false;
  OrderedJson config = read_ordered_json(first_config);
  if (!config.is_object()) throw std::runtime_error(first_config.string() + ": not a JSON object");
  OrderedJson merged_config;
  for (const auto& [key, value] : config.items()) {  // "shards" where "shard" was, the rest in order
    if (key == "shard")
      merged_config["shards"] = inputs.size();
    else
      merged_config[key] = value;
  }
  std::vector<OrderedJson> manifests, machines;
  OrderedJson listed = OrderedJson::array();
  double wall = 0.0, planner = 0.0;
  bool dirty = false;
  for (const std::string& in : inputs) {
    const fs::path file = fs::path(in) / "manifest.json";
    OrderedJson entry;
    entry["directory"] = in;
    if (fs::exists(file)) {
      const OrderedJson m = read_ordered_json(file);
      if (!m.is_object()) throw std::runtime_error(file.string() + ": not a JSON object");
      for (const char* key : {"git_commit", "git_dirty", "machine", "jobs", "runs", "wall_time_s", "planner_time_s"})
        if (m.contains(key)) entry[key] = m[key];
      wall += m.value("wall_time_s", 0.0);
      planner += m.value("planner_time_s", 0.0);
      dirty = dirty || m.value("git_dirty", false);
      manifests.push_back(m);
      if (m.contains("machine")) machines.push_back(m["machine"]);
    }
    listed.push_back(entry);
  }
  OrderedJson manifest;
  manifest["rrtbench"] = "table";
  manifest["git_commit"] = manifests.empty() ? std::string("unknown") : joined(manifests, "git_commit");
  manifest["git_dirty"] = dirty;
  manifest["merged_by"] = git_commit() + (git_dirty() ? " (with uncommitted changes)" : "");
  manifest["config"] = merged_config;
  OrderedJson machine = OrderedJson::object();
  if (!machines.empty())
    for (const auto& item : machines.front().items()) {
      // (named, not structured bindings: clang 14, which builds the fuzz targets, cannot capture those)
      const std::string& key = item.key();
      const OrderedJson& value = item.value();
      const bool same = std::all_of(machines.begin(), machines.end(), [&](const OrderedJson& m) { return m.contains(key) && m[key] == value; });
      machine[key] = same ? value : OrderedJson(joined(machines, key));
    }
  manifest["machine"] = machine;
  manifest["runs"] = runs;
  manifest["wall_time_s"] = wall;  // the inputs' added up: the work, not how long it took on the cluster
  manifest["planner_time_s"] = planner;
  manifest["inputs"] = listed;
  manifest["runs_csv_version"] = runs_csv_version();  // of the merged runs.csv, which this rrtbench writes
  write_file_atomically(dir + "/manifest.json", manifest.dump(2) + "\n");
  return true;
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
