#pragma once
// A tree as CSV (`plan --tree-out`): one row per vertex with its parent, input, whether it is on
// the path, whether it was pruned, its state and the sample x_rand that produced it; and its
// edges' motion (`plan --edges-out`): the states inside each edge.
#include <string>
#include <vector>

#include "core/models/model.h"
#include "core/state.h"
#include "core/planning/tree.h"

namespace rrtbench::cli {

std::string tree_csv(const Tree& tree, const StateSpace& space, const std::vector<int>& path);

/// The segments an edge is cut into by edges_csv: 7 states inside each planner step.
inline constexpr int kEdgeSegments = 8;

/// One row per state inside an edge (core/models/edge_path.h), edges in vertex order: the child
/// vertex, k = 1 .. kEdgeSegments - 1 along the edge, the state. The edge into vertex v runs
/// from its parent's state through rows k = 1, 2, ... to v's own state.
std::string edges_csv(const Tree& tree, const StateSpace& space, const Model& model, const StepParams& step);

}  // namespace rrtbench::cli
