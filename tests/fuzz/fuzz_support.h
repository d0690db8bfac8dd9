#pragma once
// What every libFuzzer target in tests/fuzz/ shares. Contract of a target: the input is read as
// text; the errors a loader promises (diagnostics, std::runtime_error, std::invalid_argument)
// are the expected outcome of bad input and are swallowed; anything else (a crash, a sanitizer
// report, an exception of another type, a hang or an allocation past -rss_limit_mb) is a finding.
#include <stdlib.h>
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

namespace rrtbench::fuzz {

/// The repository the targets were built from (its scenarios/ are the fixed inputs).
inline const std::filesystem::path kSourceDir = RRTBENCH_SOURCE_DIR;

inline std::string input_text(const std::uint8_t* data, std::size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

/// Runs f(), treating the documented input errors as the normal result of bad input.
template <class F>
void expect_input_errors_only(F&& f) {
  try {
    f();
  } catch (const std::runtime_error&) {
  } catch (const std::invalid_argument&) {
  }
}

/// A directory of this process's own under $TMPDIR (or /tmp), removed at exit; for the readers
/// that only take a path.
class ProcessTempDir {
 public:
  ProcessTempDir() {
    const char* tmp = std::getenv("TMPDIR");
    std::string templ = std::string(tmp && *tmp ? tmp : "/tmp") + "/rrtbench-fuzz-XXXXXX";
    if (!mkdtemp(templ.data())) throw std::logic_error("fuzz: cannot create a temporary directory");
    path_ = templ;
  }
  ~ProcessTempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  ProcessTempDir(const ProcessTempDir&) = delete;
  ProcessTempDir& operator=(const ProcessTempDir&) = delete;

  /// Writes `text` to NAME in the directory and returns its path. The old file is removed first,
  /// not truncated: on ext4 truncating a file that is then rewritten forces it to disk
  /// (auto_da_alloc), which made every input cost a disk write.
  std::string write(const std::string& name, const std::string& text) const {
    const std::string p = (path_ / name).string();
    std::error_code ec;
    std::filesystem::remove(p, ec);
    std::ofstream out(p, std::ios::binary | std::ios::trunc);
    out << text;
    out.close();
    if (!out) throw std::logic_error("fuzz: cannot write " + p);
    return p;
  }

 private:
  std::filesystem::path path_;
};

inline const ProcessTempDir& temp_dir() {
  static const ProcessTempDir dir;
  return dir;
}

}  // namespace rrtbench::fuzz
