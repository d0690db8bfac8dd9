// Claims judged on paired per-query differences (runner/tables.h).
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <stdexcept>
#include <tuple>

#include "runner/csv.h"
#include "runner/tables.h"

namespace rrtbench::cli {

ClaimResult evaluate_claim(const std::vector<RunResult>& rows, const Claim& claim) {
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  const RunMetricSpec* metric = table_metric(claim.metric);
  if (!metric) throw std::invalid_argument("unknown metric " + claim.metric);
  const bool over_successes = metric->summary == MetricSummary::kMeanOverSuccesses;
  const std::string task = paper_task_name(claim.task);
  std::map<int, std::vector<double>> a, b;  // query -> the metric of its (successful) trials
  std::map<std::pair<bool, int>, int> runs;  // (side a, query) -> its runs
  bool unrecorded = false;                   // a run that counts has the metric NaN
  for (const RunResult& r : rows) {
    if (r.key.task != task || r.key.planner != claim.planner || r.key.variant != kBaseVariant) continue;
    auto* side = r.key.sampler == claim.sampler_a ? &a : r.key.sampler == claim.sampler_b ? &b : nullptr;
    if (!side) continue;
    auto& values = (*side)[r.key.query];
    ++runs[{side == &a, r.key.query}];
    if (over_successes && !r.success()) continue;
    values.push_back(r.metric(metric->column));
    unrecorded = unrecorded || std::isnan(values.back());
  }
  ClaimResult out;
  out.difference = {kNaN, kNaN, kNaN};
  if (a.empty() || b.empty()) {
    out.verdict = "not run";
    return out;
  }
  if (unrecorded) {  // the runs of an older runs.csv without the metric: nothing to judge it on
    out.verdict = "not recorded";
    return out;
  }
  auto mean = [](const std::vector<double>& v) {
    double s = 0.0;
    for (double x : v) s += x;
    return s / static_cast<double>(v.size());
  };
  std::vector<double> differences;
  for (const auto& [query, va] : a) {
    const auto it = b.find(query);
    if (it == b.end() || va.empty() || it->second.empty()) continue;
    differences.push_back(mean(va) - mean(it->second));
    out.trials_per_query = std::max({out.trials_per_query, runs[{true, query}], runs[{false, query}]});
  }
  out.n_queries = static_cast<int>(differences.size());
  out.verdict = "inconclusive";
  if (differences.empty()) return out;
  out.difference = mean_interval(differences);
  if (differences.size() < 2) {  // one query: no interval
    out.difference.lower = out.difference.upper = kNaN;
    return out;
  }
  double ss = 0.0;
  for (double d : differences) ss += (d - out.difference.estimate) * (d - out.difference.estimate);
  out.queries_to_decide = samples_to_decide(out.difference.estimate, std::sqrt(ss / static_cast<double>(differences.size() - 1)),
                                            kMaxQueriesToDecide);
  const bool above = out.difference.lower > 0.0, below = out.difference.upper < 0.0;
  if (claim.direction == '>')
    out.verdict = above ? "holds" : below ? "does not hold" : "inconclusive";
  else
    out.verdict = below ? "holds" : above ? "does not hold" : "inconclusive";
  return out;
}

std::string claims_csv(const std::vector<Claim>& claims, const std::vector<PaperCell>& paper,
                       const std::vector<RunResult>& rows) {
  std::map<std::tuple<int, std::string, std::string>, double> paper_value;
  for (const PaperCell& c : paper) paper_value[{c.task, c.sampler, c.metric}] = c.value;
  std::string out = csv_line({"id", "task", "planner", "metric", "sampler_a", "direction", "sampler_b",
                              "paper_a", "paper_b", "paper_agrees", "n_queries", "estimate", "ci_low",
                              "ci_high", "verdict", "trials_per_query", "queries_to_decide", "description"});
  for (const Claim& c : claims) {
    // The paper's figures are for its planner only.
    const bool papers = c.planner == kDefaultPlanner;
    const auto a = papers ? paper_value.find({c.task, c.sampler_a, c.metric}) : paper_value.end();
    const auto b = papers ? paper_value.find({c.task, c.sampler_b, c.metric}) : paper_value.end();
    const bool both = a != paper_value.end() && b != paper_value.end();
    std::string agrees;
    if (both) agrees = (c.direction == '>' ? a->second > b->second : a->second < b->second) ? "true" : "false";
    const ClaimResult r = evaluate_claim(rows, c);
    const bool judged = r.verdict != "not run" && r.verdict != "not recorded";
    out += csv_line({c.id, paper_task_name(c.task), c.planner, c.metric, c.sampler_a, std::string(1, c.direction),
                     c.sampler_b, a == paper_value.end() ? "" : table_number(a->second),
                     b == paper_value.end() ? "" : table_number(b->second), agrees,
                     judged ? std::to_string(r.n_queries) : "", table_number(r.difference.estimate),
                     table_number(r.difference.lower), table_number(r.difference.upper), r.verdict,
                     judged ? std::to_string(r.trials_per_query) : "",
                     r.queries_to_decide < 0 ? "" : std::to_string(r.queries_to_decide), c.description});
  }
  return out;
}

}  // namespace rrtbench::cli
