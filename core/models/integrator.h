#pragma once
// Classic fourth-order Runge-Kutta, as MSL's Model::RungeKuttaIntegrate: `substeps` equal
// steps of h = duration / substeps, all coordinates integrated unwrapped.
#include "core/state.h"

namespace rrtbench {

template <class Derivative>
State rk4(const Derivative& f, State x, double duration_s, int substeps, int dim) {
  const double h = duration_s / substeps;
  for (int step = 0; step < substeps; ++step) {
    const State k1 = f(x);
    State tmp = x;
    for (int i = 0; i < dim; ++i) tmp[i] = x[i] + 0.5 * h * k1[i];
    const State k2 = f(tmp);
    for (int i = 0; i < dim; ++i) tmp[i] = x[i] + 0.5 * h * k2[i];
    const State k3 = f(tmp);
    for (int i = 0; i < dim; ++i) tmp[i] = x[i] + h * k3[i];
    const State k4 = f(tmp);
    for (int i = 0; i < dim; ++i) x[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
  }
  return x;
}

}  // namespace rrtbench
