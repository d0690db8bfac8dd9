#pragma once
// DIR/runs.journal.csv: every finished run of an unfinished reproduce, one runs.csv line each
// (no header), appended as runs complete so an interrupted run resumes where it stopped.
#include <cstdio>
#include <mutex>
#include <string>
#include <vector>

#include "runner/runs_csv.h"

namespace rrtbench::cli {

/// The journal's complete lines; a cut-off last line (a kill mid-write) is dropped from the file
/// so appending starts on a line of its own. Throws std::runtime_error naming the file for a
/// line that does not parse. A missing file has no runs.
std::vector<RunRow> read_journal(const std::string& path);

class Journal {
 public:
  /// Opens `path` for appending; throws std::runtime_error when it cannot.
  explicit Journal(const std::string& path);
  ~Journal();
  Journal(const Journal&) = delete;
  Journal& operator=(const Journal&) = delete;
  /// Appends one row and flushes it; safe to call from several threads.
  void append(const RunRow& row);

 private:
  std::FILE* file_ = nullptr;
  std::mutex mutex_;
};

}  // namespace rrtbench::cli
