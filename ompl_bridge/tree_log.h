#pragma once
// What OMPL's control::RRT does not keep but `--tree-out` and the tree-equality tests need:
// for every extension, in order, the vertex it grew from, the input and the sample x_rand, and
// the new vertex's state as OMPL stores it. control::RRT calls the directed control sampler and
// then the goal once per extension, so the k-th entries of both lists are the same vertex.
#include <unordered_map>
#include <vector>

#include <ompl/base/State.h>

#include "core/state.h"
#include "core/planning/tree.h"

namespace rrtbench::omplbridge {

struct TreeLog {
  struct Extension {
    const ompl::base::State* from = nullptr;
    int input = -1;
    State sample{};
  };
  std::vector<Extension> extensions;               // from the directed control sampler
  std::vector<const ompl::base::State*> vertices;  // from the goal: the new vertices' states

  void reserve(int n) {
    extensions.reserve(n);
    vertices.reserve(n);
  }
  void clear() {
    extensions.clear();
    vertices.clear();
  }
  /// The tree in rrtbench's numbering (root 0, then vertices in the order they were added);
  /// `state_of` reads an OMPL state. Valid only while the planner still holds its motions.
  template <class StateOf>
  Tree tree(const State& root, const StateOf& state_of) const {
    Tree t;
    t.reserve(static_cast<int>(vertices.size()) + 1);
    t.add(root, -1, -1, root);
    std::unordered_map<const ompl::base::State*, int> id;
    // The first extension can only grow from the root, the one vertex OMPL copied itself.
    if (!extensions.empty()) id[extensions.front().from] = 0;
    for (std::size_t k = 0; k < vertices.size(); ++k) {
      const Extension& e = extensions.at(k);
      id[vertices[k]] = t.add(state_of(vertices[k]), id.at(e.from), e.input, e.sample);
    }
    return t;
  }
};

}  // namespace rrtbench::omplbridge
