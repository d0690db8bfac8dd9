#include "core/distribution_file.h"

#include "core/hashing.h"
#include "core/text_file.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace rrtbench {
namespace {

constexpr int kMaxBins = 1'000'000;

}  // namespace

OrderedJson distribution_to_json(const Distribution& d, const OrderedJson& collection_info,
                                 const LearnerTable& learners) {
  if (!collection_info.is_object())
    throw std::invalid_argument("distribution_to_json: collection_info must be a JSON object");
  OrderedJson j;
  j["format"] = kDistributionFormat;
  j["scenario"] = d.scenario;
  j["scenario_hash"] = hash_hex(d.scenario_hash);
  j["state_names"] = d.names;
  j["lower"] = coords_json(d.lower, d.dim);
  j["upper"] = coords_json(d.upper, d.dim);
  j["bins"] = d.bins;
  j["joint_bins"] = d.joint_bins;
  j["m"] = d.m();
  j["collection"] = collection_info;
  OrderedJson samples = OrderedJson::array(), normalised = OrderedJson::array();
  for (const State& s : d.samples) samples.push_back(coords_json(s, d.dim));
  for (const State& r : d.normalised) normalised.push_back(coords_json(r, d.dim));
  j["samples"] = std::move(samples);
  j["normalised"] = std::move(normalised);
  std::size_t written = 0;
  for (const auto& l : learners.all()) {
    const auto it = d.sections.find(l->section());
    if (it == d.sections.end()) continue;  // a fitted learner that was not fitted
    j[std::string(l->section())] = l->write(*it->second, d);
    ++written;
  }
  if (written != d.sections.size())
    throw std::invalid_argument("distribution_to_json: the distribution has sections of learners not in the table");
  return j;
}

OrderedJson distribution_to_json(const Distribution& d, const OrderedJson& collection_info) {
  return distribution_to_json(d, collection_info, builtin_learners());
}

OrderedJson distribution_to_json(const Distribution& d) {
  return distribution_to_json(d, d.collection);
}

namespace {

// The top-level keys, read and type-checked; the learners' sections are read later.
struct FileParts {
  bool v1 = false;  // "rrtbench-distribution/1"
  std::string name;
  std::uint64_t hash = 0;
  std::vector<std::string> names;
  std::vector<double> lower, upper;
  int bins = 0, joint_bins = 0;
  long long m = 0;
  const Json* collection = nullptr;
  const Json* samples = nullptr;
  const Json* normalised = nullptr;
  std::vector<std::pair<const Learner*, const Json*>> sections;  // present ones, in table order
};

// The format tag first: anything else is not worth reading key by key.
bool read_format(const Json& j, FileErrors& errors) {
  if (!j.is_object())
    errors.fail("", std::string("expected a distribution object, found ") + json_type_name(j));
  const auto it = j.find("format");
  if (it == j.end())
    errors.fail("", "missing key \"format\" (expected \"" + std::string(kDistributionFormat) +
                        "\"): not an rrtbench distribution file");
  if (!it->is_string() || (it->get<std::string>() != kDistributionFormat && it->get<std::string>() != kDistributionFormatV1))
    errors.fail("/format", "format is " + it->dump() + ", expected \"" + std::string(kDistributionFormat) +
                               "\" (or the older \"" + kDistributionFormatV1 + "\")");
  return it->get<std::string>() == kDistributionFormatV1;
}

// "scenario" and "scenario_hash", which must be the expected scenario's.
void read_scenario(ObjectReader& r, const JsonContext& ctx, Diagnostics& diags, FileErrors& errors,
                   const Scenario& expected, FileParts& f) {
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
  f.name = *name;
  f.hash = *hash;
}

// The keys after the scenario's, each learner's section included (a /1 file has only those of
// the learners in_format_v1: any other is an unknown key).
void read_keys(ObjectReader& r, const JsonContext& ctx, Diagnostics& diags, FileErrors& errors,
               const LearnerTable& learners, FileParts& f) {
  std::optional<std::vector<std::string>> names;
  if (const Json* n = r.get("state_names")) {
    if (!n->is_array() || !std::all_of(n->begin(), n->end(), [](const Json& e) { return e.is_string(); }))
      ctx.error("/state_names", std::string("expected an array of strings, found ") + json_type_name(*n));
    else
      names = n->get<std::vector<std::string>>();
  }
  std::optional<std::vector<double>> lower, upper;
  if (const Json* v = r.get("lower")) lower = read_numbers(ctx, *v, "/lower", -1);
  if (const Json* v = r.get("upper")) upper = read_numbers(ctx, *v, "/upper", -1);
  const auto bins = r.integer("bins", 1, kMaxBins);
  const auto joint_bins = r.integer("joint_bins", 1, std::numeric_limits<int>::max());
  const auto m = r.integer("m", 0, std::numeric_limits<int>::max());
  f.collection = r.get("collection");
  if (f.collection && !f.collection->is_object())
    ctx.error("/collection", std::string("expected an object, found ") + json_type_name(*f.collection));
  f.samples = r.get("samples");
  f.normalised = r.get("normalised");
  for (const auto& l : learners.all()) {
    if (f.v1 && !l->in_format_v1()) continue;
    if (const Json* p = r.get(std::string(l->section()), l->derived())) f.sections.emplace_back(l.get(), p);
  }
  // Objects first, then arrays: the order these messages have always come in.
  for (const auto& [l, p] : f.sections)
    if (!l->section_is_array() && !p->is_object())
      ctx.error(json_pointer_child("", std::string(l->section())), std::string("expected an object, found ") + json_type_name(*p));
  std::vector<std::pair<const Json*, std::string>> arrays = {{f.samples, "samples"}, {f.normalised, "normalised"}};
  for (const auto& [l, p] : f.sections)
    if (l->section_is_array()) arrays.emplace_back(p, std::string(l->section()));
  for (const auto& [p, key] : arrays)
    if (p && !p->is_array())
      ctx.error(json_pointer_child("", key), std::string("expected an array, found ") + json_type_name(*p));
  r.finish();
  errors.add(diags);
  errors.throw_if_any();
  f.names = *names;
  f.lower = *lower;
  f.upper = *upper;
  f.bins = static_cast<int>(*bins);
  f.joint_bins = static_cast<int>(*joint_bins);
  f.m = *m;
}

std::string coords_text(const std::vector<double>& v) {
  std::string s = "[";
  for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + number_text(v[i]);
  return s + "]";
}

// The state names and bounds must be the scenario's, and m the number of samples.
void check_state(const FileParts& f, const StateSpace& space, FileErrors& errors) {
  const int dim = space.dim;
  const std::vector<double> exp_lower(space.lower.begin(), space.lower.begin() + dim);
  const std::vector<double> exp_upper(space.upper.begin(), space.upper.begin() + dim);
  if (f.names != space.names) {
    std::string have, want;
    for (const auto& s : f.names) have += (have.empty() ? "" : ", ") + s;
    for (const auto& s : space.names) want += (want.empty() ? "" : ", ") + s;
    errors.fail("/state_names", "state names (" + have + ") differ from the scenario's (" + want + ")");
  }
  if (f.lower != exp_lower || f.upper != exp_upper)
    errors.fail("", "state bounds lower " + coords_text(f.lower) + ", upper " + coords_text(f.upper) +
                        " differ from the scenario's lower " + coords_text(exp_lower) + ", upper " +
                        coords_text(exp_upper));
  if (static_cast<std::size_t>(f.m) != f.samples->size())
    errors.fail("/m", "m is " + std::to_string(f.m) + " but there are " + std::to_string(f.samples->size()) +
                          " samples");
}

// S from the file, normalised and with the derived learners fitted (make_distribution).
Distribution rebuild(const FileParts& f, const JsonContext& ctx, Diagnostics& diags, FileErrors& errors,
                     const StateSpace& space, const LearnerTable& learners) {
  std::vector<State> samples(f.samples->size());
  for (std::size_t k = 0; k < f.samples->size(); ++k) {
    auto v = read_numbers(ctx, (*f.samples)[k], json_pointer_child("/samples", k), space.dim);
    if (!v) break;
    std::copy(v->begin(), v->end(), samples[k].begin());
  }
  errors.add(diags);
  errors.throw_if_any();
  Distribution d;
  try {
    d = make_distribution(f.name, f.hash, space, std::move(samples), f.bins, f.joint_bins, learners);
  } catch (const std::invalid_argument& e) {
    errors.fail(std::string(e.what()).starts_with("sample ") ? "/samples" : "", e.what());
  }
  d.collection = OrderedJson::parse(f.collection->dump());
  return d;
}

// The file's "normalised" must be eq. 10 of its samples.
void check_normalised(const Json& normalised, const Distribution& d, const JsonContext& ctx, Diagnostics& diags,
                      FileErrors& errors) {
  if (normalised.size() != d.m())
    errors.fail("/normalised", "has " + std::to_string(normalised.size()) + " entries for " + std::to_string(d.m()) +
                                   " samples");
  for (std::size_t k = 0; k < d.m(); ++k) {
    const std::string p = json_pointer_child("/normalised", k);
    auto v = read_numbers(ctx, normalised[k], p, d.dim);
    if (!v) break;
    for (int i = 0; i < d.dim; ++i)
      if (!(std::fabs((*v)[static_cast<std::size_t>(i)] - d.normalised[k][i]) <= 1e-12))
        errors.fail(json_pointer_child(p, static_cast<std::size_t>(i)),
                    "is " + number_text((*v)[static_cast<std::size_t>(i)]) + " but eq. 10 of the sample gives " +
                        number_text(d.normalised[k][i]));
  }
  errors.add(diags);
  errors.throw_if_any();
}

}  // namespace

Distribution distribution_from_json(const Json& j, const std::string& file, const Scenario& expected,
                                    const LearnerTable& learners) {
  FileErrors errors(file);
  FileParts f;
  // A /1 file (before the fitted densities) reads: its derived sections are derived from the
  // samples, and it has no fitted ones (their samplers say so).
  f.v1 = read_format(j, errors);
  Diagnostics diags;
  const JsonContext ctx(file, diags);
  ObjectReader r(ctx, j, "");
  r.get("format");
  read_scenario(r, ctx, diags, errors, expected, f);
  read_keys(r, ctx, diags, errors, learners, f);
  check_state(f, expected.space, errors);
  Distribution d = rebuild(f, ctx, diags, errors, expected.space, learners);
  check_normalised(*f.normalised, d, ctx, diags, errors);
  for (const auto& [l, section] : f.sections) {
    SectionInput in{ctx, diags, errors, d, expected.space, json_pointer_child("", std::string(l->section()))};
    auto fitted = l->read(*section, in);
    d.sections[std::string(l->section())] = std::move(fitted);
  }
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
