#pragma once
// Command-line flags: "--name value" pairs, each allowed once, unknown flags and empty values
// rejected.
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace rrtbench::cli {

/// A usage error: printed with the command's usage, exit code 2.
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class Args {
 public:
  /// `flags` are the accepted names without "--"; everything not a flag is positional.
  Args(const std::vector<std::string>& argv, const std::vector<std::string>& flags);
  std::optional<std::string> get(const std::string& flag) const;
  std::string required(const std::string& flag) const;
  const std::vector<std::string>& positional() const { return positional_; }

 private:
  std::map<std::string, std::string> values_;
  std::vector<std::string> positional_;
};

long long parse_integer(const std::string& text, const std::string& what, long long lo,
                        long long hi);
double parse_double(const std::string& text, const std::string& what);
/// --time-limit S: a finite number of seconds > 0, or "none" (infinity: no limit, also where the
/// scenario sets one).
double parse_time_limit(const std::string& text);
std::vector<double> parse_double_list(const std::string& text, const std::string& what);
/// --tasks 1,3: task numbers in [1, 1000], none twice.
std::vector<int> parse_task_list(const std::string& text);
/// --shard K/N: 1 <= K <= N.
std::pair<int, int> parse_shard(const std::string& text);

/// Rejects positional arguments: the commands that use this take flags only.
void no_positional(const Args& args);

}  // namespace rrtbench::cli
