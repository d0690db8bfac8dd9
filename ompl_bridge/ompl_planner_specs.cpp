// OMPL's planners registered beside rrtbench's (runner/engine/peer_planners.h), so that a plan, a
// table, a shard or a resume can name them as it names rrt and sst:
//   ompl-rrt             control::RRT with OMPL's own uniform sampler (and, with the section's
//                        goal_bias, its goal biasing), on OMPL RNGs seeded from the run's seed;
//   ompl-rrt-same-draws  control::RRT drawing every x_rand from the run's sampler and generator:
//                        the same work as rrt's run, so the same tree;
//   ompl-sst             control::SST with /planner/sst's radii and OMPL's own draws (x_rand and
//                        the input), on RNGs seeded from the run's seed.
// An OMPL RRT's section may set "success_rule" (msl_nearest_vertex, the default, or
// any_vertex_within_tolerance); ompl-rrt's may set "goal_bias" in [0, 1] (default 0).
#include <stdexcept>

#include <ompl/util/Console.h>

#include "core/json_reader.h"
#include "core/planning/sst.h"
#include "ompl_bridge/ompl_planner.h"
#include "ompl_bridge/ompl_sst_planner.h"
#include "runner/engine/peer_planners.h"

namespace rrtbench::cli {
namespace {

using omplbridge::OmplOptions;
using omplbridge::OmplPlanner;
using omplbridge::OmplSstPlanner;

/// An OMPL planner as a Planner: the run's start, its seed (through the generator's state at the
/// run's start) and, drawing rrtbench's samples, its sampler; its tree copied into rrtbench's
/// numbering after the run, outside the run's time (OMPL's solve alone).
template <class Ompl>
class OmplAsPlanner final : public Planner {
 public:
  template <class Options>
  OmplAsPlanner(const Problem& problem, const Options& options, bool same_draws, double goal_bias)
      : Planner(problem), ompl_(problem, options), same_draws_(same_draws), goal_bias_(goal_bias) {}

 private:
  PlanOutcome do_plan(const State& start, Sampler& sampler, Rng& rng) override {
    ompl_.set_start(start);
    PlanOutcome r;
    if constexpr (std::is_same_v<Ompl, OmplSstPlanner>)
      r = ompl_.plan(rng.state());
    else
      r = same_draws_ ? ompl_.plan(sampler, rng) : ompl_.plan(rng.state(), goal_bias_);
    mutable_tree() = ompl_.tree();
    return r;
  }

  Ompl ompl_;
  bool same_draws_;
  double goal_bias_;
};

// The section's {"success_rule"?, "goal_bias"?}, each checked; `goal_bias` only where allowed.
void check_rrt_section(const JsonContext& ctx, const Json& section, const std::string& pointer, bool goal_bias) {
  if (!section.is_object()) {
    ctx.error(pointer, "expected an object");
    return;
  }
  for (const auto& [key, value] : section.items()) {
    const std::string at = json_pointer_child(pointer, key);
    if (key == "success_rule") {
      try {
        (void)omplbridge::parse_success_rule(value.is_string() ? value.get<std::string>() : value.dump());
      } catch (const std::invalid_argument& e) {
        ctx.error(at, e.what());
      }
    } else if (key == "goal_bias" && goal_bias) {
      if (!value.is_number() || !(value.get<double>() >= 0.0 && value.get<double>() <= 1.0))
        ctx.error(at, "expected a number in [0, 1]");
    } else {
      ctx.error(at, "unknown key (known: success_rule" + std::string(goal_bias ? ", goal_bias" : "") + ")");
    }
  }
}

std::unique_ptr<Planner> build_rrt(const Problem& problem, const Json* section, bool same_draws) {
  if (section) {
    Diagnostics problems;
    check_rrt_section(JsonContext(same_draws ? "planner ompl-rrt-same-draws" : "planner ompl-rrt", problems), *section,
                      "", !same_draws);
    if (!problems.empty()) throw std::invalid_argument(problems.front().str());
  }
  const OmplOptions options{.step_s = problem.step_s,
                            .rule = omplbridge::parse_success_rule(
                                section ? section->value("success_rule", std::string(kMslNearestVertexRule))
                                        : std::string(kMslNearestVertexRule))};
  const double goal_bias = section ? section->value("goal_bias", 0.0) : 0.0;
  return std::make_unique<OmplAsPlanner<OmplPlanner>>(problem, options, same_draws, goal_bias);
}

}  // namespace

std::vector<PlannerSpec> peer_planners() {
  // OMPL writes its informational messages to stdout, among a command's records: only its
  // warnings and errors are wanted (as rrtbench-ompl has it). Set once, as the table is built.
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  PlannerSpec rrt{
      .name = "ompl-rrt",
      .description = "OMPL's control::RRT with MSL's SelectInput and OMPL's own uniform sampler "
                     "(goal_bias in its section: OMPL's goal biasing); runs take sampler uniform",
      .success_rule = kMslNearestVertexRule,
      .section = "",
      .implementation = omplbridge::planner_name(),
      .sampling = "ompl",
      .needs_section = false,
      .check_section = [](const JsonContext& ctx, const Json& section, const std::string& pointer,
                          const StateSpace&) { check_rrt_section(ctx, section, pointer, true); },
      .build = [](const Problem& p, const Json* section) { return build_rrt(p, section, false); }};
  PlannerSpec same = rrt;
  same.name = "ompl-rrt-same-draws";
  same.description = "OMPL's control::RRT drawing every x_rand from the run's sampler and generator: "
                     "the same work as rrt, so the same tree";
  same.sampling = "rrtbench";
  same.check_section = [](const JsonContext& ctx, const Json& section, const std::string& pointer,
                          const StateSpace&) { check_rrt_section(ctx, section, pointer, false); };
  same.build = [](const Problem& p, const Json* section) { return build_rrt(p, section, true); };
  PlannerSpec sst{
      .name = "ompl-sst",
      .description = "OMPL's control::SST with /planner/sst's radii and OMPL's own draws (x_rand and "
                     "one random input); runs take sampler uniform",
      .success_rule = kAnyVertexRule,
      .section = "sst",
      .implementation = omplbridge::sst_planner_name(),
      .sampling = "ompl",
      .needs_section = true,
      .check_section = [](const JsonContext& ctx, const Json& section, const std::string& pointer,
                          const StateSpace&) { (void)read_sst_params(ctx, section, pointer); },
      .build = [](const Problem& p, const Json* section) -> std::unique_ptr<Planner> {
        if (!section) throw std::invalid_argument("planner ompl-sst needs the section /planner/sst");
        const omplbridge::SstSection s = omplbridge::read_sst_section(*section, p.step_s);
        return std::make_unique<OmplAsPlanner<OmplSstPlanner>>(p, s.options, false, 0.0);
      }};
  return {rrt, same, sst};
}

}  // namespace rrtbench::cli
