#include "core/learning/learner_registry.h"

#include "core/learning/gmm_learner.h"
#include "core/learning/histograms_learner.h"
#include "core/learning/joint_histogram_learner.h"
#include "core/learning/kde_learner.h"

namespace rrtbench {

const LearnerTable& builtin_learners() {
  // One line each, in the file's section order; each learner's header documents its section.
  static const LearnerTable table({
      std::make_shared<HistogramsLearner>(),      // "histograms": C-PDF's marginals
      std::make_shared<JointHistogramLearner>(),  // "joint": C*-PDF's joint histogram
      std::make_shared<KdeLearner>(),             // "kde": the kernel bandwidth
      std::make_shared<GmmLearner>(),             // "gmm": the Gaussian mixture (optional)
  });
  return table;
}

}  // namespace rrtbench
