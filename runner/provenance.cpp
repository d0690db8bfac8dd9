#include "runner/provenance.h"

#include <sys/utsname.h>

#include <cstdio>
#include <fstream>

#include "runner/parallel.h"

namespace rrtbench::cli {
namespace {

std::string command_output(const std::string& cmd) {
  std::string out;
  if (FILE* p = ::popen(cmd.c_str(), "r")) {
    char buf[256];
    while (std::fgets(buf, sizeof buf, p)) out += buf;
    ::pclose(p);
  }
  while (!out.empty() && (out.back() == '\n' || out.back() == '\r')) out.pop_back();
  return out;
}

}  // namespace

OrderedJson machine_json() {
  OrderedJson m;
  struct utsname u {};
  if (::uname(&u) == 0) {
    m["system"] = std::string(u.sysname) + " " + u.release + " " + u.machine;
    m["host"] = u.nodename;
  }
  m["hardware_threads"] = default_jobs();
  std::ifstream cpu("/proc/cpuinfo");
  for (std::string line; std::getline(cpu, line);)
    if (line.rfind("model name", 0) == 0) {
      m["cpu"] = line.substr(line.find(':') + 2);
      break;
    }
  return m;
}

std::string git_commit() {
  return command_output("git -C '" RRTBENCH_SOURCE_DIR "' rev-parse HEAD 2>/dev/null");
}

bool git_dirty() {
  return !command_output("git -C '" RRTBENCH_SOURCE_DIR "' status --porcelain --untracked-files=no 2>/dev/null").empty();
}

}  // namespace rrtbench::cli
