#include "runner/csv.h"

#include <cstdio>
#include <sstream>
#include <stdexcept>

#include "core/text_file.h"

namespace rrtbench::cli {

int CsvFile::column(const std::string& name, bool required) const {
  for (std::size_t i = 0; i < header.size(); ++i)
    if (header[i] == name) return static_cast<int>(i);
  if (required) throw std::runtime_error(path + ": line 1: no column \"" + name + "\"");
  return -1;
}

std::string CsvFile::where(std::size_t row) const { return path + ": line " + std::to_string(lines[row]); }

std::vector<std::string> split_csv_line(const std::string& line, const std::string& where) {
  std::vector<std::string> out;
  std::string field;
  std::size_t i = 0;
  while (true) {
    field.clear();
    if (i < line.size() && line[i] == '"') {
      ++i;
      while (true) {
        if (i >= line.size()) throw std::runtime_error(where + ": unterminated quoted field");
        if (line[i] == '"') {
          if (i + 1 < line.size() && line[i + 1] == '"') {
            field += '"';
            i += 2;
            continue;
          }
          ++i;
          break;
        }
        field += line[i++];
      }
      if (i < line.size() && line[i] != ',')
        throw std::runtime_error(where + ": text after a quoted field");
    } else {
      while (i < line.size() && line[i] != ',') {
        if (line[i] == '"') throw std::runtime_error(where + ": a quote inside an unquoted field");
        field += line[i++];
      }
    }
    out.push_back(field);
    if (i >= line.size()) return out;
    ++i;  // the comma
  }
}

CsvFile read_csv(const std::string& path) {
  std::istringstream in(read_text_file_or_throw(path));
  CsvFile f;
  f.path = path;
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const std::string where = path + ": line " + std::to_string(n);
    if (n == 1) {
      f.header = split_csv_line(line, where);
      continue;
    }
    if (line.empty()) continue;
    auto fields = split_csv_line(line, where);
    if (fields.size() != f.header.size())
      throw std::runtime_error(where + ": expected " + std::to_string(f.header.size()) +
                               " columns, found " + std::to_string(fields.size()));
    f.rows.push_back(std::move(fields));
    f.lines.push_back(n);
  }
  if (f.header.empty()) throw std::runtime_error(path + ": empty file");
  return f;
}

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

std::string csv_line(const std::vector<std::string>& fields) {
  std::string s;
  for (std::size_t i = 0; i < fields.size(); ++i) {
    if (i) s += ',';
    s += csv_field(fields[i]);
  }
  s += '\n';
  return s;
}

std::string exact_number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

}  // namespace rrtbench::cli
