#pragma once
// DIR/runs.journal.csv: every finished run of an unfinished reproduce, one runs.csv line each
// after runs.csv's header, appended as runs complete so an interrupted run resumes where it
// stopped. An older rrtbench wrote no header: its journal's version is told by its column count.
#include <mutex>
#include <string>
#include <vector>

#include "runner/runs_csv.h"

namespace rrtbench::cli {

/// The journal's runs: its complete lines (LF or CRLF) after the header. A cut-off last line (a
/// kill or a full disk mid-write) is dropped from the file so appending starts on a line of its
/// own; a journal without today's header (an older rrtbench's) is rewritten with it and its runs
/// in today's columns, so the file's run i is on line i + 2 when this returns. Throws
/// std::runtime_error naming the file and line, with how to recover, for a line that does not
/// parse, and for a path that cannot be read (a directory, say). A missing file has no runs.
std::vector<RunResult> read_journal(const std::string& path);

class Journal {
 public:
  /// Opens `path` for appending, writing runs.csv's header when the file is empty (new); throws
  /// std::runtime_error when it cannot.
  explicit Journal(const std::string& path);
  ~Journal();
  Journal(const Journal&) = delete;
  Journal& operator=(const Journal&) = delete;
  /// Appends one row in a single write; safe to call from several threads. Throws
  /// std::runtime_error (the disk is full, say) saying that rerunning resumes; after a failure
  /// every later call throws too, so a torn row stays the journal's last line.
  void append(const RunResult& row);

 private:
  void write_line(const std::string& line);  // the caller holds mutex_, or is the constructor

  std::string path_;
  int fd_ = -1;
  bool failed_ = false;
  std::mutex mutex_;
};

}  // namespace rrtbench::cli
