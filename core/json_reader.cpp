#include "core/json_reader.h"

#include <cmath>
#include <stdexcept>
#include <vector>

namespace rrtbench {

std::string json_pointer_child(const std::string& parent, const std::string& key) {
  std::string out = parent + "/";
  for (char c : key) {
    if (c == '~')
      out += "~0";
    else if (c == '/')
      out += "~1";
    else
      out += c;
  }
  return out;
}

std::string json_pointer_child(const std::string& parent, std::size_t index) {
  return parent + "/" + std::to_string(index);
}

const char* json_type_name(const Json& j) {
  if (j.is_object()) return "an object";
  if (j.is_array()) return "an array";
  if (j.is_string()) return "a string";
  if (j.is_boolean()) return "a boolean";
  if (j.is_null()) return "null";
  return "a number";
}

namespace {

// Tracks where the parser is, so a duplicate key can be reported with its pointer.
struct Frame {
  bool is_array = false;
  std::size_t next_index = 0;
  std::string segment_pointer;  // pointer of this container
  std::string key;              // the key being parsed (objects)
  std::set<std::string> keys;
};

// Thrown from the parser's callback to stop at the first container nested too deep.
struct TooDeep {};

}  // namespace

std::optional<Json> parse_json(const std::string& text, const std::string& file,
                               Diagnostics& out) {
  if (text.size() > kMaxJsonBytes) {
    out.push_back({file, "", std::to_string(text.size()) + " bytes, more than any rrtbench JSON file (" +
                                 std::to_string(kMaxJsonBytes) + ")"});
    return std::nullopt;
  }
  std::vector<Frame> frames;
  auto container_pointer = [&]() -> std::string {
    if (frames.empty()) return "";
    Frame& parent = frames.back();
    return parent.is_array ? json_pointer_child(parent.segment_pointer, parent.next_index++)
                           : json_pointer_child(parent.segment_pointer, parent.key);
  };
  auto callback = [&](int, Json::parse_event_t event, Json& parsed) {
    switch (event) {
      case Json::parse_event_t::object_start:
      case Json::parse_event_t::array_start: {
        if (frames.size() >= kMaxJsonDepth) {
          out.push_back({file, container_pointer(),
                         "nested deeper than " + std::to_string(kMaxJsonDepth) +
                             " levels (no rrtbench file needs more; the limit keeps a hostile file "
                             "from exhausting the stack)"});
          throw TooDeep{};
        }
        Frame f;
        f.is_array = event == Json::parse_event_t::array_start;
        f.segment_pointer = container_pointer();
        frames.push_back(std::move(f));
        break;
      }
      case Json::parse_event_t::object_end:
      case Json::parse_event_t::array_end:
        if (!frames.empty()) frames.pop_back();
        break;
      case Json::parse_event_t::key: {
        Frame& f = frames.back();
        f.key = parsed.get<std::string>();
        if (!f.keys.insert(f.key).second)
          out.push_back({file, json_pointer_child(f.segment_pointer, f.key),
                         "duplicate key \"" + f.key + "\""});
        break;
      }
      case Json::parse_event_t::value:
        if (!frames.empty() && frames.back().is_array) ++frames.back().next_index;
        break;
    }
    return true;
  };
  // Where the parser stopped: the member or element whose value it was reading.
  auto current_pointer = [&]() -> std::string {
    if (frames.empty()) return "";
    const Frame& f = frames.back();
    return f.is_array ? json_pointer_child(f.segment_pointer, f.next_index)
                      : json_pointer_child(f.segment_pointer, f.key);
  };
  // nlohmann's what() is "[json.exception.NAME.ID] ..." (parse errors add "parse error at line
  // L, column C: "); keep only the explanation.
  auto explanation = [](const std::string& what, bool has_position) {
    const auto id_end = what.find("] ");
    std::string rest = id_end != std::string::npos ? what.substr(id_end + 2) : what;
    if (has_position) {
      const auto pos = rest.find(": ");
      if (pos != std::string::npos) rest = rest.substr(pos + 2);
    }
    return rest;
  };
  try {
    return Json::parse(text, callback);
  } catch (const TooDeep&) {
  } catch (const Json::parse_error& e) {
    // e.byte is 1-based; turn it into a line and column for people.
    std::size_t line = 1, col = 1;
    for (std::size_t i = 0; i + 1 < e.byte && i < text.size(); ++i) {
      if (text[i] == '\n') {
        ++line;
        col = 1;
      } else {
        ++col;
      }
    }
    out.push_back({file, "", "invalid JSON at line " + std::to_string(line) + ", column " +
                                 std::to_string(col) + ": " + explanation(e.what(), true)});
  } catch (const Json::exception& e) {
    // out_of_range.406, a number beyond double range such as 1e400: reported at its member.
    out.push_back({file, current_pointer(),
                   explanation(e.what(), false) + " (numbers must be finite doubles)"});
  }
  return std::nullopt;
}

Json parse_json_or_throw(const std::string& text, const std::string& file) {
  Diagnostics diags;
  auto j = parse_json(text, file, diags);
  if (diags.empty() && j) return std::move(*j);
  throw std::runtime_error(diags.empty() ? file + ": not JSON" : diagnostics_text(diags));
}

std::optional<double> JsonContext::number(const Json& j, const std::string& pointer) const {
  if (!j.is_number()) {
    error(pointer, std::string("expected a number, found ") + json_type_name(j));
    return std::nullopt;
  }
  const double v = j.get<double>();
  if (!std::isfinite(v)) {
    error(pointer, "number is not finite");
    return std::nullopt;
  }
  return v;
}

std::optional<long long> JsonContext::integer(const Json& j, const std::string& pointer,
                                              long long lo, long long hi) const {
  if (!j.is_number_integer()) {
    std::string found = json_type_name(j);
    if (j.is_number()) {
      const double d = j.get<double>();
      found = std::trunc(d) == d
                  ? j.dump() + " (write integers without a decimal point or exponent)"
                  : "a fractional number";
    }
    error(pointer, "expected an integer, found " + found);
    return std::nullopt;
  }
  long long v = 0;
  if (j.is_number_unsigned()) {
    const auto u = j.get<unsigned long long>();
    if (u > static_cast<unsigned long long>(hi)) {
      error(pointer, "must be at most " + std::to_string(hi));
      return std::nullopt;
    }
    v = static_cast<long long>(u);
  } else {
    v = j.get<long long>();
  }
  if (v < lo || v > hi) {
    error(pointer, "must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], found " +
                       std::to_string(v));
    return std::nullopt;
  }
  return v;
}

ObjectReader::ObjectReader(const JsonContext& ctx, const Json& j, std::string pointer)
    : ctx_(ctx), object_(j.is_object() ? &j : nullptr), pointer_(std::move(pointer)) {
  if (!object_) ctx_.error(pointer_, std::string("expected an object, found ") + json_type_name(j));
}

bool ObjectReader::has(const std::string& key) const {
  return object_ && object_->contains(key);
}

const Json* ObjectReader::get(const std::string& key, bool required) {
  if (!object_) return nullptr;
  read_.insert(key);
  const auto it = object_->find(key);
  if (it == object_->end()) {
    if (required) ctx_.error(pointer_, "missing key \"" + key + "\"");
    return nullptr;
  }
  return &*it;
}

std::optional<double> ObjectReader::number(const std::string& key, bool required) {
  const Json* j = get(key, required);
  return j ? ctx_.number(*j, child(key)) : std::nullopt;
}

std::optional<double> ObjectReader::positive(const std::string& key, bool required) {
  auto v = number(key, required);
  if (v && !(*v > 0.0)) {
    ctx_.error(child(key), "must be > 0, found " + Json(*v).dump());
    return std::nullopt;
  }
  return v;
}

std::optional<double> ObjectReader::number_in(const std::string& key, double lo, double hi,
                                              bool required) {
  auto v = number(key, required);
  if (v && !(*v >= lo && *v <= hi)) {
    ctx_.error(child(key), "must be in [" + Json(lo).dump() + ", " + Json(hi).dump() +
                               "], found " + Json(*v).dump());
    return std::nullopt;
  }
  return v;
}

std::optional<long long> ObjectReader::integer(const std::string& key, long long lo, long long hi,
                                               bool required) {
  const Json* j = get(key, required);
  return j ? ctx_.integer(*j, child(key), lo, hi) : std::nullopt;
}

std::optional<std::string> ObjectReader::string(const std::string& key, bool required) {
  const Json* j = get(key, required);
  if (!j) return std::nullopt;
  if (!j->is_string()) {
    ctx_.error(child(key), std::string("expected a string, found ") + json_type_name(*j));
    return std::nullopt;
  }
  return j->get<std::string>();
}

void ObjectReader::finish() {
  if (!object_) return;
  for (const auto& [key, value] : object_->items())
    if (!read_.count(key)) ctx_.error(child(key), "unknown key \"" + key + "\"");
}

}  // namespace rrtbench
