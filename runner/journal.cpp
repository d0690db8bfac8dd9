#include "runner/journal.h"

#include <fcntl.h>
#include <unistd.h>

#include <sys/stat.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <optional>
#include <stdexcept>

#include "core/text_file.h"
#include "runner/atomic_file.h"
#include "runner/csv.h"

namespace rrtbench::cli {

namespace {

// A header, not a run: every run's line has its query, trial and seed, numbers, where a header
// has only column names.
bool is_header(const std::string& line) {
  const std::vector<std::string> f = split_csv_line(line, "journal");
  return std::all_of(f.begin(), f.end(), [](const std::string& c) {
    return !c.empty() && std::isalpha(static_cast<unsigned char>(c.front()));
  });
}

// The schema of a journal whose first line is a run: an older rrtbench's, which wrote no header,
// told by its column count.
RunsCsvSchema headerless_schema(const std::string& line, const std::string& where) {
  const std::size_t columns = split_csv_line(line, where).size();
  if (auto schema = RunsCsvSchema::of_column_count(columns)) return *schema;
  throw std::runtime_error(where + ": expected " + std::to_string(RunsCsvSchema::today().columns()) +
                           " columns (or a runs.csv header), found " + std::to_string(columns));
}

}  // namespace

std::vector<RunResult> read_journal(const std::string& path) {
  if (!std::filesystem::exists(path)) return {};
  const std::string text = read_text_file_or_throw(path);
  std::vector<RunResult> rows;
  std::optional<RunsCsvSchema> schema;
  std::size_t begin = 0;
  int line = 1;
  for (std::size_t end; (end = text.find('\n', begin)) != std::string::npos; begin = end + 1, ++line) {
    std::string content = text.substr(begin, end - begin);
    if (!content.empty() && content.back() == '\r') content.pop_back();  // edited on Windows
    const std::string where = path + ": line " + std::to_string(line);
    try {
      if (line == 1 && is_header(content)) {
        schema = RunsCsvSchema::of_header(content, where);
        continue;
      }
      if (!schema) schema = headerless_schema(content, where);
      rows.push_back(schema->parse(content, where));
    } catch (const std::runtime_error& e) {
      throw std::runtime_error(std::string(e.what()) + "; the journal is damaged: delete line " + std::to_string(line) +
                               " to redo only that run, or remove " + path + " to redo all its runs, or use another --out");
    }
  }
  // A kill may come during the repair: the complete lines go to a new file renamed over the
  // journal, never written in place, so the journal is either as it was or exactly its complete
  // lines (a truncate-and-rewrite killed midway would lose every finished run).
  // A journal without a header or of another version's columns is rewritten as today's, header
  // first, so that the runs appended after it are of its columns and run i is on line i + 2.
  const bool headed = text.compare(0, runs_csv_header().size(), runs_csv_header()) == 0;
  const bool rewrite = schema && !(headed && schema->is_today());
  if (begin == text.size() && !rewrite) return rows;
  std::string complete = text.substr(0, begin);
  if (rewrite) {
    complete = runs_csv_header();
    for (const RunResult& r : rows) complete += to_csv_line(r);
  }
  try {
    write_file_atomically(path, complete);
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(std::string(e.what()) + " (" +
                             (rewrite ? "rewriting the journal with a header" : "dropping the journal's cut-off last line") +
                             "; the journal is unchanged: free space and run the same command again)");
  }
  return rows;
}

Journal::Journal(const std::string& path)
    : path_(path), fd_(::open(path.c_str(), O_WRONLY | O_APPEND | O_CREAT | O_CLOEXEC, 0644)) {
  if (fd_ < 0) throw std::runtime_error(path + ": cannot open for appending: " + std::strerror(errno));
  struct stat st {};
  if (::fstat(fd_, &st) != 0) {
    const int err = errno;
    ::close(fd_);
    throw std::runtime_error(path + ": cannot read its size: " + std::strerror(err));
  }
  // A new journal starts with the header; a resumed one has its own (read_journal saw to it).
  if (st.st_size == 0) {
    try {
      write_line(runs_csv_header());
    } catch (...) {
      ::close(fd_);
      throw;
    }
  }
}

Journal::~Journal() { ::close(fd_); }

void Journal::append(const RunResult& row) {
  const std::string line = to_csv_line(row);
  std::lock_guard<std::mutex> lock(mutex_);
  write_line(line);
}

void Journal::write_line(const std::string& line) {
  if (failed_) throw std::runtime_error(path_ + ": an earlier write to the journal failed");
  // One write(2) per row with no stdio buffer: nothing is left pending to be glued to a later row.
  for (std::size_t done = 0; done < line.size();) {
    const ssize_t n = ::write(fd_, line.data() + done, line.size() - done);
    if (n > 0) {
      done += static_cast<std::size_t>(n);
      continue;
    }
    if (n < 0 && errno == EINTR) continue;
    const int err = n < 0 ? errno : EIO;
    failed_ = true;
    const bool full = err == ENOSPC || err == EDQUOT || err == EFBIG;
    throw std::runtime_error(path_ + ": cannot record a finished run: " + std::strerror(err) +
                             (full ? " (the disk is full, or a file size limit was reached)" : "") +
                             "; the runs recorded so far are kept: " + (full ? "free space and " : "") +
                             "run the same command again to resume");
  }
}

}  // namespace rrtbench::cli
