// runner/atomic_file.h: a failed write is reported with the reason of its first failure; the
// temporaries a killed write leaves are known by their names.
#include "runner/atomic_file.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <string>

namespace {

namespace fs = std::filesystem;

// The temporary made a link to /dev/full: the write fails with ENOSPC, as on a full disk; the
// fsync that follows fails too, with EINVAL (a device), which must not become the reason given.
TEST(AtomicFile, AFullDiskIsReportedAsOneNotAsWhatFailedAfter) {
  const fs::path dir = fs::temp_directory_path() / ("rrtbench_atomic_file_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path target = dir / "runs.csv";
  fs::create_symlink("/dev/full", target.string() + ".tmp." + std::to_string(::getpid()));
  std::string message;
  try {
    rrtbench::cli::write_file_atomically(target.string(), std::string(100'000, 'x'));
  } catch (const std::runtime_error& e) {
    message = e.what();
  }
  EXPECT_NE(message.find(target.string() + ": write failed: " + std::strerror(ENOSPC)), std::string::npos) << message;
  EXPECT_FALSE(fs::exists(target));
  EXPECT_TRUE(fs::is_empty(dir)) << "the temporary is removed";
  fs::remove_all(dir);
}

TEST(AtomicFile, ATemporaryIsKnownByItsName) {
  using rrtbench::cli::atomic_write_target;
  EXPECT_EQ(atomic_write_target("runs.csv.tmp.4242"), "runs.csv");
  EXPECT_EQ(atomic_write_target("a.tmp.b.json.tmp.7"), "a.tmp.b.json");
  for (const char* other : {"runs.csv", "runs.csv.tmp.", "runs.csv.tmp.42x", ".tmp.42", "notes.tmp"})
    EXPECT_EQ(atomic_write_target(other), std::nullopt) << other;
}

}  // namespace
