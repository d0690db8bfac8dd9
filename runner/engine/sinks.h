#pragma once
// The sinks the commands use (runner/engine/sink.h). Each writes its file whole (a temporary
// renamed over it) in finish(), except the journal, which appends as runs finish.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "runner/engine/sink.h"
#include "runner/journal.h"
#include "runner/ompl_log.h"
#include "runner/progress.h"

namespace rrtbench::cli {

/// Appends every finished run to the resume journal.
class JournalSink : public RunSink {
 public:
  explicit JournalSink(Journal& journal) : journal_(journal) {}
  void on_run(const RunResult& result, const RunView&) override { journal_.append(result); }

 private:
  Journal& journal_;
};

/// Ticks the progress line once per finished run.
class ProgressSink : public RunSink {
 public:
  explicit ProgressSink(Progress& progress) : progress_(progress) {}
  void on_run(const RunResult&, const RunView&) override { progress_.tick(); }

 private:
  Progress& progress_;
};

/// runs.csv (runner/runs_csv.h), rows in run order.
class RunsCsvSink : public RunSink {
 public:
  explicit RunsCsvSink(std::filesystem::path file) : file_(std::move(file)) {}
  void finish(const std::vector<RunResult>& results) override;

 private:
  std::filesystem::path file_;
};

/// One JSON record (result_to_json) per line, in run order: `batch --out`.
class JsonLinesSink : public RunSink {
 public:
  JsonLinesSink(std::string file, const StateSpace& space) : file_(std::move(file)), space_(space) {}
  void finish(const std::vector<RunResult>& results) override;

 private:
  std::string file_;
  const StateSpace& space_;
};

/// A run's tree (`plan --tree-out`) and its edges' motion (`--edges-out`), each when given.
/// For one run: a later run's files would replace the earlier's.
class TreeFilesSink : public RunSink {
 public:
  TreeFilesSink(std::optional<std::string> tree_file, std::optional<std::string> edges_file)
      : tree_file_(std::move(tree_file)), edges_file_(std::move(edges_file)) {}
  void on_run(const RunResult& result, const RunView& run) override;

 private:
  std::optional<std::string> tree_file_, edges_file_;
};

/// The runs as OMPL benchmark logs in DIR (runner/ompl_log.h).
class OmplLogSink : public RunSink {
 public:
  OmplLogSink(OmplLogHeader header, std::filesystem::path dir) : header_(std::move(header)), dir_(std::move(dir)) {}
  void finish(const std::vector<RunResult>& results) override;

 private:
  OmplLogHeader header_;
  std::filesystem::path dir_;
};

}  // namespace rrtbench::cli
