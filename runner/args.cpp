#include "runner/args.h"

#include <algorithm>

#include <charconv>
#include <cmath>
#include <limits>

namespace rrtbench::cli {

Args::Args(const std::vector<std::string>& argv, const std::vector<std::string>& flags) {
  for (std::size_t i = 0; i < argv.size(); ++i) {
    const std::string& a = argv[i];
    if (a.rfind("--", 0) != 0) {
      positional_.push_back(a);
      continue;
    }
    std::string name = a.substr(2), value;
    const auto eq = name.find('=');
    const bool inline_value = eq != std::string::npos;
    if (inline_value) {
      value = name.substr(eq + 1);
      name = name.substr(0, eq);
    }
    bool known = false;
    for (const auto& f : flags) known = known || f == name;
    if (!known) throw UsageError("unknown option --" + name);
    if (!inline_value) {
      if (i + 1 >= argv.size()) throw UsageError("option --" + name + " needs a value");
      value = argv[++i];
    }
    // No option takes "" (a path above all: --out "" once wrote into / and the working directory).
    if (value.empty()) throw UsageError("option --" + name + " needs a non-empty value");
    if (!values_.emplace(name, value).second) throw UsageError("option --" + name + " given twice");
  }
}

std::optional<std::string> Args::get(const std::string& flag) const {
  const auto it = values_.find(flag);
  if (it == values_.end()) return std::nullopt;
  return it->second;
}

std::string Args::required(const std::string& flag) const {
  auto v = get(flag);
  if (!v) throw UsageError("missing required option --" + flag);
  return *v;
}

long long parse_integer(const std::string& text, const std::string& what, long long lo,
                        long long hi) {
  long long v = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec == std::errc::result_out_of_range && end == text.data() + text.size())
    throw UsageError(what + ": " + text + " is outside [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  if (ec != std::errc() || end != text.data() + text.size() || text.empty())
    throw UsageError(what + ": \"" + text + "\" is not an integer");
  if (v < lo || v > hi)
    throw UsageError(what + ": " + text + " is outside [" + std::to_string(lo) + ", " +
                     std::to_string(hi) + "]");
  return v;
}

double parse_double(const std::string& text, const std::string& what) {
  double v = 0.0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc() || end != text.data() + text.size() || text.empty() || !std::isfinite(v))
    throw UsageError(what + ": \"" + text + "\" is not a finite number");
  return v;
}

double parse_time_limit(const std::string& text) {
  if (text == "none") return std::numeric_limits<double>::infinity();
  const double v = parse_double(text, "--time-limit");
  if (!(v > 0.0)) throw UsageError("--time-limit: \"" + text + "\" is not a positive number of seconds");
  return v;
}

std::vector<double> parse_double_list(const std::string& text, const std::string& what) {
  std::vector<double> out;
  std::size_t begin = 0;
  while (true) {
    const auto comma = text.find(',', begin);
    out.push_back(parse_double(text.substr(begin, comma - begin), what));
    if (comma == std::string::npos) break;
    begin = comma + 1;
  }
  return out;
}

void no_positional(const Args& args) {
  if (!args.positional().empty())
    throw UsageError("unexpected argument \"" + args.positional().front() + "\"");
}

std::vector<int> parse_task_list(const std::string& text) {
  std::vector<int> out;
  for (std::size_t begin = 0; begin <= text.size();) {
    const std::size_t comma = std::min(text.find(',', begin), text.size());
    const int task = static_cast<int>(parse_integer(text.substr(begin, comma - begin), "--tasks", 1, 1000));
    if (std::find(out.begin(), out.end(), task) != out.end())
      throw UsageError("--tasks: task " + std::to_string(task) + " is listed twice");
    out.push_back(task);
    begin = comma + 1;
  }
  return out;
}

std::pair<int, int> parse_shard(const std::string& text) {
  const auto slash = text.find('/');
  if (slash == std::string::npos) throw UsageError("--shard: expected K/N, e.g. 2/4");
  const int shard = static_cast<int>(parse_integer(text.substr(0, slash), "--shard", 1, 1'000'000));
  const int shards = static_cast<int>(parse_integer(text.substr(slash + 1), "--shard", 1, 1'000'000));
  if (shard > shards) throw UsageError("--shard: K must be in [1, N]");
  return {shard, shards};
}

}  // namespace rrtbench::cli
