#include "runner/dir_lock.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <stdexcept>

namespace rrtbench::cli {

DirLock::DirLock(const std::string& dir) {
  const std::string path = (std::filesystem::path(dir.empty() ? "." : dir) / ".rrtbench.lock").string();
  fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0) throw std::runtime_error(path + ": cannot create the lock file: " + std::strerror(errno));
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    const int err = errno;
    char pid[32] = {};
    const ssize_t n = ::pread(fd_, pid, sizeof pid - 1, 0);
    ::close(fd_);
    if (err != EWOULDBLOCK) throw std::runtime_error(path + ": cannot lock: " + std::strerror(err));
    const std::string holder = n > 0 ? "pid " + std::string(pid, static_cast<std::size_t>(n)) : "a pid not yet written";
    throw std::runtime_error(dir + " is in use by another rrtbench (" + holder + ", holding " + path +
                             "); wait for it to finish, or use another directory");
  }
  const std::string me = std::to_string(::getpid());
  // Only for the message above: a failure here does not weaken the lock.
  [[maybe_unused]] const bool noted =
      ::ftruncate(fd_, 0) == 0 && ::pwrite(fd_, me.data(), me.size(), 0) == static_cast<ssize_t>(me.size());
}

DirLock::~DirLock() { ::close(fd_); }

}  // namespace rrtbench::cli
