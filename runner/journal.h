#pragma once
// DIR/runs.journal.csv: every finished run of an unfinished reproduce, one runs.csv line each
// (no header), appended as runs complete so an interrupted run resumes where it stopped.
#include <mutex>
#include <string>
#include <vector>

#include "runner/runs_csv.h"

namespace rrtbench::cli {

/// The journal's complete lines (LF or CRLF). A cut-off last line (a kill or a full disk
/// mid-write) is dropped from the file so appending starts on a line of its own. Throws
/// std::runtime_error naming the file and line, with how to recover, for a line that does not
/// parse, and for a path that cannot be read (a directory, say). A missing file has no runs.
std::vector<RunResult> read_journal(const std::string& path);

class Journal {
 public:
  /// Opens `path` for appending; throws std::runtime_error when it cannot.
  explicit Journal(const std::string& path);
  ~Journal();
  Journal(const Journal&) = delete;
  Journal& operator=(const Journal&) = delete;
  /// Appends one row in a single write; safe to call from several threads. Throws
  /// std::runtime_error (the disk is full, say) saying that rerunning resumes; after a failure
  /// every later call throws too, so a torn row stays the journal's last line.
  void append(const RunResult& row);

 private:
  std::string path_;
  int fd_ = -1;
  bool failed_ = false;
  std::mutex mutex_;
};

}  // namespace rrtbench::cli
