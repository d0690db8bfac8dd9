#pragma once
// A tree as CSV (`plan --tree-out`): one row per vertex with its parent, input, whether it is on
// the path, whether it was pruned, its state and the sample x_rand that produced it.
#include <string>
#include <vector>

#include "core/state.h"
#include "core/planning/tree.h"

namespace rrtbench::cli {

std::string tree_csv(const Tree& tree, const StateSpace& space, const std::vector<int>& path);

}  // namespace rrtbench::cli
