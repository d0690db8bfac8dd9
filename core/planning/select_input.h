#pragma once
// MSL's SelectInput (rrt.C), shared by the planners that extend towards a sample with it (Rrt,
// and Sst with extension "select_input"): every input is tried for one planner step from
// x_near; d_min starts at metric(x_near, x_rand), so a candidate must get strictly closer to
// x_rand than x_near is; it must differ from x_near; the validity check runs only for a
// candidate that beats the best so far; ties keep the earlier input.
#include <cstdint>
#include <vector>

#include "core/planning/problem.h"

namespace rrtbench {

/// select_input's scratch, one entry per input: the end states and, when the model composes
/// them, their headings' rotations (which the validity test then uses), or, when the model
/// estimates positions (Model::estimate_all), their error bounds and what makes them exact.
struct Candidates {
  explicit Candidates(int inputs)
      : states(static_cast<std::size_t>(inputs)),
        rotations(static_cast<std::size_t>(inputs)),
        position_error(static_cast<std::size_t>(inputs)),
        estimates(static_cast<std::size_t>(inputs) * kPositionEstimateValues) {}
  std::vector<State> states;
  std::vector<HeadingRotation> rotations;
  std::vector<double> position_error;
  std::vector<double> estimates;
};

/// The chosen input, or -1 when no candidate improves (then *x_new is untouched); *x_new
/// receives the end state. Adds the validity tests it ran to *checks.
/// `scratch` holds at least problem.model->input_count() entries; nothing allocates.
int select_input(const Problem& problem, const State& x_near, const State& x_rand, Candidates& scratch,
                 State* x_new, std::int64_t* checks);

}  // namespace rrtbench
