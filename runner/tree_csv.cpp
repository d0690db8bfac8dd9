#include "runner/tree_csv.h"

#include <sstream>

#include "core/models/edge_path.h"

namespace rrtbench::cli {

std::string tree_csv(const Tree& tree, const StateSpace& space, const std::vector<int>& path) {
  std::vector<bool> on_path(static_cast<std::size_t>(tree.size()), false);
  for (int v : path) on_path[v] = true;
  std::ostringstream out;
  out.precision(17);
  out << "id,parent,input,on_path,removed";
  for (const auto& n : space.names) out << "," << n;
  for (const auto& n : space.names) out << ",sample_" << n;
  out << "\n";
  for (int v = 0; v < tree.size(); ++v) {
    out << v << "," << tree.parent[v] << "," << tree.input[v] << "," << (on_path[v] ? 1 : 0) << "," << static_cast<int>(tree.removed[v]);
    for (int i = 0; i < space.dim; ++i) out << "," << tree.state[v][i];
    for (int i = 0; i < space.dim; ++i) out << "," << tree.sample[v][i];
    out << "\n";
  }
  return out.str();
}

std::string edges_csv(const Tree& tree, const StateSpace& space, const Model& model, const StepParams& step) {
  std::ostringstream out;
  out.precision(17);
  out << "vertex,k";
  for (const auto& n : space.names) out << "," << n;
  out << "\n";
  for (int v = 1; v < tree.size(); ++v) {
    const std::vector<State> inside = edge_interior(model, step, tree.state[tree.parent[v]], tree.input[v], kEdgeSegments);
    for (std::size_t k = 0; k < inside.size(); ++k) {
      out << v << "," << k + 1;
      for (int i = 0; i < space.dim; ++i) out << "," << inside[k][i];
      out << "\n";
    }
  }
  return out.str();
}

}  // namespace rrtbench::cli
