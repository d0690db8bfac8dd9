#pragma once
// Tests' short way to a distribution's learned sections (each must be there: a test that reads
// one expects it fitted).
#include <stdexcept>
#include <string>

#include "core/distribution.h"
#include "core/learning/gmm_learner.h"
#include "core/learning/histograms_learner.h"
#include "core/learning/joint_histogram_learner.h"
#include "core/learning/kde_learner.h"

namespace rrtbench {

template <class T>
const T& section_of(const Distribution& d, const char* key) {
  const T* s = d.section<T>(key);
  if (!s) throw std::logic_error(std::string("the distribution has no section ") + key);
  return *s;
}
inline const MarginalHistograms& histograms_of(const Distribution& d) {
  return section_of<MarginalHistograms>(d, kHistogramsSection);
}
inline const JointHistogram& joint_of(const Distribution& d) { return section_of<JointHistogram>(d, kJointSection); }
inline const State& bandwidth_of(const Distribution& d) { return section_of<KernelDensityFit>(d, kKdeSection).bandwidth; }
inline const GmmSection& gmm_of(const Distribution& d) { return section_of<GmmSection>(d, kGmmSection); }
inline bool has_gmm(const Distribution& d) { return d.section<GmmSection>(kGmmSection) != nullptr; }

}  // namespace rrtbench
