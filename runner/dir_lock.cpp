#include "runner/dir_lock.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <stdexcept>

namespace rrtbench::cli {
namespace {

// pid@hostname: on a cluster the holder may run on another node, where its pid alone names nothing.
std::string holder_name() {
  char host[256] = {};
  if (::gethostname(host, sizeof host - 1) != 0) std::snprintf(host, sizeof host, "unknown-host");
  return std::to_string(::getpid()) + "@" + host;
}

// The errors of a filesystem that has no flock (Lustre mounted without it: ENOSYS; some NFS:
// ENOLCK; others: EOPNOTSUPP), not of a lock that another process holds or of a broken file.
bool locks_unsupported(int err) { return err == ENOSYS || err == ENOLCK || err == EOPNOTSUPP; }

}  // namespace

DirLock::DirLock(const std::string& dir) {
  const std::string path = (std::filesystem::path(dir.empty() ? "." : dir) / kLockFileName).string();
  fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0) throw std::runtime_error(path + ": cannot create the lock file: " + std::strerror(errno));
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    const int err = errno;
    if (locks_unsupported(err)) {
      // Refusing would make rrtbench unusable there; the user is told what is not guarded.
      std::fprintf(stderr,
                   "%s: the filesystem does not support locks (%s); another rrtbench writing this directory would "
                   "not be stopped\n",
                   dir.c_str(), std::strerror(err));
      return;
    }
    char holder[512] = {};
    const ssize_t n = ::pread(fd_, holder, sizeof holder - 1, 0);
    ::close(fd_);
    if (err != EWOULDBLOCK) throw std::runtime_error(path + ": cannot lock: " + std::strerror(err));
    const std::string who =
        n > 0 ? "pid " + std::string(holder, static_cast<std::size_t>(n)) : "a pid not yet written";
    throw std::runtime_error(dir + " is in use by another rrtbench (" + who + ", holding " + path +
                             "); wait for it to finish, or use another directory");
  }
  const std::string me = holder_name();
  // Only for the message above: a failure here does not weaken the lock.
  [[maybe_unused]] const bool noted =
      ::ftruncate(fd_, 0) == 0 && ::pwrite(fd_, me.data(), me.size(), 0) == static_cast<ssize_t>(me.size());
}

DirLock::~DirLock() { ::close(fd_); }

}  // namespace rrtbench::cli
