#pragma once
// The built-in learners, in the distribution file's section order.
#include "core/learning/learner.h"

namespace rrtbench {

/// The table distributions are built, written and read with (immutable, built on first use).
const LearnerTable& builtin_learners();

}  // namespace rrtbench
