#pragma once
// The project's one CSV reader and writer (RFC 4180: fields holding a comma, quote or line break
// are quoted, quotes doubled; a quoted field may not span lines here). Every message names the
// file and line.
#include <string>
#include <vector>

namespace rrtbench::cli {

struct CsvFile {
  std::string path;
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  std::vector<int> lines;  // the line number of each row, for messages

  /// The index of a header column; -1 when absent and not required, else std::runtime_error.
  int column(const std::string& name, bool required = true) const;
  std::string where(std::size_t row) const;
};

/// One line (without its line break) split into fields; throws std::runtime_error naming `where`.
std::vector<std::string> split_csv_line(const std::string& line, const std::string& where);
/// Reads a whole file: its header, then rows of the header's width (blank lines skipped, a CR
/// before the line break dropped). Throws std::runtime_error "PATH: line N: ...".
CsvFile read_csv(const std::string& path);

std::string csv_field(const std::string& s);
/// Fields joined by commas, quoted where needed, with a line break.
std::string csv_line(const std::vector<std::string>& fields);

/// %.17g: a double that reads back as the same double.
std::string exact_number(double v);

}  // namespace rrtbench::cli
