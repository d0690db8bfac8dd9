// The C++ density fits for tests/density_oracle.py, which checks them against scikit-learn:
//   density_oracle_tool gmm K POINTS.csv         EM with K components (GmmFitOptions' defaults)
//   density_oracle_tool gmm bic POINTS.csv       the BIC choice over 1-8 components
//   density_oracle_tool kde POINTS.csv QUERY.csv  Scott's bandwidth and the log density at each query
// POINTS.csv: one point a line, coordinates comma-separated, no header. Prints one JSON object.
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>

#include "core/gaussian_mixture.h"
#include "core/json_reader.h"
#include "core/kernel_density.h"

namespace {

std::vector<rrtbench::State> read_points(const std::string& path, int& dim) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open");
  std::vector<rrtbench::State> out;
  std::string line;
  dim = 0;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    rrtbench::State s{};
    std::stringstream fields(line);
    std::string f;
    int i = 0;
    while (std::getline(fields, f, ',')) s.at(static_cast<std::size_t>(i++)) = std::stod(f);
    if (dim != 0 && i != dim) throw std::runtime_error(path + ": rows of different lengths");
    dim = i;
    out.push_back(s);
  }
  return out;
}

nlohmann::json coords(const rrtbench::State& s, int dim) { return std::vector<double>(s.begin(), s.begin() + dim); }

nlohmann::json mixture_json(const rrtbench::GmmFit& fit) {
  const int dim = fit.mixture.dim;
  nlohmann::json out, comps = nlohmann::json::array();
  for (const auto& g : fit.mixture.components) {
    nlohmann::json cov = nlohmann::json::array();
    for (int r = 0; r < dim; ++r) {
      std::vector<double> row;
      for (int c = 0; c < dim; ++c) row.push_back(g.covariance[static_cast<std::size_t>(r * rrtbench::kMaxStateDim + c)]);
      cov.push_back(row);
    }
    comps.push_back({{"weight", g.weight}, {"mean", coords(g.mean, dim)}, {"covariance", cov}});
  }
  out["components"] = comps;
  out["mean_log_likelihood"] = fit.mean_log_likelihood;
  out["converged"] = fit.converged;
  out["bic"] = nlohmann::json::array();
  for (double b : fit.bic) out["bic"].push_back(std::isfinite(b) ? nlohmann::json(b) : nlohmann::json(nullptr));
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const std::vector<std::string> a(argv + 1, argv + argc);
    int dim = 0;
    if (a.size() == 3 && a[0] == "gmm") {
      const auto points = read_points(a[2], dim);
      const rrtbench::GmmFit fit = a[1] == "bic" ? rrtbench::fit_gaussian_mixture(points, dim)
                                                 : rrtbench::fit_gaussian_mixture_k(points, dim, std::stoi(a[1]), {});
      std::cout << mixture_json(fit).dump() << "\n";
      return 0;
    }
    if (a.size() == 3 && a[0] == "kde") {
      const auto points = read_points(a[1], dim);
      int qdim = 0;
      const auto queries = read_points(a[2], qdim);
      if (qdim != dim) throw std::runtime_error("queries and points differ in dimension");
      const rrtbench::State h = rrtbench::scott_bandwidth(points, dim);
      nlohmann::json out;
      out["bandwidth"] = coords(h, dim);
      out["log_density"] = nlohmann::json::array();
      for (const auto& q : queries) out["log_density"].push_back(rrtbench::kernel_log_density(points, dim, h, q));
      std::cout << out.dump() << "\n";
      return 0;
    }
    std::cerr << "usage: density_oracle_tool gmm K|bic POINTS.csv | kde POINTS.csv QUERY.csv\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "density_oracle_tool: " << e.what() << "\n";
    return 1;
  }
}
