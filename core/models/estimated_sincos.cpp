#include "core/models/estimated_sincos.h"

namespace rrtbench {

// Compiled for AVX-512, AVX2 and the baseline, chosen at load time: eight, four or two angles
// an instruction, the same operations in each (no FMA: -ffp-contract=off).
__attribute__((target_clones("avx512f", "avx2", "default"))) void estimated_sincos_all(const double* theta, int n,
                                                                                      double* sin_out,
                                                                                      double* cos_out) {
  for (int j = 0; j < n; ++j) estimated_sincos(theta[j], sin_out[j], cos_out[j]);
}

}  // namespace rrtbench
