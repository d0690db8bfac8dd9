#include "core/learning/joint_histogram_learner.h"

#include <algorithm>
#include <limits>
#include <sstream>

namespace rrtbench {

std::vector<double> JointHistogram::probabilities() const {
  std::uint64_t m = 0;
  for (const JointCell& c : cells) m += c.count;
  std::vector<double> p;
  p.reserve(cells.size());
  for (const JointCell& c : cells) p.push_back(static_cast<double>(c.count) / static_cast<double>(m));
  return p;
}

std::shared_ptr<const LearnedSection> JointHistogramLearner::fit(const Distribution& d, const StateSpace&) const {
  auto h = std::make_shared<JointHistogram>();
  h->cell_count = d.joint_cell_count();
  std::vector<std::uint64_t> cells;
  cells.reserve(d.normalised.size());
  for (const State& r : d.normalised) cells.push_back(joint_cell_of(r, d.dim, d.joint_bins));
  std::sort(cells.begin(), cells.end());
  for (std::uint64_t c : cells) {
    if (!h->cells.empty() && h->cells.back().cell == c)
      ++h->cells.back().count;
    else
      h->cells.push_back({c, 1});
  }
  return h;
}

OrderedJson JointHistogramLearner::write(const LearnedSection& fitted, const Distribution&) const {
  OrderedJson joint = OrderedJson::array();
  for (const JointCell& c : static_cast<const JointHistogram&>(fitted).cells)
    joint.push_back(OrderedJson::array({c.cell, c.count}));
  return joint;
}

std::shared_ptr<const LearnedSection> JointHistogramLearner::read(const Json& j, SectionInput& in) const {
  const std::vector<JointCell>& want = in.d.section<JointHistogram>(kJointSection)->cells;
  std::vector<JointCell> joint;
  for (std::size_t k = 0; k < j.size(); ++k) {
    auto c = read_counts(in.ctx, j[k], json_pointer_child(in.pointer, k), 2, std::numeric_limits<long long>::max());
    if (!c) break;
    joint.push_back({(*c)[0], (*c)[1]});
  }
  in.throw_if_any();
  if (joint != want) {
    std::size_t k = 0;
    while (k < joint.size() && k < want.size() && joint[k] == want[k]) ++k;
    auto text = [](const std::vector<JointCell>& v, std::size_t k) {
      if (k >= v.size()) return std::string("nothing");
      std::ostringstream out;  // (not "[" + std::to_string(...): GCC 12's -Wrestrict misfires)
      out << "[" << v[k].cell << ", " << v[k].count << "]";
      return out.str();
    };
    in.errors.fail(json_pointer_child(in.pointer, k),
                   "joint histogram disagrees with the samples: entry " + std::to_string(k) + " is " + text(joint, k) +
                       ", the samples give " + text(want, k) + " (" + std::to_string(joint.size()) + " vs " +
                       std::to_string(want.size()) + " non-empty cells)");
  }
  return in.d.sections.at(kJointSection);
}

}  // namespace rrtbench
