#pragma once
// Reads JSON objects field by field and records every problem as a Diagnostic instead of
// throwing at the first: missing keys, wrong types, non-finite or out-of-range numbers, and,
// when finish() runs, keys nobody asked for (a misspelt key must never fall back to a default).
#include <nlohmann/json.hpp>

#include <optional>
#include <set>
#include <string>

#include "core/diagnostics.h"

namespace rrtbench {

using Json = nlohmann::json;
using OrderedJson = nlohmann::ordered_json;  // output keeps the order fields are written in

/// "/a/b" + key, escaped as RFC 6901 requires.
std::string json_pointer_child(const std::string& parent, const std::string& key);
std::string json_pointer_child(const std::string& parent, std::size_t index);

/// "an object", "an array", "a string", ...: for messages saying what was found instead.
const char* json_type_name(const Json& j);

/// The deepest nesting of arrays and objects any input file may have; a valid rrtbench file
/// needs fewer than 10 levels.
inline constexpr std::size_t kMaxJsonDepth = 64;

/// The largest JSON text parse_json accepts: nlohmann's values take ~10x the text's size, and
/// the largest rrtbench JSON file (a distribution) is about 100 kB.
inline constexpr std::size_t kMaxJsonBytes = std::size_t{64} << 20;

/// Parses text; syntax errors, number overflow, duplicate keys, nesting deeper than
/// kMaxJsonDepth and text longer than kMaxJsonBytes become diagnostics. A result with diagnostics (duplicate keys) is still returned.
std::optional<Json> parse_json(const std::string& text, const std::string& file, Diagnostics& out);

/// parse_json for callers without their own diagnostics: any diagnostic is a std::runtime_error
/// listing them all.
Json parse_json_or_throw(const std::string& text, const std::string& file);

class JsonContext {
 public:
  JsonContext(std::string file, Diagnostics& out) : file_(std::move(file)), out_(&out) {}
  void error(const std::string& pointer, const std::string& message) const {
    out_->push_back({file_, pointer, message});
  }
  const std::string& file() const { return file_; }
  std::size_t error_count() const { return out_->size(); }

  /// A finite number, or nothing (with a diagnostic).
  std::optional<double> number(const Json& j, const std::string& pointer) const;
  /// An integer within [lo, hi].
  std::optional<long long> integer(const Json& j, const std::string& pointer, long long lo,
                                   long long hi) const;

 private:
  std::string file_;
  Diagnostics* out_;
};

class ObjectReader {
 public:
  /// Reports an error (and reads nothing) when j is not an object.
  ObjectReader(const JsonContext& ctx, const Json& j, std::string pointer);
  ~ObjectReader() = default;
  ObjectReader(const ObjectReader&) = delete;
  ObjectReader& operator=(const ObjectReader&) = delete;

  bool ok() const { return object_ != nullptr; }
  const std::string& pointer() const { return pointer_; }
  std::string child(const std::string& key) const { return json_pointer_child(pointer_, key); }
  const JsonContext& context() const { return ctx_; }

  /// The member, marked as read; reports "missing key" when required and absent.
  const Json* get(const std::string& key, bool required = true);
  bool has(const std::string& key) const;

  std::optional<double> number(const std::string& key, bool required = true);
  /// A number > 0.
  std::optional<double> positive(const std::string& key, bool required = true);
  /// A number in [lo, hi].
  std::optional<double> number_in(const std::string& key, double lo, double hi,
                                  bool required = true);
  std::optional<long long> integer(const std::string& key, long long lo, long long hi,
                                   bool required = true);
  std::optional<std::string> string(const std::string& key, bool required = true);

  /// Reports every member that get() was never asked for.
  void finish();

 private:
  const JsonContext& ctx_;
  const Json* object_;
  std::string pointer_;
  std::set<std::string> read_;
};

}  // namespace rrtbench
