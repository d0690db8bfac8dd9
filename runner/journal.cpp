#include "runner/journal.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <stdexcept>

#include "core/text_file.h"
#include "runner/atomic_file.h"

namespace rrtbench::cli {

std::vector<RunResult> read_journal(const std::string& path) {
  if (!std::filesystem::exists(path)) return {};
  const std::string text = read_text_file_or_throw(path);
  std::vector<RunResult> rows;
  std::size_t begin = 0;
  int line = 1;
  for (std::size_t end; (end = text.find('\n', begin)) != std::string::npos; begin = end + 1, ++line) {
    std::string content = text.substr(begin, end - begin);
    if (!content.empty() && content.back() == '\r') content.pop_back();  // edited on Windows
    const std::string where = path + ": line " + std::to_string(line);
    try {
      rows.push_back(parse_csv_line(content, where));
    } catch (const std::runtime_error& e) {
      throw std::runtime_error(std::string(e.what()) + "; the journal is damaged: delete line " + std::to_string(line) +
                               " to redo only that run, or remove " + path + " to redo all its runs, or use another --out");
    }
  }
  // A kill may come during the repair: the complete lines go to a new file renamed over the
  // journal, never written in place, so the journal is either as it was or exactly its complete
  // lines (a truncate-and-rewrite killed midway would lose every finished run).
  if (begin == text.size()) return rows;
  try {
    write_file_atomically(path, text.substr(0, begin));
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(std::string(e.what()) + " (dropping the journal's cut-off last line; the journal is " +
                             "unchanged: free space and run the same command again)");
  }
  return rows;
}

Journal::Journal(const std::string& path)
    : path_(path), fd_(::open(path.c_str(), O_WRONLY | O_APPEND | O_CREAT | O_CLOEXEC, 0644)) {
  if (fd_ < 0) throw std::runtime_error(path + ": cannot open for appending: " + std::strerror(errno));
}

Journal::~Journal() { ::close(fd_); }

void Journal::append(const RunResult& row) {
  const std::string line = to_csv_line(row);
  std::lock_guard<std::mutex> lock(mutex_);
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
