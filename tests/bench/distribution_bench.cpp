// Bin draws for the custom distributions (Google Benchmark): the alias table against the
// paper's discrete rejection sampling (uniform proposal over all bins), on histograms shaped
// like the paper's:
//   1d        a 10-bin marginal of C-PDF (m = 541, task 1's size), 10 of 10 bins non-empty;
//   3d        a C*-PDF joint of 10^3 cells from m = 2110 samples (task 4's size);
//   6d_b10    a C*-PDF joint of 10^6 cells from m = 134 samples (task 5's size, 10 bins);
//   6d_b4     the same samples with 4 bins a dimension, 4^6 = 4096 cells.
// The joint samples are synthetic stand-ins for X_path: noisy straight paths between random
// points of the unit cube (see path_samples), built through make_distribution as the collect
// command builds them. items/s is draws per second; "accept" is draws / proposals (1 for the
// alias table), "cells" the non-empty cells, "domain" all cells.
//
// BM_LearnedSampler: the samplers beyond the paper (halton, gmm, kde) on the tasks' own
// distributions.
//
// BM_CustomSampler / BM_CustomJointSampler time whole x_rand samples through the Sampler
// interface, as Rrt::plan calls them, for comparison with an RRT iteration (~6.6 us on task 1).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "core/distribution.h"
#include "core/distribution_file.h"
#include "core/samplers/sampler_registry.h"
#include "core/scenario.h"
#include "core/random.h"
#include "core/samplers/custom_joint_sampler.h"
#include "core/samplers/custom_sampler.h"
#include "core/samplers/discrete_draw.h"
#include "tests/learned_sections.h"

namespace rrtbench {
namespace {

StateSpace unit_space(int dim) {
  StateSpace s;
  s.dim = dim;
  for (int i = 0; i < dim; ++i) {
    s.names.push_back(std::string(1, 'q') += std::to_string(i));  // (GCC 12 -Wrestrict misfires on "q" + ...)
    s.is_angle.push_back(false);
    s.lower[i] = 0.0;
    s.upper[i] = 1.0;
  }
  return s;
}

// `paths` noisy straight paths of `per_path` points each between random points of the unit
// cube (clamped to it); noise is the half-width of a uniform perturbation per coordinate.
std::vector<State> path_samples(int dim, int paths, int per_path, double noise, std::uint64_t seed) {
  Rng rng(seed);
  std::vector<State> out;
  for (int p = 0; p < paths; ++p) {
    State a{}, b{};
    for (int i = 0; i < dim; ++i) {
      a[i] = rng.uniform01();
      b[i] = rng.uniform01();
    }
    for (int k = 0; k < per_path; ++k) {
      const double t = (k + 0.5) / per_path;
      State s{};
      for (int i = 0; i < dim; ++i)
        s[i] = std::clamp(a[i] + t * (b[i] - a[i]) + noise * (2.0 * rng.uniform01() - 1.0), 0.0, 1.0);
      out.push_back(s);
    }
  }
  return out;
}

struct Case {
  StateSpace space;
  Distribution dist;
};

const Case& get_case(const std::string& name) {
  static std::map<std::string, Case> cases = [] {
    std::map<std::string, Case> out;
    auto add = [&](const std::string& n, int dim, std::vector<State> s, int bins, int joint_bins) {
      Case c;
      c.space = unit_space(dim);
      c.dist = make_distribution(n, 0, c.space, std::move(s), bins, joint_bins);
      out.emplace(n, std::move(c));
    };
    // 3-D C-PDF-like: m = 541 over 5 paths, marginals of 10 bins.
    add("3d_cpdf", 3, path_samples(3, 5, 108, 0.05, 1), 10, 10);
    add("3d", 3, path_samples(3, 10, 211, 0.08, 2), 10, 10);
    const std::vector<State> six = path_samples(6, 2, 67, 0.05, 3);
    add("6d_b10", 6, six, 10, 10);
    add("6d_b4", 6, six, 10, 4);
    return out;
  }();
  return cases.at(name);
}

// The 1-D case: a peaked 10-bin marginal, m = 541.
const std::vector<std::uint64_t> k1dCounts = {3, 12, 40, 95, 130, 110, 80, 45, 20, 6};

DiscreteDraw make_draw(const std::string& which, DrawMethod m) {
  if (which == "1d") return DiscreteDraw::from_dense(k1dCounts, m);
  const Distribution& d = get_case(which).dist;
  std::vector<DiscreteDraw::Entry> entries;
  for (const JointCell& c : joint_of(d).cells) entries.push_back({c.cell, c.count});
  return DiscreteDraw::from_sparse(d.joint_cell_count(), entries, m);
}

void BM_BinDraw(benchmark::State& state, const std::string& which, DrawMethod method) {
  DiscreteDraw draw = make_draw(which, method);
  Rng rng(12345);
  std::uint64_t sink = 0;
  for (auto _ : state) {
    sink += draw.draw(rng);
    benchmark::DoNotOptimize(sink);
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["accept"] =
      static_cast<double>(draw.draws()) / static_cast<double>(std::max<std::uint64_t>(draw.proposals(), 1));
  state.counters["accept_expected"] = method == DrawMethod::kAlias ? 1.0 : draw.acceptance_probability();
  state.counters["cells"] = static_cast<double>(draw.nonempty());
  state.counters["domain"] = static_cast<double>(draw.domain());
}
BENCHMARK_CAPTURE(BM_BinDraw, 1d_alias, std::string("1d"), DrawMethod::kAlias);
BENCHMARK_CAPTURE(BM_BinDraw, 1d_rejection, std::string("1d"), DrawMethod::kRejection);
BENCHMARK_CAPTURE(BM_BinDraw, 3d_alias, std::string("3d"), DrawMethod::kAlias);
BENCHMARK_CAPTURE(BM_BinDraw, 3d_rejection, std::string("3d"), DrawMethod::kRejection);
BENCHMARK_CAPTURE(BM_BinDraw, 6d_b10_alias, std::string("6d_b10"), DrawMethod::kAlias);
BENCHMARK_CAPTURE(BM_BinDraw, 6d_b10_rejection, std::string("6d_b10"), DrawMethod::kRejection)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_BinDraw, 6d_b4_alias, std::string("6d_b4"), DrawMethod::kAlias);
BENCHMARK_CAPTURE(BM_BinDraw, 6d_b4_rejection, std::string("6d_b4"), DrawMethod::kRejection);

void BM_CustomSampler(benchmark::State& state, DrawMethod method) {
  const Case& c = get_case("3d_cpdf");
  CustomSampler custom(c.space, c.dist, method, 0.0);
  Sampler& sampler = custom;  // through the interface, as Rrt::plan calls it
  Rng rng(777);
  for (auto _ : state) {
    const State s = sampler.sample(rng);
    benchmark::DoNotOptimize(s);
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["accept"] =
      static_cast<double>(custom.bin_draws()) / static_cast<double>(custom.proposals());
}
BENCHMARK_CAPTURE(BM_CustomSampler, 3d_alias, DrawMethod::kAlias);
BENCHMARK_CAPTURE(BM_CustomSampler, 3d_rejection, DrawMethod::kRejection);

void BM_CustomJointSampler(benchmark::State& state, const std::string& which, DrawMethod method) {
  const Case& c = get_case(which);
  CustomJointSampler joint(c.space, c.dist, method, 0.0);
  Sampler& sampler = joint;
  Rng rng(778);
  for (auto _ : state) {
    const State s = sampler.sample(rng);
    benchmark::DoNotOptimize(s);
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["accept"] =
      static_cast<double>(joint.cell_draws()) / static_cast<double>(joint.proposals());
}
BENCHMARK_CAPTURE(BM_CustomJointSampler, 3d_alias, std::string("3d"), DrawMethod::kAlias);
BENCHMARK_CAPTURE(BM_CustomJointSampler, 3d_rejection, std::string("3d"), DrawMethod::kRejection);
BENCHMARK_CAPTURE(BM_CustomJointSampler, 6d_b10_alias, std::string("6d_b10"), DrawMethod::kAlias);
BENCHMARK_CAPTURE(BM_CustomJointSampler, 6d_b10_rejection, std::string("6d_b10"), DrawMethod::kRejection)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_CustomJointSampler, 6d_b4_alias, std::string("6d_b4"), DrawMethod::kAlias);
BENCHMARK_CAPTURE(BM_CustomJointSampler, 6d_b4_rejection, std::string("6d_b4"), DrawMethod::kRejection);

// One x_rand from each sampler beyond the paper, through the registry and the Sampler interface
// as Rrt::plan calls it, on the committed distribution of task 1 (3-D, m = 769) or task 5 (6-D,
// m = 107). "redrawn" is the share of draws that fell outside the bounds and were drawn again.
void BM_LearnedSampler(benchmark::State& state, const std::string& name, int task) {
  const std::string root = RRTBENCH_SOURCE_DIR;
  static std::map<int, std::pair<Scenario, Distribution>> loaded;
  if (!loaded.count(task)) {
    ScenarioLoad load = load_scenario_file(root + "/scenarios/task" + std::to_string(task) + ".json");
    if (!load.scenario) {
      state.SkipWithError("the task's scenario does not load");
      return;
    }
    Distribution d = load_distribution_file(root + "/results/distributions/task" + std::to_string(task) + ".json", *load.scenario);
    loaded.emplace(task, std::pair{std::move(*load.scenario), std::move(d)});
  }
  const auto& [scenario, dist] = loaded.at(task);
  const SamplerSpec& spec = sampler_spec(name);
  auto sampler = spec.make({&scenario.space, scenario.goal, 0.05, spec.needs_distribution ? &dist : nullptr, Json::object()});
  Rng rng(779);
  for (auto _ : state) {
    const State s = sampler->sample(rng);
    benchmark::DoNotOptimize(s);
  }
  state.SetItemsProcessed(state.iterations());
  const Json counted = sampler->counters();
  if (counted.contains("redrawn"))
    state.counters["redrawn"] = counted["redrawn"].get<double>() / counted["draws"].get<double>();
}
BENCHMARK_CAPTURE(BM_LearnedSampler, halton_task1, std::string("halton"), 1);
BENCHMARK_CAPTURE(BM_LearnedSampler, gmm_task1, std::string("gmm"), 1);
BENCHMARK_CAPTURE(BM_LearnedSampler, kde_task1, std::string("kde"), 1);
BENCHMARK_CAPTURE(BM_LearnedSampler, halton_task5, std::string("halton"), 5);
BENCHMARK_CAPTURE(BM_LearnedSampler, gmm_task5, std::string("gmm"), 5);
BENCHMARK_CAPTURE(BM_LearnedSampler, kde_task5, std::string("kde"), 5);
BENCHMARK_CAPTURE(BM_LearnedSampler, uniform_task5, std::string("uniform"), 5);
BENCHMARK_CAPTURE(BM_LearnedSampler, custom_task5, std::string("custom"), 5);

}  // namespace
}  // namespace rrtbench
