#pragma once
// One rrtbench at a time writes a results directory: an exclusive flock(2) on DIR/.rrtbench.lock,
// held for the object's lifetime, the holder's pid@hostname written in the file for the message
// another process gets. The kernel drops the lock when the process ends, even by kill -9, so a
// stale lock file never blocks a later run; the file itself is left in place (removing it would
// let two processes lock two different files of the same name). On a filesystem without flock
// (some Lustre and NFS mounts) there is no lock: a warning says so and the run goes on.
#include <string>

namespace rrtbench::cli {

/// The lock file's name in the directory.
inline constexpr const char* kLockFileName = ".rrtbench.lock";

class DirLock {
 public:
  /// Takes the lock without waiting. Throws std::runtime_error naming the directory and the
  /// holder's pid@hostname when another process holds it, or when the lock file cannot be
  /// created or locked; warns on stderr, and holds nothing, when the filesystem has no locks.
  explicit DirLock(const std::string& dir);
  ~DirLock();
  DirLock(const DirLock&) = delete;
  DirLock& operator=(const DirLock&) = delete;

 private:
  int fd_ = -1;
};

}  // namespace rrtbench::cli
