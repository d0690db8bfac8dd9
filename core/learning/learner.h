#pragma once
// A learner (DESIGN.md §4, "learners as components"): fits something from the collected samples
// S, owns one section of the distribution file, and feeds a sampler, which reads the fitted data
// with Distribution::section<T>(key). Adding one touches its own files and one line of
// core/learning/learner_registry.cpp (docs/EXTENDING.md, "A learner").
//
// A learner is derived or fitted:
// - derived (the histograms, the joint histogram, the kernel bandwidth): cheap and deterministic,
//   fitted by make_distribution; its section is required in the file and reading refits it from
//   S and rejects a stored copy that disagrees (counts exactly, reals within 1e-12).
// - fitted (the Gaussian mixture): too slow to refit on reading, fitted by fit_learners (the
//   collection) and optional in the file; reading checks the stored fit and keeps it.
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "core/distribution.h"
#include "core/json_reader.h"
#include "core/state.h"

namespace rrtbench {

/// Collects the problems of one file and throws them as one std::runtime_error
/// ("FILE: POINTER: what", one line each).
class FileErrors {
 public:
  explicit FileErrors(std::string file) : file_(std::move(file)) {}
  void add(const std::string& pointer, const std::string& message);
  void add(const Diagnostics& ds);
  bool empty() const { return lines_.empty(); }
  [[noreturn]] void fail(const std::string& pointer, const std::string& message);
  void throw_if_any();

 private:
  [[noreturn]] void throw_all();
  std::string file_;
  std::vector<std::string> lines_;
};

/// What reading one section sees. `d` is the distribution rebuilt from the file's samples, its
/// derived sections fitted; diagnostics go to ctx (collected in diags) or straight to errors.
struct SectionInput {
  const JsonContext& ctx;
  Diagnostics& diags;
  FileErrors& errors;
  const Distribution& d;
  const StateSpace& space;
  std::string pointer;  // "/" + the section's key
  /// Moves the diagnostics so far into errors and throws them, if any.
  void throw_if_any() {
    errors.add(diags);
    errors.throw_if_any();
  }
};

/// A learner whose fit has a smooth density: plot_distribution.py draws its marginals over the
/// histograms (from `rrtbench marginals`, styled as `rrtbench list` says).
class MarginalCurve {
 public:
  /// matplotlib's terms; order: drawing and legend order among the curves.
  struct Style {
    int order = 0;
    std::string color;
    double linewidth = 1.0;
    std::vector<double> dashes;  // on, off lengths; empty: a solid line
  };
  virtual ~MarginalCurve() = default;
  virtual Style style() const = 0;
  /// The legend's label for this fit.
  virtual std::string label(const LearnedSection& fitted) const = 0;
  /// The density on [0, 1] of normalised coordinate i at each point of r, as the learner's
  /// sampler draws it (a circular coordinate wraps, the others are truncated to [0, 1]).
  virtual std::vector<double> marginal(const LearnedSection& fitted, const Distribution& d, const StateSpace& space,
                                       int i, const std::vector<double>& r) const = 0;
};

class Learner {
 public:
  virtual ~Learner() = default;
  /// The learner's name in `rrtbench list`.
  virtual std::string_view name() const = 0;
  /// The key of its section in the distribution file.
  virtual std::string_view section() const = 0;
  virtual std::string_view description() const = 0;
  /// Derived or fitted (above).
  virtual bool derived() const = 0;
  /// Whether "rrtbench-distribution/1" files have its section (else a /1 file must not).
  virtual bool in_format_v1() const = 0;
  /// Whether its section is a JSON array (else an object).
  virtual bool section_is_array() const = 0;
  /// Fits from d's samples (d.normalised, d.bins, ...); space says which coordinates are circular.
  /// Throws std::invalid_argument when it cannot.
  virtual std::shared_ptr<const LearnedSection> fit(const Distribution& d, const StateSpace& space) const = 0;
  /// The section's JSON, for the fitted data this learner's fit or read made.
  virtual OrderedJson write(const LearnedSection& fitted, const Distribution& d) const = 0;
  /// Reads and checks the section `j`: a derived learner compares it with its fit in in.d, a
  /// fitted one returns what the file holds. Bad input throws through in.errors.
  virtual std::shared_ptr<const LearnedSection> read(const Json& j, SectionInput& in) const = 0;
  /// Its marginal densities for the plots, or nullptr when it has none to draw (the default:
  /// the histograms are drawn as bars from the file).
  virtual const MarginalCurve* curve() const { return nullptr; }
};

/// The learners a distribution is built, written and read with, in the file's section order.
/// A value: tests build one with extra learners (with) rather than changing a global table.
class LearnerTable {
 public:
  explicit LearnerTable(std::vector<std::shared_ptr<const Learner>> learners);
  const std::vector<std::shared_ptr<const Learner>>& all() const { return learners_; }
  /// This table with `extra` appended (its section comes last in the file).
  /// Throws std::invalid_argument when its name or section is taken.
  LearnerTable with(std::shared_ptr<const Learner> extra) const;

 private:
  std::vector<std::shared_ptr<const Learner>> learners_;
};

/// Fits the table's fitted (not derived) learners into d.sections (the collection calls it).
void fit_learners(Distribution& d, const StateSpace& space, const LearnerTable& learners);

// Helpers for sections.
/// The first dim coordinates of s as a JSON array.
OrderedJson coords_json(const State& s, int dim);
/// A number as JSON prints it (shortest round trip).
std::string number_text(double v);
/// An array of exactly n finite numbers (n < 0: any length), or nothing with a diagnostic.
std::optional<std::vector<double>> read_numbers(const JsonContext& ctx, const Json& j, const std::string& pointer,
                                                long long n);
/// An array of exactly n integers in [0, hi] (n < 0: any length), or nothing with a diagnostic.
std::optional<std::vector<std::uint64_t>> read_counts(const JsonContext& ctx, const Json& j,
                                                      const std::string& pointer, long long n, long long hi);
/// The standard normal density and distribution function.
double normal_pdf(double z);
double normal_cdf(double z);

/// Which of space's first dim coordinates are circular (StateSpace::spans_circle).
std::array<bool, kMaxStateDim> circular_coordinates(const StateSpace& space);

}  // namespace rrtbench
