#include "core/text_file.h"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace rrtbench {

std::variant<std::string, TextFileError> read_text_file(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (fs::is_directory(st)) return TextFileError{"is a directory, not a file"};
  // Checked before opening: a device or pipe (/dev/zero, a FIFO) would be read without end or
  // block the open.
  if (fs::exists(st) && !fs::is_regular_file(st))
    return TextFileError{"is not a regular file (a device or pipe cannot be an input)"};
  std::ifstream in(path, std::ios::binary);
  if (!in) return TextFileError{std::string("cannot open file: ") + std::strerror(errno)};
  const auto size = fs::file_size(path, ec);
  if (!ec && size > kMaxInputFileBytes)
    return TextFileError{"is " + std::to_string(size) + " bytes, more than any rrtbench input (" +
                         std::to_string(kMaxInputFileBytes) + ")"};
  std::ostringstream text;
  text << in.rdbuf();  // sets text's failbit on an empty file, which is not a read error
  if (in.bad()) return TextFileError{std::string("cannot read file: ") + std::strerror(errno)};
  return text.str();
}

std::string read_text_file_or_throw(const std::string& path) {
  auto text = read_text_file(path);
  if (auto* e = std::get_if<TextFileError>(&text)) throw std::runtime_error(path + ": " + e->message);
  return std::move(std::get<std::string>(text));
}

}  // namespace rrtbench
