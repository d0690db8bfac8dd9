#pragma once
// The scenario's state space as OMPL sees it: a real vector space with the scenario's bounds
// (angles in [-pi, pi]) whose distance is the task metric, so OMPL's nearest-neighbour structure
// ranks vertices exactly as rrtbench's does. A plain SE2 space would use a different metric.
#include <algorithm>

#include <ompl/base/spaces/RealVectorStateSpace.h>

#include "core/metric.h"
#include "core/state.h"

namespace rrtbench::omplbridge {

namespace ob = ompl::base;

inline State to_state(const ob::State* s, int dim) {
  State x{};
  const double* v = s->as<ob::RealVectorStateSpace::StateType>()->values;
  std::copy_n(v, dim, x.begin());
  return x;
}

inline const double* values(const ob::State* s) {
  return s->as<ob::RealVectorStateSpace::StateType>()->values;
}

inline void from_state(const State& x, ob::State* s, int dim) {
  std::copy_n(x.begin(), dim, s->as<ob::RealVectorStateSpace::StateType>()->values);
}

class ScenarioStateSpace final : public ob::RealVectorStateSpace {
 public:
  /// `space` and `metric` must outlive this object.
  ScenarioStateSpace(const rrtbench::StateSpace& space, const Metric& metric)
      : RealVectorStateSpace(static_cast<unsigned>(space.dim)), space_(space), metric_(metric) {
    ob::RealVectorBounds bounds(static_cast<unsigned>(space.dim));
    for (int i = 0; i < space.dim; ++i) {
      bounds.setLow(i, space.lower[i]);
      bounds.setHigh(i, space.upper[i]);
    }
    setBounds(bounds);
    setName("rrtbench");
  }
  double distance(const ob::State* a, const ob::State* b) const override {
    return metric_.between(values(a), values(b));  // no copies: GNAT calls this ~300 times a query
  }
  /// Exact, as rrtbench's x != x_near (OMPL's own test allows 2 epsilon).
  bool equalStates(const ob::State* a, const ob::State* b) const override {
    return std::equal(values(a), values(a) + space_.dim, values(b));
  }
  bool satisfiesBounds(const ob::State* s) const override {
    return space_.contains(to_state(s, space_.dim));
  }

 private:
  const rrtbench::StateSpace& space_;
  const Metric& metric_;
};

}  // namespace rrtbench::omplbridge
