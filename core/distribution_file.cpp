#include "core/distribution_file.h"

#include "core/hashing.h"
#include "core/text_file.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace rrtbench {
namespace {

constexpr int kMaxBins = 1'000'000;
constexpr double kMinMassInside = 1e-3;  // of a stored mixture: see read_mixture

std::string num(double v) { return Json(v).dump(); }

}  // namespace

OrderedJson distribution_to_json(const Distribution& d, const OrderedJson& collection_info) {
  if (!collection_info.is_object())
    throw std::invalid_argument("distribution_to_json: collection_info must be a JSON object");
  auto coords = [&](const State& s) {
    OrderedJson a = OrderedJson::array();
    for (int i = 0; i < d.dim; ++i) a.push_back(s[i]);
    return a;
  };
  OrderedJson j;
  j["format"] = kDistributionFormat;
  j["scenario"] = d.scenario;
  j["scenario_hash"] = hash_hex(d.scenario_hash);
  j["state_names"] = d.names;
  j["lower"] = coords(d.lower);
  j["upper"] = coords(d.upper);
  j["bins"] = d.bins;
  j["joint_bins"] = d.joint_bins;
  j["m"] = d.m();
  j["collection"] = collection_info;
  OrderedJson samples = OrderedJson::array(), normalised = OrderedJson::array();
  for (const State& s : d.samples) samples.push_back(coords(s));
  for (const State& r : d.normalised) normalised.push_back(coords(r));
  j["samples"] = std::move(samples);
  j["normalised"] = std::move(normalised);
  j["histograms"] = d.histograms;
  OrderedJson joint = OrderedJson::array();
  for (const JointCell& c : d.joint) joint.push_back(OrderedJson::array({c.cell, c.count}));
  j["joint"] = std::move(joint);
  OrderedJson kde;
  kde["space"] = "normalised";
  kde["rule"] = "scott";
  kde["bandwidth"] = coords(d.kde_bandwidth);
  j["kde"] = std::move(kde);
  if (d.gmm) {
    OrderedJson gmm, components = OrderedJson::array();
    gmm["space"] = "normalised";
    for (const GaussianComponent& g : d.gmm->components) {
      OrderedJson c, cov = OrderedJson::array();
      c["weight"] = g.weight;
      c["mean"] = coords(g.mean);
      for (int r = 0; r < d.dim; ++r) {
        OrderedJson row = OrderedJson::array();
        for (int col = 0; col < d.dim; ++col) row.push_back(g.covariance[static_cast<std::size_t>(r * kMaxStateDim + col)]);
        cov.push_back(std::move(row));
      }
      c["covariance"] = std::move(cov);
      components.push_back(std::move(c));
    }
    gmm["components"] = std::move(components);
    gmm["fit"] = d.gmm_fit;
    j["gmm"] = std::move(gmm);
  }
  return j;
}

OrderedJson distribution_to_json(const Distribution& d) {
  return distribution_to_json(d, d.collection);
}

namespace {

// Collects the problems of one file and throws them as one std::runtime_error.
class FileErrors {
 public:
  explicit FileErrors(std::string file) : file_(std::move(file)) {}
  void add(const std::string& pointer, const std::string& message) {
    lines_.push_back(file_ + ": " + (pointer.empty() ? "" : pointer + ": ") + message);
  }
  void add(const Diagnostics& ds) {
    for (const Diagnostic& d : ds) add(d.pointer, d.message);
  }
  bool empty() const { return lines_.empty(); }
  [[noreturn]] void fail(const std::string& pointer, const std::string& message) {
    add(pointer, message);
    throw_all();
  }
  void throw_if_any() {
    if (!lines_.empty()) throw_all();
  }

 private:
  [[noreturn]] void throw_all() {
    std::string msg;
    for (std::size_t i = 0; i < lines_.size(); ++i) msg += (i ? "\n" : "") + lines_[i];
    throw std::runtime_error(msg);
  }
  std::string file_;
  std::vector<std::string> lines_;
};


// An array of exactly `n` finite numbers (n < 0: any length).
std::optional<std::vector<double>> numbers(const JsonContext& ctx, const Json& j,
                                           const std::string& pointer, long long n) {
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

std::optional<std::vector<std::uint64_t>> counts(const JsonContext& ctx, const Json& j,
                                                 const std::string& pointer, long long n,
                                                 long long hi) {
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

// The "gmm" object: a proper mixture (make_gaussian_mixture) in the unit box, variances <= 1.
GaussianMixture read_mixture(const JsonContext& ctx, FileErrors& errors, Diagnostics& diags, const Json& j,
                             const StateSpace& space, OrderedJson& fit_out) {
  const int dim = space.dim;
  ObjectReader r(ctx, j, "/gmm");
  const auto space_name = r.string("space");
  const Json* comps = r.get("components");
  const Json* fit = r.get("fit");
  r.finish();
  if (space_name && *space_name != "normalised") ctx.error("/gmm/space", "expected \"normalised\", found \"" + *space_name + "\"");
  if (fit && !fit->is_object()) ctx.error("/gmm/fit", std::string("expected an object, found ") + json_type_name(*fit));
  if (comps && (!comps->is_array() || comps->empty()))
    ctx.error("/gmm/components", "expected a non-empty array of components");
  errors.add(diags);
  errors.throw_if_any();
  std::vector<GaussianComponent> out;
  for (std::size_t c = 0; c < comps->size(); ++c) {
    const std::string p = json_pointer_child("/gmm/components", c);
    ObjectReader cr(ctx, (*comps)[c], p);
    GaussianComponent g;
    if (auto w = cr.number("weight")) g.weight = *w;
    if (const Json* m = cr.get("mean"))
      if (auto v = numbers(ctx, *m, p + "/mean", dim)) std::copy(v->begin(), v->end(), g.mean.begin());
    if (const Json* cov = cr.get("covariance")) {
      if (!cov->is_array() || static_cast<int>(cov->size()) != dim) {
        ctx.error(p + "/covariance", "expected " + std::to_string(dim) + " rows of " + std::to_string(dim) + " numbers");
      } else {
        for (int row = 0; row < dim; ++row)
          if (auto v = numbers(ctx, (*cov)[static_cast<std::size_t>(row)], json_pointer_child(p + "/covariance", static_cast<std::size_t>(row)), dim))
            for (int col = 0; col < dim; ++col) g.covariance[static_cast<std::size_t>(row * kMaxStateDim + col)] = (*v)[static_cast<std::size_t>(col)];
      }
    }
    cr.finish();
    errors.add(diags);
    errors.throw_if_any();
    for (int i = 0; i < dim; ++i) {
      if (!(g.mean[i] >= 0.0 && g.mean[i] <= 1.0))
        errors.fail(json_pointer_child(p + "/mean", static_cast<std::size_t>(i)),
                    "is " + num(g.mean[i]) + ", outside the normalised bounds [0, 1]");
      const double var = g.covariance[static_cast<std::size_t>(i * kMaxStateDim + i)];
      if (!(var <= 1.0))
        errors.fail(p + "/covariance", "variance " + num(var) + " of coordinate " + std::to_string(i) +
                                           " exceeds 1 (the normalised bounds' width)");
    }
    out.push_back(g);
  }
  fit_out = OrderedJson::parse(fit->dump());
  GaussianMixture m;
  try {
    m = make_gaussian_mixture(dim, std::move(out));
  } catch (const std::invalid_argument& e) {
    errors.fail("/gmm/components", e.what());
  }
  // The gmm sampler redraws a point outside the bounds: a mixture with almost no mass inside
  // (a fit always has plenty, its data are inside) would make it redraw for ever.
  std::array<bool, kMaxStateDim> circular{};
  for (int i = 0; i < dim; ++i) circular[static_cast<std::size_t>(i)] = space.spans_circle(i);
  const double inside = mass_inside_unit_box(m, circular);
  if (inside < kMinMassInside)
    errors.fail("/gmm/components", "only " + num(inside) + " of the mixture's mass lies inside the state bounds (at least " +
                                       num(kMinMassInside) + " is needed for drawing from it to end)");
  return m;
}

std::string coords_text(const std::vector<double>& v) {
  std::string s = "[";
  for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + num(v[i]);
  return s + "]";
}

}  // namespace

Distribution distribution_from_json(const Json& j, const std::string& file,
                                    const Scenario& expected) {
  FileErrors errors(file);
  if (!j.is_object())
    errors.fail("", std::string("expected a distribution object, found ") + json_type_name(j));

  // The format tag first: anything else is not worth reading key by key.
  {
    const auto it = j.find("format");
    if (it == j.end())
      errors.fail("", "missing key \"format\" (expected \"" + std::string(kDistributionFormat) +
                          "\"): not an rrtbench distribution file");
    if (!it->is_string() || (it->get<std::string>() != kDistributionFormat && it->get<std::string>() != kDistributionFormatV1))
      errors.fail("/format", "format is " + it->dump() + ", expected \"" + std::string(kDistributionFormat) +
                                 "\" (or the older \"" + kDistributionFormatV1 + "\")");
  }
  // A /1 file (before the fitted densities) reads: its kernel bandwidth is derived from the
  // samples like the histograms, and it has no mixture (the gmm sampler says so).
  const bool v1 = j.at("format").get<std::string>() == kDistributionFormatV1;

  Diagnostics diags;
  const JsonContext ctx(file, diags);
  ObjectReader r(ctx, j, "");
  r.get("format");
  const auto name = r.string("scenario");
  const auto hash_text = r.string("scenario_hash");
  std::optional<std::uint64_t> hash;
  if (hash_text) {
    const bool hex = hash_text->size() == 16 &&
                     std::all_of(hash_text->begin(), hash_text->end(), [](char c) {
                       return (c >= '0' && c <= '9') || (c >= 'a' && c <= 'f') || (c >= 'A' && c <= 'F');
                     });
    if (hex)
      hash = std::stoull(*hash_text, nullptr, 16);
    else
      ctx.error("/scenario_hash", "expected 16 hexadecimal digits, found \"" + *hash_text + "\"");
  }
  errors.add(diags);
  errors.throw_if_any();
  // A distribution must never be used silently with a changed scenario.
  if (*name != expected.name || *hash != expected.content_hash)
    errors.fail("", "written for scenario " + *name + " (hash " + hash_hex(*hash) + "), not for " +
                        expected.name + " (hash " + hash_hex(expected.content_hash) + ")");

  // The state space.
  const StateSpace& space = expected.space;
  const int dim = space.dim;
  const std::vector<double> exp_lower(space.lower.begin(), space.lower.begin() + dim);
  const std::vector<double> exp_upper(space.upper.begin(), space.upper.begin() + dim);
  std::optional<std::vector<std::string>> names;
  if (const Json* n = r.get("state_names")) {
    if (!n->is_array() || !std::all_of(n->begin(), n->end(), [](const Json& e) { return e.is_string(); }))
      ctx.error("/state_names", std::string("expected an array of strings, found ") + json_type_name(*n));
    else
      names = n->get<std::vector<std::string>>();
  }
  std::optional<std::vector<double>> lower, upper;
  if (const Json* v = r.get("lower")) lower = numbers(ctx, *v, "/lower", -1);
  if (const Json* v = r.get("upper")) upper = numbers(ctx, *v, "/upper", -1);
  const auto bins = r.integer("bins", 1, kMaxBins);
  const auto joint_bins = r.integer("joint_bins", 1, std::numeric_limits<int>::max());
  const auto m = r.integer("m", 0, std::numeric_limits<int>::max());
  const Json* collection = r.get("collection");
  if (collection && !collection->is_object())
    ctx.error("/collection", std::string("expected an object, found ") + json_type_name(*collection));
  const Json* samples_j = r.get("samples");
  const Json* normalised_j = r.get("normalised");
  const Json* histograms_j = r.get("histograms");
  const Json* joint_j = r.get("joint");
  const Json* kde_j = v1 ? nullptr : r.get("kde");
  const Json* gmm_j = v1 ? nullptr : r.get("gmm", false);
  for (const auto& [p, key] : {std::pair{kde_j, "kde"}, std::pair{gmm_j, "gmm"}})
    if (p && !p->is_object())
      ctx.error(std::string("/") + key, std::string("expected an object, found ") + json_type_name(*p));
  const std::pair<const Json*, const char*> arrays[] = {
      {samples_j, "samples"}, {normalised_j, "normalised"}, {histograms_j, "histograms"},
      {joint_j, "joint"}};
  for (const auto& [p, key] : arrays)
    if (p && !p->is_array())
      ctx.error(std::string("/") + key, std::string("expected an array, found ") + json_type_name(*p));
  r.finish();
  errors.add(diags);
  errors.throw_if_any();

  if (*names != space.names) {
    std::string have, want;
    for (const auto& s : *names) have += (have.empty() ? "" : ", ") + s;
    for (const auto& s : space.names) want += (want.empty() ? "" : ", ") + s;
    errors.fail("/state_names", "state names (" + have + ") differ from the scenario's (" + want + ")");
  }
  if (*lower != exp_lower || *upper != exp_upper)
    errors.fail("", "state bounds lower " + coords_text(*lower) + ", upper " + coords_text(*upper) +
                        " differ from the scenario's lower " + coords_text(exp_lower) + ", upper " +
                        coords_text(exp_upper));
  if (static_cast<std::size_t>(*m) != samples_j->size())
    errors.fail("/m", "m is " + std::to_string(*m) + " but there are " +
                          std::to_string(samples_j->size()) + " samples");

  std::vector<State> samples(samples_j->size());
  for (std::size_t k = 0; k < samples_j->size(); ++k) {
    auto v = numbers(ctx, (*samples_j)[k], json_pointer_child("/samples", k), dim);
    if (!v) break;
    std::copy(v->begin(), v->end(), samples[k].begin());
  }
  errors.add(diags);
  errors.throw_if_any();

  Distribution d;
  try {
    d = make_distribution(*name, *hash, space, std::move(samples), static_cast<int>(*bins),
                          static_cast<int>(*joint_bins));
  } catch (const std::invalid_argument& e) {
    errors.fail(std::string(e.what()).starts_with("sample ") ? "/samples" : "", e.what());
  }
  d.collection = OrderedJson::parse(collection->dump());

  // The redundant copies must be what the samples give.
  if (normalised_j->size() != d.m())
    errors.fail("/normalised", "has " + std::to_string(normalised_j->size()) + " entries for " +
                                   std::to_string(d.m()) + " samples");
  for (std::size_t k = 0; k < d.m(); ++k) {
    const std::string p = json_pointer_child("/normalised", k);
    auto v = numbers(ctx, (*normalised_j)[k], p, dim);
    if (!v) break;
    for (int i = 0; i < dim; ++i)
      if (!(std::fabs((*v)[i] - d.normalised[k][i]) <= 1e-12))
        errors.fail(json_pointer_child(p, static_cast<std::size_t>(i)),
                    "is " + num((*v)[i]) + " but eq. 10 of the sample gives " + num(d.normalised[k][i]));
  }
  errors.add(diags);
  errors.throw_if_any();

  if (histograms_j->size() != static_cast<std::size_t>(dim))
    errors.fail("/histograms", "has " + std::to_string(histograms_j->size()) + " histograms for " +
                                   std::to_string(dim) + " coordinates");
  for (int i = 0; i < dim; ++i) {
    const std::string p = json_pointer_child("/histograms", static_cast<std::size_t>(i));
    auto h = counts(ctx, (*histograms_j)[static_cast<std::size_t>(i)], p, *bins,
                    std::numeric_limits<long long>::max());
    if (!h) break;
    for (int b = 0; b < *bins; ++b)
      if ((*h)[b] != d.histograms[i][b])
        errors.fail(json_pointer_child(p, static_cast<std::size_t>(b)),
                    "histogram of " + d.names[i] + ", bin " + std::to_string(b) + " is " +
                        std::to_string((*h)[b]) + " but the samples give " +
                        std::to_string(d.histograms[i][b]));
  }
  errors.add(diags);
  errors.throw_if_any();

  std::vector<JointCell> joint;
  for (std::size_t k = 0; k < joint_j->size(); ++k) {
    auto c = counts(ctx, (*joint_j)[k], json_pointer_child("/joint", k), 2,
                    std::numeric_limits<long long>::max());
    if (!c) break;
    joint.push_back({(*c)[0], (*c)[1]});
  }
  errors.add(diags);
  errors.throw_if_any();
  if (joint != d.joint) {
    std::size_t k = 0;
    while (k < joint.size() && k < d.joint.size() && joint[k] == d.joint[k]) ++k;
    auto text = [](const std::vector<JointCell>& v, std::size_t k) {
      if (k >= v.size()) return std::string("nothing");
      std::ostringstream out;  // (not "[" + std::to_string(...): GCC 12's -Wrestrict misfires)
      out << "[" << v[k].cell << ", " << v[k].count << "]";
      return out.str();
    };
    errors.fail(json_pointer_child("/joint", k),
                "joint histogram disagrees with the samples: entry " + std::to_string(k) + " is " +
                    text(joint, k) + ", the samples give " + text(d.joint, k) + " (" +
                    std::to_string(joint.size()) + " vs " + std::to_string(d.joint.size()) +
                    " non-empty cells)");
  }

  if (kde_j) {
    ObjectReader kde(ctx, *kde_j, "/kde");
    const auto space_name = kde.string("space");
    const auto rule = kde.string("rule");
    std::optional<std::vector<double>> h;
    if (const Json* b = kde.get("bandwidth")) h = numbers(ctx, *b, "/kde/bandwidth", dim);
    kde.finish();
    if (space_name && *space_name != "normalised") ctx.error("/kde/space", "expected \"normalised\", found \"" + *space_name + "\"");
    if (rule && *rule != "scott") ctx.error("/kde/rule", "expected \"scott\", found \"" + *rule + "\"");
    errors.add(diags);
    errors.throw_if_any();
    for (int i = 0; i < dim; ++i)
      if (!(std::fabs((*h)[i] - d.kde_bandwidth[i]) <= 1e-12 * d.kde_bandwidth[i]))
        errors.fail(json_pointer_child("/kde/bandwidth", static_cast<std::size_t>(i)),
                    "is " + num((*h)[i]) + " but Scott's rule on the samples gives " + num(d.kde_bandwidth[i]));
  }
  if (gmm_j) d.gmm = read_mixture(ctx, errors, diags, *gmm_j, space, d.gmm_fit);
  return d;
}

Distribution distribution_from_text(const std::string& text, const std::string& file, const Scenario& expected) {
  Diagnostics diags;
  auto j = parse_json(text, file, diags);
  if (!j || !diags.empty()) {  // duplicate keys come with a parsed value
    FileErrors errors(file);
    errors.add(diags);
    errors.throw_if_any();
    throw std::runtime_error(file + ": not JSON");
  }
  return distribution_from_json(*j, file, expected);
}

Distribution load_distribution_file(const std::string& path, const Scenario& expected) {
  return distribution_from_text(read_text_file_or_throw(path), path, expected);
}

}  // namespace rrtbench
