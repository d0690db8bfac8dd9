#include "runner/atomic_file.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <stdexcept>
#include <unistd.h>

namespace rrtbench::cli {

namespace {

constexpr const char* kTemporaryMark = ".tmp.";

}  // namespace

void write_file_atomically(const std::string& path, const std::string& contents) {
  const std::string tmp = path + kTemporaryMark + std::to_string(::getpid());
  std::FILE* f = std::fopen(tmp.c_str(), "wb");
  if (!f) throw std::runtime_error(path + ": cannot write: " + std::strerror(errno));
  // The first failure's errno is the reason: what runs after it may fail in its turn or change
  // errno (fsync's EINVAL after a write's ENOSPC, fclose, remove).
  int write_error = 0;
  if (std::fwrite(contents.data(), 1, contents.size(), f) != contents.size() || std::fflush(f) != 0 ||
      ::fsync(::fileno(f)) != 0)
    write_error = errno;
  if (std::fclose(f) != 0 && write_error == 0) write_error = errno;
  if (write_error != 0) {
    std::remove(tmp.c_str());
    throw std::runtime_error(path + ": write failed: " + std::strerror(write_error));
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const int err = errno;
    std::remove(tmp.c_str());
    throw std::runtime_error(path + ": cannot rename into place: " + std::strerror(err));
  }
  // The rename is durable only once the directory is on disk too (as SQLite and git do); until
  // then a power loss may bring back the old file, never a partial one.
  const std::filesystem::path parent = std::filesystem::path(path).parent_path();
  const std::string dir = parent.empty() ? std::string(".") : parent.string();
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  const bool synced = fd >= 0 && ::fsync(fd) == 0;
  const int err = errno;
  if (fd >= 0) ::close(fd);
  if (!synced) throw std::runtime_error(dir + ": cannot sync the directory after writing " + path + ": " + std::strerror(err));
}

std::optional<std::string> atomic_write_target(const std::string& file_name) {
  const std::string mark = kTemporaryMark;
  const std::size_t at = file_name.rfind(mark);
  if (at == std::string::npos || at == 0 || at + mark.size() == file_name.size()) return std::nullopt;
  const bool pid = std::all_of(file_name.begin() + static_cast<std::ptrdiff_t>(at + mark.size()), file_name.end(),
                               [](unsigned char c) { return std::isdigit(c) != 0; });
  if (!pid) return std::nullopt;
  return file_name.substr(0, at);
}

}  // namespace rrtbench::cli
