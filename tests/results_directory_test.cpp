// The results directory of `rrtbench reproduce` under the accidents a cluster and a careless user
// bring: a journal cut off, damaged, edited on Windows or replaced by a directory; a full disk;
// two processes on one directory; a new configuration over old results; an empty --out; a
// scenario edited between a kill and the resume. Nothing finished is lost, nothing is mixed.
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include "runner/csv.h"
#include "runner/dir_lock.h"
#include "runner/runs_csv.h"
#include "shell_run.h"

namespace {

namespace fs = std::filesystem;

const std::string kExe = RRTBENCH_EXE;
const std::string kSource = RRTBENCH_SOURCE_DIR;

using Result = rrtbench::testing::ShellRun;

Result sh(const std::string& cmd) { return rrtbench::testing::run_shell(cmd); }

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

void write(const fs::path& p, const std::string& text) { std::ofstream(p, std::ios::binary) << text; }

// runs.csv with its last column (time_s) cut from every line.
std::string runs_without_time(const fs::path& dir) {
  std::ifstream in(dir / "runs.csv");
  std::string out;
  for (std::string line; std::getline(in, line);) out += line.substr(0, line.rfind(',')) + "\n";
  return out;
}

// The text up to and including its last line break: the complete lines.
std::string complete_lines(const std::string& text) { return text.substr(0, text.rfind('\n') + 1); }

class ResultsDirectory : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() / ("rrtbench_results_dir_" + std::to_string(::getpid()));
    fs::remove_all(root_);
    fs::create_directories(root_);
    // The fixture scenario copied here, so a test may edit it; 2 queries x 4 trials: 8 runs of
    // about 240 bytes each in runs.csv, well under a second.
    fs::copy_file(kSource + "/tests/data/good/fixture.json", root_ / "scenario.json");
    write(root_ / "plan.json", R"({"name": "tiny", "base_seed": 1, "trials": 4, "draw": "alias", "tasks": [)"
                               R"({"task": 1, "scenario": ")" + (root_ / "scenario.json").string() +
                                   R"(", "queries": 2, "samplers": ["uniform"]}]})");
  }
  void TearDown() override { fs::remove_all(root_); }
  std::string run(const std::string& dir, const std::string& extra = "") const {
    return kExe + " reproduce --plan " + (root_ / "plan.json").string() + " --paper " + kSource +
           "/results/paper --jobs 1 --out " + (root_ / dir).string() + " " + extra;
  }
  // The same command with writes beyond one 512-byte block (1024 in some shells) failing with
  // EFBIG, as on a nearly full disk. The limit binds every write of the process, to whatever
  // file, so its stderr goes through a pipe to a cat outside the limit (a redirection alone
  // would cut the messages at 512 bytes); the exit status is kept.
  std::string limited(const std::string& cmd) const {
    const std::string status = (root_ / "limited_status").string();
    return "{ { ( trap '' XFSZ; ulimit -f 1; exec " + cmd + " ) 2>&1 >/dev/null; echo $? >" + status +
           "; } | cat >&2; exit $(cat " + status + "); }";
  }
  fs::path root_;
};

TEST_F(ResultsDirectory, AJournalWithACutOffLastLineKeepsEveryCompleteLine) {
  ASSERT_EQ(sh(run("whole")).status, 0);
  ASSERT_EQ(sh(run("torn", "--max-runs 5")).status, 3);
  const fs::path journal = root_ / "torn" / "runs.journal.csv";
  const std::string lines = read(journal);
  ASSERT_EQ(std::count(lines.begin(), lines.end(), '\n'), 6);  // the header and 5 runs
  write(journal, lines + lines.substr(0, 100));  // a kill mid-write
  const Result r = sh(run("torn"));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("3 runs in"), std::string::npos) << r.err;  // the 5 complete lines kept
  EXPECT_EQ(runs_without_time(root_ / "torn"), runs_without_time(root_ / "whole"));
}

// The repair of a cut-off journal must never leave it shorter than its complete lines, even when
// it fails midway (here: a file size limit; in life: a kill or a full disk). A rewrite in place
// truncates first and loses every finished run.
// run_config.json is written by the first, unlimited run; the limited resume leaves it as it is,
// so the repair is the first write that meets the limit, whatever the length of the paths.
TEST_F(ResultsDirectory, AJournalRepairThatFailsMidwayLeavesTheJournalAsItWas) {
  ASSERT_EQ(sh(run("whole")).status, 0);
  ASSERT_EQ(sh(run("torn", "--max-runs 6")).status, 3);
  const fs::path journal = root_ / "torn" / "runs.journal.csv";
  const std::string torn = read(journal) + "task1,base,rrt,unif";
  ASSERT_GT(torn.size(), 1024u);
  write(journal, torn);
  const std::string config = read(root_ / "torn" / "run_config.json");
  const Result r = sh(limited(run("torn")));
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("dropping the journal's cut-off last line"), std::string::npos) << r.err;
  EXPECT_EQ(read(root_ / "torn" / "run_config.json"), config);
  const std::string after = read(journal);
  EXPECT_GE(after.size(), complete_lines(torn).size()) << r.err;
  EXPECT_EQ(after.substr(0, complete_lines(torn).size()), complete_lines(torn));
  const Result resumed = sh(run("torn"));
  ASSERT_EQ(resumed.status, 0) << resumed.err;
  EXPECT_EQ(runs_without_time(root_ / "torn"), runs_without_time(root_ / "whole"));
}

TEST_F(ResultsDirectory, AFailedJournalWriteStopsSayingSoAndARerunResumesExactly) {
  ASSERT_EQ(sh(run("whole")).status, 0);
  // run_config.json first, unlimited: the limit then meets the journal, whatever the paths' length.
  ASSERT_EQ(sh(run("full", "--max-runs 0")).status, 3);
  const Result full = sh(limited(run("full")));
  EXPECT_EQ(full.status, 2);
  EXPECT_NE(full.err.find("runs.journal.csv: cannot record a finished run: File too large"), std::string::npos)
      << full.err;
  EXPECT_NE(full.err.find("run the same command again to resume"), std::string::npos) << full.err;
  EXPECT_FALSE(fs::exists(root_ / "full" / "runs.csv"));
  const Result resumed = sh(run("full"));
  ASSERT_EQ(resumed.status, 0) << resumed.err;
  EXPECT_EQ(runs_without_time(root_ / "full"), runs_without_time(root_ / "whole"));
}

TEST_F(ResultsDirectory, AJournalWithCrlfLinesResumes) {
  ASSERT_EQ(sh(run("whole")).status, 0);
  ASSERT_EQ(sh(run("crlf", "--max-runs 3")).status, 3);
  const fs::path journal = root_ / "crlf" / "runs.journal.csv";
  std::string crlf;
  for (char c : read(journal)) crlf += c == '\n' ? std::string("\r\n") : std::string(1, c);
  write(journal, crlf);
  const Result r = sh(run("crlf"));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("5 runs in"), std::string::npos) << r.err;
  EXPECT_EQ(runs_without_time(root_ / "crlf"), runs_without_time(root_ / "whole"));
}

TEST_F(ResultsDirectory, AJournalStartsWithTheHeaderAndAResumeAppendsWithoutASecondOne) {
  ASSERT_EQ(sh(run("whole")).status, 0);
  ASSERT_EQ(sh(run("headed", "--max-runs 3")).status, 3);
  const fs::path journal = root_ / "headed" / "runs.journal.csv";
  const std::string header = rrtbench::cli::runs_csv_header();
  const std::string first = read(journal);
  ASSERT_EQ(first.substr(0, header.size()), header);
  ASSERT_EQ(sh(run("headed", "--max-runs 2")).status, 3);
  const std::string second = read(journal);
  EXPECT_EQ(second.substr(0, first.size()), first);  // appended to
  EXPECT_EQ(std::count(second.begin(), second.end(), '\n'), 6);
  EXPECT_EQ(second.find(header, 1), std::string::npos) << second;
  const Result r = sh(run("headed"));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("3 runs in"), std::string::npos) << r.err;  // the 5 journalled kept
  EXPECT_EQ(runs_without_time(root_ / "headed"), runs_without_time(root_ / "whole"));
}

// An older rrtbench's journal: no header, today's columns or version 2's (no variant, no
// planner, no first_solution_iteration, first_path_m, best_cost).
TEST_F(ResultsDirectory, AJournalWithoutAHeaderOfAnOlderRrtbenchResumes) {
  ASSERT_EQ(sh(run("whole")).status, 0);
  const std::string header = rrtbench::cli::runs_csv_header();
  ASSERT_EQ(sh(run("today", "--max-runs 3")).status, 3);
  const fs::path today = root_ / "today" / "runs.journal.csv";
  write(today, read(today).substr(header.size()));
  const Result t = sh(run("today"));
  ASSERT_EQ(t.status, 0) << t.err;
  EXPECT_NE(t.err.find("5 runs in"), std::string::npos) << t.err;
  EXPECT_EQ(runs_without_time(root_ / "today"), runs_without_time(root_ / "whole"));

  ASSERT_EQ(sh(run("v2", "--max-runs 3")).status, 3);
  const fs::path journal = root_ / "v2" / "runs.journal.csv";
  std::string v2;
  for (const std::string& line : [&] {
         std::vector<std::string> lines;
         std::ifstream in(journal);
         for (std::string l; std::getline(in, l);) lines.push_back(l);
         return std::vector<std::string>(lines.begin() + 1, lines.end());
       }()) {
    std::vector<std::string> f = rrtbench::cli::split_csv_line(line, "journal");
    ASSERT_EQ(f.size(), 25u);
    f.erase(f.begin() + 21, f.begin() + 24);  // first_solution_iteration, first_path_m, best_cost
    f.erase(f.begin() + 1, f.begin() + 3);    // variant, planner
    v2 += rrtbench::cli::csv_line(f);
  }
  write(journal, v2);
  // Interrupted again: the journal is today's from then on, header first, and appended to.
  ASSERT_EQ(sh(run("v2", "--max-runs 1")).status, 3);
  const std::string rewritten = read(journal);
  EXPECT_EQ(rewritten.substr(0, header.size()), header);
  EXPECT_EQ(std::count(rewritten.begin(), rewritten.end(), '\n'), 5);
  EXPECT_EQ(rewritten.find(header, 1), std::string::npos) << rewritten;
  const Result r = sh(run("v2"));
  ASSERT_EQ(r.status, 0) << r.err;
  // The 3 runs of the old journal lack the metrics version 2 had not; the rest are as in "whole".
  const auto rows = rrtbench::cli::read_runs_csv((root_ / "v2" / "runs.csv").string());
  const auto whole = rrtbench::cli::read_runs_csv((root_ / "whole" / "runs.csv").string());
  ASSERT_EQ(rows.size(), whole.size());
  int unrecorded = 0;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    EXPECT_EQ(rows[i].key, whole[i].key);
    EXPECT_EQ(rows[i].metric("tree_vertices"), whole[i].metric("tree_vertices"));
    if (std::isnan(rows[i].metric("best_cost"))) {
      ++unrecorded;
      EXPECT_TRUE(std::isnan(rows[i].metric("first_path_m")));
    } else {
      EXPECT_EQ(rows[i].metric("best_cost"), whole[i].metric("best_cost"));
    }
  }
  EXPECT_EQ(unrecorded, 3);
  // The tables leave a metric empty for a cell with runs that did not record it.
  EXPECT_NE(read(root_ / "v2" / "table.csv"), read(root_ / "whole" / "table.csv"));
}

TEST_F(ResultsDirectory, AJournalWithoutAHeaderOfNoVersionsColumnsIsRefused) {
  ASSERT_EQ(sh(run("odd", "--max-runs 1")).status, 3);
  const fs::path journal = root_ / "odd" / "runs.journal.csv";
  write(journal, "task1,base,rrt,uniform,0,0,1,2\n");
  const Result r = sh(run("odd"));
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find(journal.string() + ": line 1: expected 25 columns (or a runs.csv header), found 8"), std::string::npos)
      << r.err;
}

TEST_F(ResultsDirectory, ADamagedJournalNamesItsLineAndHowToRecover) {
  ASSERT_EQ(sh(run("bad", "--max-runs 3")).status, 3);
  const fs::path journal = root_ / "bad" / "runs.journal.csv";
  std::string text = read(journal);
  const std::size_t second = text.find('\n') + 1;
  text.replace(second, text.find(',', second) - second, "task9");  // a run of no plan
  write(journal, text);
  const Result r = sh(run("bad"));
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find(journal.string() + ": line 2: run task9 "), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("usage:"), std::string::npos) << "a damaged journal is no usage error: " << r.err;
  EXPECT_NE(r.err.find("remove " + journal.string()), std::string::npos) << r.err;
  write(journal, "task1,base,rrt,uniform,0\n");  // a line cut short, then completed by hand
  const Result cut = sh(run("bad"));
  EXPECT_EQ(cut.status, 2);
  EXPECT_NE(cut.err.find(journal.string() + ": line 1: expected "), std::string::npos) << cut.err;
  EXPECT_NE(cut.err.find("remove " + journal.string()), std::string::npos) << cut.err;
}

TEST_F(ResultsDirectory, AJournalOrRunConfigThatIsADirectoryIsSaidToBeOne) {
  ASSERT_EQ(sh(run("d", "--max-runs 1")).status, 3);
  fs::remove(root_ / "d" / "runs.journal.csv");
  fs::create_directory(root_ / "d" / "runs.journal.csv");
  const Result j = sh(run("d"));
  EXPECT_EQ(j.status, 2);
  EXPECT_NE(j.err.find("runs.journal.csv: is a directory"), std::string::npos) << j.err;
  EXPECT_EQ(j.err.find("underflow"), std::string::npos) << j.err;
  fs::create_directories(root_ / "c" / "run_config.json");
  const Result c = sh(run("c"));
  EXPECT_EQ(c.status, 2);
  EXPECT_NE(c.err.find("run_config.json: is a directory"), std::string::npos) << c.err;
  EXPECT_EQ(c.err.find("underflow"), std::string::npos) << c.err;
}

TEST_F(ResultsDirectory, ASecondProcessOnTheDirectoryFailsNamingTheHolder) {
  const fs::path dir = root_ / "locked";
  fs::create_directories(dir);
  // pid@hostname: on a cluster the holder may be on another node, where its pid alone means nothing.
  char host[256] = {};
  ASSERT_EQ(::gethostname(host, sizeof host - 1), 0);
  const std::string pid = "pid " + std::to_string(::getpid()) + "@" + host;
  {
    const rrtbench::cli::DirLock held(dir.string());
    const Result r = sh(run("locked"));
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find(dir.string() + " is in use by another rrtbench (" + pid), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(dir / "run_config.json"));
    const Result c = sh(kExe + " collect --scenario " + (root_ / "scenario.json").string() + " --out " +
                        (dir / "d.json").string());
    EXPECT_EQ(c.status, 2);
    EXPECT_NE(c.err.find(pid), std::string::npos) << c.err;
    EXPECT_FALSE(fs::exists(dir / "d.json"));
    // Into DIR/distributions/, where reproduce --out DIR keeps its distributions: DIR's lock.
    fs::create_directories(dir / "distributions");
    const Result d = sh(kExe + " collect --scenario " + (root_ / "scenario.json").string() + " --jobs 1 --out " +
                        (dir / "distributions" / "task1.json").string());
    EXPECT_EQ(d.status, 2);
    EXPECT_NE(d.err.find(dir.string() + " is in use by another rrtbench (" + pid), std::string::npos) << d.err;
    EXPECT_FALSE(fs::exists(dir / "distributions" / "task1.json"));
  }
  // Released when its holder ends, even by kill -9: killed once the lock file holds its pid (so
  // after it took the lock), in the middle of its 200 runs.
  const Result after = sh(run("locked"));
  EXPECT_EQ(after.status, 0) << after.err;
  const fs::path killed = root_ / "killed";
  const Result started = sh(run("killed", "--trials 100") + " >/dev/null 2>&1 & echo $!");
  const pid_t holder = static_cast<pid_t>(std::stol(started.out));
  const std::string mine = std::to_string(holder) + "@";
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (read(killed / rrtbench::cli::kLockFileName).rfind(mine, 0) != 0 && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  ASSERT_EQ(read(killed / rrtbench::cli::kLockFileName).rfind(mine, 0), 0u) << "the lock was not taken in 60 s";
  ASSERT_EQ(::kill(holder, SIGKILL), 0);
  while (fs::exists("/proc/" + std::to_string(holder)) && read("/proc/" + std::to_string(holder) + "/stat").find(") Z ") == std::string::npos &&
         std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  const Result rerun = sh(run("killed", "--trials 100 --max-runs 0"));
  EXPECT_EQ(rerun.status, 3) << rerun.err;
  EXPECT_NE(rerun.err.find("stopped after --max-runs 0"), std::string::npos) << rerun.err;
  EXPECT_FALSE(fs::exists(killed / "runs.csv")) << "killed before its end";
}

// Lustre without flock says ENOSYS, some NFS ENOLCK, other filesystems EOPNOTSUPP: there the run
// goes on without the lock, saying so. Any other failure to lock stays an error. The errors are
// injected by strace (skipped without it).
TEST_F(ResultsDirectory, AFilesystemWithoutLocksIsAWarningNotAnError) {
  if (sh("strace -qq -o /dev/null -e trace=flock -e inject=flock:error=ENOSYS true").status != 0)
    GTEST_SKIP() << "no strace that can inject errors";
  // LeakSanitizer cannot run under ptrace: in the sanitizer build the traced run skips it.
  auto with_flock_error = [&](const char* error, const std::string& dir) {
    return sh(std::string("ASAN_OPTIONS=\"${ASAN_OPTIONS:+$ASAN_OPTIONS:}detect_leaks=0\" strace -f -qq -o /dev/null "
                          "-e trace=flock -e inject=flock:error=") + error + " " + run(dir));
  };
  for (const auto& [name, code] : {std::pair{"ENOSYS", ENOSYS}, std::pair{"ENOLCK", ENOLCK}, std::pair{"EOPNOTSUPP", EOPNOTSUPP}}) {
    const Result r = with_flock_error(name, name);
    EXPECT_EQ(r.status, 0) << name << ": " << r.err;
    EXPECT_NE(r.err.find((root_ / name).string() + ": the filesystem does not support locks (" + std::strerror(code) +
                         "); another rrtbench writing this directory would not be stopped"),
              std::string::npos)
        << name << ": " << r.err;
    EXPECT_TRUE(fs::exists(root_ / name / "runs.csv")) << name;
  }
  const Result io = with_flock_error("EIO", "eio");
  EXPECT_EQ(io.status, 2) << io.err;
  EXPECT_NE(io.err.find("cannot lock: " + std::string(std::strerror(EIO))), std::string::npos) << io.err;
  EXPECT_FALSE(fs::exists(root_ / "eio" / "run_config.json"));
}

TEST_F(ResultsDirectory, TableOutIsLockedToo) {
  ASSERT_EQ(sh(run("whole")).status, 0);
  const fs::path out = root_ / "merged";
  fs::create_directories(out);
  const rrtbench::cli::DirLock held(out.string());
  const Result t = sh(kExe + " table " + (root_ / "whole").string() + " --out " + out.string());
  EXPECT_EQ(t.status, 2);
  EXPECT_NE(t.err.find("pid " + std::to_string(::getpid())), std::string::npos) << t.err;
  EXPECT_FALSE(fs::exists(out / "runs.csv"));
}

// The checks on --out are made under its lock: a reproduce that holds the directory (and has
// written its run_config.json) is reported as the holder, not raced. A directory table created
// is removed again when it fails.
TEST_F(ResultsDirectory, TableLocksOutBeforeItsChecksAndRemovesTheDirectoryItCreatedOnFailure) {
  ASSERT_EQ(sh(run("whole")).status, 0);
  const fs::path out = root_ / "busy";
  fs::create_directories(out);
  write(out / "run_config.json", "{}");
  {
    const rrtbench::cli::DirLock held(out.string());
    const Result t = sh(kExe + " table " + (root_ / "whole").string() + " --out " + out.string());
    EXPECT_EQ(t.status, 2);
    EXPECT_NE(t.err.find(out.string() + " is in use by another rrtbench"), std::string::npos) << t.err;
  }
  const fs::path fresh = root_ / "fresh";
  const Result f = sh(kExe + " table " + (root_ / "nope").string() + " --out " + fresh.string());
  EXPECT_EQ(f.status, 2);
  EXPECT_FALSE(fs::exists(fresh)) << f.err;
  fs::create_directories(root_ / "kept");
  const Result k = sh(kExe + " table " + (root_ / "nope").string() + " --out " + (root_ / "kept").string());
  EXPECT_EQ(k.status, 2);
  EXPECT_TRUE(fs::is_directory(root_ / "kept")) << "not created by table: left";
}

// A merge into the directory of an earlier merge replaces all of its outputs (stale figures and
// distributions too), runs.csv last: a merge that fails midway leaves no runs.csv, so nothing
// takes the directory as a finished result. Outputs with no runs.csv may be anyone's: refused.
TEST_F(ResultsDirectory, TableReplacesAnEarlierMergeWholeAndWritesRunsCsvLast) {
  ASSERT_EQ(sh(run("whole")).status, 0);
  fs::create_directories(root_ / "whole" / "distributions");
  fs::copy_file(kSource + "/results/distributions/task1.json", root_ / "whole" / "distributions" / "task1.json");
  const std::string table = kExe + " table " + (root_ / "whole").string() + " --out ";
  const fs::path merged = root_ / "merged";
  ASSERT_EQ(sh(table + merged.string()).status, 0);
  fs::create_directories(merged / "figures");
  write(merged / "figures" / "metrics_task1.png", "png");
  write(merged / "distributions" / "task9.json", "{}");
  const Result again = sh(table + merged.string());
  ASSERT_EQ(again.status, 0) << again.err;
  EXPECT_FALSE(fs::exists(merged / "figures"));
  EXPECT_FALSE(fs::exists(merged / "distributions" / "task9.json"));
  EXPECT_TRUE(fs::exists(merged / "distributions" / "task1.json"));
  EXPECT_EQ(read(merged / "runs.csv"), read(root_ / "whole" / "runs.csv"));

  const fs::path broken = root_ / "broken";
  fs::create_directories(broken);
  write(broken / "distributions", "a file where the directory goes");
  const Result b = sh(table + broken.string());
  EXPECT_EQ(b.status, 2);
  EXPECT_FALSE(fs::exists(broken / "runs.csv")) << "runs.csv of a merge that failed";

  const fs::path draft = root_ / "draft";
  fs::create_directories(draft / "figures");
  write(draft / "figures" / "fig1.png", "png");
  const Result d = sh(table + draft.string());
  EXPECT_EQ(d.status, 2);
  EXPECT_NE(d.err.find(draft.string() + " holds figures but no runs.csv"), std::string::npos) << d.err;
  EXPECT_TRUE(fs::exists(draft / "figures" / "fig1.png"));
}

TEST_F(ResultsDirectory, ANewConfigurationLeavesNoOldOutputsBesideIt) {
  ASSERT_EQ(sh(run("d")).status, 0);
  fs::create_directories(root_ / "d" / "figures");
  write(root_ / "d" / "figures" / "metrics_task1.png", "png");
  write(root_ / "d" / "REPORT.md", "# old\n");
  // What atomic writes killed midway leave (runner/atomic_file.h), and a file that is no output.
  fs::create_directories(root_ / "d" / "distributions");
  write(root_ / "d" / "table.csv.tmp.4242", "task");
  write(root_ / "d" / "distributions" / "task1.json.tmp.4242", "{");
  write(root_ / "d" / "notes.txt", "mine\n");
  // Another seed, stopped as soon as its run_config.json is written (as a kill would).
  const Result b = sh(run("d", "--seed 2 --max-runs 0"));
  ASSERT_EQ(b.status, 3) << b.err;
  EXPECT_NE(read(root_ / "d" / "run_config.json").find("\"base_seed\": 2"), std::string::npos);
  for (const char* f : {"runs.csv", "table.csv", "comparison.csv", "claims.csv", "collection.csv", "manifest.json",
                        "metrics.json", "REPORT.md", "figures"})
    EXPECT_FALSE(fs::exists(root_ / "d" / f)) << f << " of seed 1 beside seed 2's run_config.json";
  EXPECT_FALSE(fs::exists(root_ / "d" / "table.csv.tmp.4242"));
  EXPECT_FALSE(fs::exists(root_ / "d" / "distributions" / "task1.json.tmp.4242"));
  EXPECT_EQ(read(root_ / "d" / "notes.txt"), "mine\n");
  const Result t = sh(kExe + " table " + (root_ / "d").string() + " --out " + (root_ / "t").string());
  EXPECT_EQ(t.status, 2);
  EXPECT_NE(t.err.find("unfinished run"), std::string::npos) << t.err;
  EXPECT_FALSE(fs::exists(root_ / "t" / "runs.csv"));
}

// Outputs without a run_config.json are no reproduce run's to replace: a paper's files, a draft
// with its figures, a `table` merge. Refused, naming them; nothing removed.
TEST_F(ResultsDirectory, OutputsWithoutARunConfigAreRefusedNotRemoved) {
  const fs::path draft = root_ / "draft";
  fs::create_directories(draft / "figures");
  fs::create_directories(draft / "distributions");
  write(draft / "claims.csv", "id\n");
  write(draft / "figures" / "fig1.png", "png");
  write(draft / "distributions" / "task1.json", "{}");
  const Result r = sh(run("draft"));
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find(draft.string() + " holds claims.csv, figures, distributions/task1.json but no run_config.json"),
            std::string::npos) << r.err;
  EXPECT_NE(r.err.find("not a reproduce directory; use another --out or remove them"), std::string::npos) << r.err;
  EXPECT_EQ(read(draft / "claims.csv"), "id\n");
  EXPECT_TRUE(fs::exists(draft / "figures" / "fig1.png"));
  EXPECT_TRUE(fs::exists(draft / "distributions" / "task1.json"));
  EXPECT_FALSE(fs::exists(draft / "run_config.json"));

  ASSERT_EQ(sh(run("whole")).status, 0);
  const fs::path merged = root_ / "merged";
  const Result t = sh(kExe + " table " + (root_ / "whole").string() + " --out " + merged.string());
  ASSERT_EQ(t.status, 0) << t.err;
  const std::string runs = read(merged / "runs.csv");
  const Result m = sh(run("merged", "--seed 2"));
  EXPECT_EQ(m.status, 2);
  EXPECT_NE(m.err.find("not a reproduce directory"), std::string::npos) << m.err;
  EXPECT_EQ(read(merged / "runs.csv"), runs);

  // Files that are no outputs are no obstacle.
  fs::create_directories(root_ / "mine");
  write(root_ / "mine" / "notes.txt", "mine\n");
  const Result n = sh(run("mine"));
  EXPECT_EQ(n.status, 0) << n.err;
  EXPECT_EQ(read(root_ / "mine" / "notes.txt"), "mine\n");
}

// The tables written over the paper's own files would replace its claims.csv with ours and
// remove its transfer_claims.csv. A copy of the paper's directory, named another way for --out.
TEST_F(ResultsDirectory, OutEqualToPaperIsRefused) {
  ASSERT_EQ(sh(run("whole")).status, 0);
  const fs::path paper = root_ / "paper";
  fs::copy(kSource + "/results/paper", paper);
  const std::string claims = read(paper / "claims.csv"), transfer = read(paper / "transfer_claims.csv");
  const std::string same = (root_ / "." / "paper").string() + "/";
  const Result t = sh(kExe + " table " + (root_ / "whole").string() + " --paper " + paper.string() + " --out " + same);
  EXPECT_EQ(t.status, 2);
  EXPECT_NE(t.err.find("--out " + same + " is the --paper directory"), std::string::npos) << t.err;
  const Result r = sh(kExe + " reproduce --plan " + (root_ / "plan.json").string() + " --paper " + paper.string() +
                      " --out " + same);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--out " + same + " is the --paper directory"), std::string::npos) << r.err;
  EXPECT_TRUE(read(paper / "claims.csv") == claims);
  EXPECT_TRUE(read(paper / "transfer_claims.csv") == transfer);
  EXPECT_FALSE(fs::exists(paper / "runs.csv"));
}

TEST_F(ResultsDirectory, AScenarioEditedBetweenAKillAndTheResumeIsNamedWithAFixThatWorks) {
  ASSERT_EQ(sh(run("d", "--max-runs 2")).status, 3);
  const fs::path scenario = root_ / "scenario.json";
  std::string text = read(scenario);
  text.replace(text.find("\"max_iterations\": 10000"), 23, "\"max_iterations\": 9000");
  write(scenario, text);
  const Result r = sh(run("d"));
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("begun before " + scenario.string() + " changed"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("usage:"), std::string::npos) << "an unfinished run is no usage error: " << r.err;
  EXPECT_NE(r.err.find("restore " + scenario.string()), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("remove " + (root_ / "d" / "runs.journal.csv").string()), std::string::npos) << r.err;
  // Another seed is another configuration: the field is named.
  const Result s = sh(run("d", "--seed 3"));
  EXPECT_EQ(s.status, 2);
  EXPECT_NE(s.err.find("base_seed (1 vs 3)"), std::string::npos) << s.err;
}

TEST_F(ResultsDirectory, AnEmptyPathIsAUsageErrorNamingTheOptionAndWritesNothing) {
  const fs::path cwd = root_ / "cwd";
  fs::create_directories(cwd);
  struct Case {
    std::string args, option;
  };
  const std::string scenario = (root_ / "scenario.json").string();
  for (const Case& c : {Case{"reproduce --plan " + (root_ / "plan.json").string() + " --out ''", "--out"},
                        Case{"reproduce --plan '' --out " + (root_ / "o").string(), "--plan"},
                        Case{"table " + root_.string() + " --out ''", "--out"},
                        Case{"table " + root_.string() + " --out " + (root_ / "o").string() + " --paper ''", "--paper"},
                        Case{"collect --scenario " + scenario + " --out ''", "--out"},
                        Case{"batch --scenario " + scenario + " --sampler uniform --trials 1 --queries 1 --out ''", "--out"},
                        Case{"plan --scenario '' --sampler uniform", "--scenario"}}) {
    const Result r = sh("cd " + cwd.string() + " && " + kExe + " " + c.args);
    EXPECT_EQ(r.status, 2) << c.args;
    EXPECT_NE(r.err.find("option " + c.option + " needs a non-empty value"), std::string::npos) << c.args << ": " << r.err;
    EXPECT_EQ(r.err.find("Invalid argument"), std::string::npos) << c.args << ": " << r.err;
    EXPECT_TRUE(fs::is_empty(cwd)) << c.args;
    EXPECT_FALSE(fs::exists(root_ / "o")) << c.args;
  }
}

}  // namespace
