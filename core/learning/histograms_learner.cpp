#include "core/learning/histograms_learner.h"

#include <limits>

namespace rrtbench {

std::vector<double> MarginalHistograms::probabilities(int i) const {
  const std::vector<std::uint64_t>& h = counts.at(static_cast<std::size_t>(i));
  std::uint64_t m = 0;
  for (std::uint64_t c : h) m += c;
  std::vector<double> p;
  p.reserve(h.size());
  for (std::uint64_t c : h) p.push_back(static_cast<double>(c) / static_cast<double>(m));
  return p;
}

std::shared_ptr<const LearnedSection> HistogramsLearner::fit(const Distribution& d, const StateSpace&) const {
  auto h = std::make_shared<MarginalHistograms>();
  h->counts.assign(static_cast<std::size_t>(d.dim), std::vector<std::uint64_t>(static_cast<std::size_t>(d.bins), 0));
  for (const State& r : d.normalised)
    for (int i = 0; i < d.dim; ++i)
      ++h->counts[static_cast<std::size_t>(i)][static_cast<std::size_t>(bin_of(r[i], d.bins))];
  return h;
}

OrderedJson HistogramsLearner::write(const LearnedSection& fitted, const Distribution&) const {
  return static_cast<const MarginalHistograms&>(fitted).counts;
}

std::shared_ptr<const LearnedSection> HistogramsLearner::read(const Json& j, SectionInput& in) const {
  const Distribution& d = in.d;
  const auto& fitted = *d.section<MarginalHistograms>(kHistogramsSection);
  if (j.size() != static_cast<std::size_t>(d.dim))
    in.errors.fail(in.pointer, "has " + std::to_string(j.size()) + " histograms for " + std::to_string(d.dim) +
                                   " coordinates");
  for (int i = 0; i < d.dim; ++i) {
    const std::string p = json_pointer_child(in.pointer, static_cast<std::size_t>(i));
    auto h = read_counts(in.ctx, j[static_cast<std::size_t>(i)], p, d.bins, std::numeric_limits<long long>::max());
    if (!h) break;
    const std::vector<std::uint64_t>& want = fitted.counts[static_cast<std::size_t>(i)];
    for (std::size_t b = 0; b < want.size(); ++b)
      if ((*h)[b] != want[b])
        in.errors.fail(json_pointer_child(p, b), "histogram of " + d.names[static_cast<std::size_t>(i)] + ", bin " +
                                                     std::to_string(b) + " is " + std::to_string((*h)[b]) +
                                                     " but the samples give " + std::to_string(want[b]));
  }
  in.throw_if_any();
  return d.sections.at(kHistogramsSection);
}

}  // namespace rrtbench
