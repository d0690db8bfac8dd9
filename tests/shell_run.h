#pragma once
// Runs a shell command as the CLI tests need it: exit status, stdout and stderr captured.
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

namespace rrtbench::testing {

struct ShellRun {
  int status = -1;  // the exit code, -1 when killed by a signal
  std::string out;
  std::string err;
};

inline ShellRun run_shell(const std::string& command) {
  static int calls = 0;
  const std::filesystem::path err_file =
      std::filesystem::temp_directory_path() /
      ("rrtbench_test_err_" + std::to_string(::getpid()) + "_" + std::to_string(++calls));
  ShellRun r;
  FILE* p = ::popen((command + " 2>'" + err_file.string() + "'").c_str(), "r");
  char buf[4096];
  for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, p)) > 0;) r.out.append(buf, n);
  const int st = ::pclose(p);
  r.status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  std::ifstream e(err_file);
  r.err.assign(std::istreambuf_iterator<char>(e), {});
  std::filesystem::remove(err_file);
  return r;
}

/// The rrtbench executable under test (RRTBENCH_EXE) with `args`.
inline ShellRun run_rrtbench(const std::string& args) {
  return run_shell(std::string(RRTBENCH_EXE) + " " + args);
}

}  // namespace rrtbench::testing
