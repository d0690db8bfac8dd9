#pragma once
// The motion inside one tree edge, for figures: a car's edge is an arc, not the straight segment
// between its vertices. Off the planner's path (it allocates).
#include <vector>

#include "core/models/model.h"

namespace rrtbench {

/// The states strictly inside one planner step from `x` under `input`: `segments - 1` of them,
/// at times step.step_s * k / segments for k = 1 .. segments - 1, angles wrapped. They come
/// from the model's own integration, RK4 on its derivative, with step.substeps * segments
/// steps (refined, so that an arc drawn through them looks like one); the step's end is the
/// child vertex itself. Throws std::invalid_argument unless segments >= 1.
std::vector<State> edge_interior(const Model& model, const StepParams& step, const State& x, int input,
                                 int segments);

}  // namespace rrtbench
