#include "core/learning/learner.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace rrtbench {

void FileErrors::add(const std::string& pointer, const std::string& message) {
  lines_.push_back(file_ + ": " + (pointer.empty() ? "" : pointer + ": ") + message);
}

void FileErrors::add(const Diagnostics& ds) {
  for (const Diagnostic& d : ds) add(d.pointer, d.message);
}

void FileErrors::fail(const std::string& pointer, const std::string& message) {
  add(pointer, message);
  throw_all();
}

void FileErrors::throw_if_any() {
  if (!lines_.empty()) throw_all();
}

void FileErrors::throw_all() {
  std::string msg;
  for (std::size_t i = 0; i < lines_.size(); ++i) msg += (i ? "\n" : "") + lines_[i];
  throw std::runtime_error(msg);
}

LearnerTable::LearnerTable(std::vector<std::shared_ptr<const Learner>> learners) : learners_(std::move(learners)) {}

LearnerTable LearnerTable::with(std::shared_ptr<const Learner> extra) const {
  for (const auto& l : learners_)
    if (l->name() == extra->name() || l->section() == extra->section())
      throw std::invalid_argument("learner " + std::string(extra->name()) + ": its name or section \"" +
                                  std::string(extra->section()) + "\" is taken by learner " + std::string(l->name()));
  std::vector<std::shared_ptr<const Learner>> all = learners_;
  all.push_back(std::move(extra));
  return LearnerTable(std::move(all));
}

void fit_learners(Distribution& d, const StateSpace& space, const LearnerTable& learners) {
  for (const auto& l : learners.all())
    if (!l->derived()) d.sections[std::string(l->section())] = l->fit(d, space);
}

OrderedJson coords_json(const State& s, int dim) {
  OrderedJson a = OrderedJson::array();
  for (int i = 0; i < dim; ++i) a.push_back(s[i]);
  return a;
}

std::string number_text(double v) { return Json(v).dump(); }

std::optional<std::vector<double>> read_numbers(const JsonContext& ctx, const Json& j, const std::string& pointer,
                                                long long n) {
  if (!j.is_array()) {
    ctx.error(pointer, std::string("expected an array of numbers, found ") + json_type_name(j));
    return std::nullopt;
  }
  if (n >= 0 && static_cast<long long>(j.size()) != n) {
    ctx.error(pointer, "expected " + std::to_string(n) + " numbers, found " + std::to_string(j.size()));
    return std::nullopt;
  }
  std::vector<double> out;
  out.reserve(j.size());
  for (std::size_t k = 0; k < j.size(); ++k) {
    auto v = ctx.number(j[k], json_pointer_child(pointer, k));
    if (!v) return std::nullopt;
    out.push_back(*v);
  }
  return out;
}

std::optional<std::vector<std::uint64_t>> read_counts(const JsonContext& ctx, const Json& j,
                                                      const std::string& pointer, long long n, long long hi) {
  if (!j.is_array()) {
    ctx.error(pointer, std::string("expected an array of integers, found ") + json_type_name(j));
    return std::nullopt;
  }
  if (n >= 0 && static_cast<long long>(j.size()) != n) {
    ctx.error(pointer, "expected " + std::to_string(n) + " integers, found " + std::to_string(j.size()));
    return std::nullopt;
  }
  std::vector<std::uint64_t> out;
  out.reserve(j.size());
  for (std::size_t k = 0; k < j.size(); ++k) {
    auto v = ctx.integer(j[k], json_pointer_child(pointer, k), 0, hi);
    if (!v) return std::nullopt;
    out.push_back(static_cast<std::uint64_t>(*v));
  }
  return out;
}

double normal_pdf(double z) { return std::exp(-0.5 * z * z) / std::sqrt(2.0 * std::numbers::pi); }

double normal_cdf(double z) { return 0.5 * (1.0 + std::erf(z / std::sqrt(2.0))); }

std::array<bool, kMaxStateDim> circular_coordinates(const StateSpace& space) {
  std::array<bool, kMaxStateDim> circular{};
  for (int i = 0; i < space.dim; ++i) circular[static_cast<std::size_t>(i)] = space.spans_circle(i);
  return circular;
}

}  // namespace rrtbench
