#include "runner/journal.h"

#include <fstream>
#include <iterator>
#include <stdexcept>

namespace rrtbench::cli {

std::vector<RunRow> read_journal(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  const std::string text((std::istreambuf_iterator<char>(in)), {});
  std::vector<RunRow> rows;
  std::size_t begin = 0;
  int line = 1;
  for (std::size_t end; (end = text.find('\n', begin)) != std::string::npos; begin = end + 1, ++line)
    rows.push_back(parse_csv_line(text.substr(begin, end - begin), path + ": line " + std::to_string(line)));
  if (begin != text.size()) std::ofstream(path, std::ios::binary | std::ios::trunc) << text.substr(0, begin);
  return rows;
}

Journal::Journal(const std::string& path) : file_(std::fopen(path.c_str(), "ab")) {
  if (!file_) throw std::runtime_error(path + ": cannot open for appending");
}

Journal::~Journal() { std::fclose(file_); }

void Journal::append(const RunRow& row) {
  const std::string line = to_csv_line(row);
  std::lock_guard<std::mutex> lock(mutex_);
  std::fputs(line.c_str(), file_);
  std::fflush(file_);
}

}  // namespace rrtbench::cli
