#pragma once
// The search tree, as parallel arrays indexed by vertex id (the root is 0). Every vertex keeps
// the sample x_rand that generated it: Algorithm 1 (GET_PAIR) reads it back. A planner that
// prunes (SST) marks a vertex removed instead of erasing it, so ids stay valid and a path found
// earlier can still be read; live_vertices() counts the tree as it stands.
#include <cstdint>
#include <vector>

#include "core/state.h"

namespace rrtbench {

struct Tree {
  std::vector<State> state;
  std::vector<int> parent;  // -1 for the root
  std::vector<int> input;   // index of the input that led here from the parent; -1 for the root
  std::vector<State> sample;
  std::vector<std::uint8_t> removed;  // 1 once pruned
  int removed_count = 0;

  int size() const { return static_cast<int>(state.size()); }
  int live_vertices() const { return size() - removed_count; }
  void reserve(int n) {
    state.reserve(n);
    parent.reserve(n);
    input.reserve(n);
    sample.reserve(n);
    removed.reserve(n);
  }
  void clear() {
    state.clear();
    parent.clear();
    input.clear();
    sample.clear();
    removed.clear();
    removed_count = 0;
  }
  int add(const State& s, int parent_id, int input_id, const State& from_sample) {
    state.push_back(s);
    parent.push_back(parent_id);
    input.push_back(input_id);
    sample.push_back(from_sample);
    removed.push_back(0);
    return size() - 1;
  }
  /// Precondition: v is live.
  void remove(int v) {
    removed[v] = 1;
    ++removed_count;
  }
  /// Vertex ids from the root to `v`, inclusive (one allocation).
  std::vector<int> path_to(int v) const {
    std::size_t n = 0;
    for (int u = v; u >= 0; u = parent[u]) ++n;
    std::vector<int> path(n);
    for (int u = v; u >= 0; u = parent[u]) path[--n] = u;
    return path;
  }
};

}  // namespace rrtbench
