// The run engine (runner/engine/engine.h) on its own: results that depend on the runs and not on
// the threads, a failed run named by its key, a unit's errors named by its scenario, results
// that keep their detail only when asked, and a test-only sampler plugged in from this file.
#include <gtest/gtest.h>

#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/samplers/sampler_registry.h"
#include "runner/engine/engine.h"
#include "runner/engine/planners.h"
#include "runner/engine/sink.h"
#include "tests/test_support.h"

namespace rrtbench::cli {
namespace {

using testing::NanSampler;  // the planner refuses its draws: a sample at no finite distance

// A sampler of this test's own, as a registry entry would declare it; the engine takes any spec.
const SamplerSpec& nan_sampler_spec() {
  static const SamplerSpec spec{.name = "nan",
                                .description = "every draw NaN (test only)",
                                .needs_distribution = false,
                                .params = {},
                                .build = [](const SamplerInputs&) -> std::unique_ptr<Sampler> {
                                  return std::make_unique<NanSampler>();
                                }};
  return spec;
}

struct Counting : RunSink {
  std::atomic<int> runs{0};
  std::atomic<int> with_paths{0};
  void on_run(const RunResult& r, const RunView& run) override {
    ++runs;
    if (r.detail && r.success() && !r.detail->outcome.path.empty() && run.tree.size() > 0) ++with_paths;
  }
};

class Engine : public ::testing::Test {
 protected:
  Scenario scenario = testing::load_or_die("scenarios/task1.json");
  RunUnit unit() const {
    RunUnit u;
    u.scenario = &scenario;
    u.queries = 3;
    u.planners = {PlannerSetup{"rrt", &registered_planner("rrt"), std::nullopt}};
    u.samplers = {SamplerSetup{"uniform", &sampler_spec("uniform"), Json::object()},
                  SamplerSetup{"goal-bias", &sampler_spec("goal-bias"), Json::object()}};
    return u;
  }
  std::vector<EngineRun> runs() const {
    std::vector<EngineRun> out;
    for (int s = 0; s < 2; ++s)
      for (int q = 0; q < 3; ++q)
        for (int k = 0; k < 2; ++k) {
          RunKey key{scenario.name, "base", "rrt", s == 0 ? "uniform" : "goal-bias", q, k};
          out.push_back(EngineRun{0, 0, s, key, run_seed(5, key.identity())});
        }
    return out;
  }
};

// The non-timing metrics of every run, in run order.
std::vector<MetricValues> untimed(const std::vector<RunResult>& results) {
  std::vector<MetricValues> out;
  for (const RunResult& r : results) {
    MetricValues v;
    for (std::size_t m = 0; m < run_metrics().size(); ++m)
      if (!run_metrics()[m].timing) v.push_back(r.metrics[m]);
    out.push_back(v);
  }
  return out;
}

TEST_F(Engine, ResultsComeInRunOrderWhateverTheThreads) {
  RunEngine one({unit()}, 1), three({unit()}, 3);
  Counting sink;
  const std::vector<RunResult> a = one.run(runs(), {&sink}), b = three.run(runs(), {});
  ASSERT_EQ(a.size(), runs().size());
  EXPECT_EQ(sink.runs, static_cast<int>(runs().size()));
  EXPECT_GT(sink.with_paths, 0);  // the sinks see the paths
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].key, runs()[i].key);
    EXPECT_EQ(a[i].seed, runs()[i].seed);
    EXPECT_EQ(a[i].start, b[i].start);
  }
  EXPECT_EQ(untimed(a), untimed(b));
  // The same run alone, in an engine of its own, gives the same result (a run replays alone).
  RunEngine alone({unit()}, 1);
  const std::vector<RunResult> c = alone.run({runs()[7]}, {});
  EXPECT_EQ(untimed(c).front(), untimed(a)[7]);
}

TEST_F(Engine, ResultsKeepTheirDetailOnlyWhenAskedAndNeverTheirPaths) {
  RunEngine engine({unit()}, 2);
  for (const RunResult& r : engine.run(runs(), {}, true)) {
    ASSERT_TRUE(r.detail);
    EXPECT_EQ(r.detail->sampler_component, r.key.sampler);
    EXPECT_EQ(r.detail->planner_component, "rrt");
    EXPECT_EQ(r.detail->outcome.path.capacity(), 0u);
    EXPECT_EQ(r.detail->outcome.first_path.capacity(), 0u);
  }
  for (const RunResult& r : engine.run(runs(), {}, false)) EXPECT_FALSE(r.detail);
}

TEST_F(Engine, AFailedRunIsNamedByItsKey) {
  RunUnit u = unit();
  u.samplers.push_back(SamplerSetup{"nan", &nan_sampler_spec(), Json::object()});
  RunEngine engine({u}, 2);
  const RunKey key{scenario.name, "base", "rrt", "nan", 1, 0};
  try {
    (void)engine.run({EngineRun{0, 0, 0, runs()[0].key, 1}, EngineRun{0, 0, 2, key, 1}}, {});
    FAIL() << "a NaN sample was planned";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(key.text() + ": "), std::string::npos) << e.what();
  }
}

TEST_F(Engine, AUnitThatCannotRunIsRefusedNamingItsScenarioAndVariant) {
  RunUnit bad_start = unit();
  bad_start.variant = "v1";
  bad_start.own_start = State{-5.0, 0.3, 0.0};  // outside the bounds
  try {
    RunEngine engine({unit(), bad_start}, 1);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("task1 variant v1: its start is outside"), std::string::npos) << e.what();
  }
  // A learned sampler with neither a distribution nor a collection: refused before any run.
  RunUnit learned = unit();
  learned.samplers.push_back(SamplerSetup{"custom", &sampler_spec("custom"), sampler_spec("custom").resolve_params(Json::object())});
  RunEngine engine({learned}, 1);
  Counting sink;
  try {
    (void)engine.run({runs()[0], EngineRun{0, 0, 2, RunKey{scenario.name, "base", "rrt", "custom", 0, 0}, 1}}, {&sink});
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("sampler custom needs a learned distribution and has none"), std::string::npos)
        << e.what();
  }
  EXPECT_EQ(sink.runs, 0);
}

}  // namespace
}  // namespace rrtbench::cli
