#pragma once
// The outputs of a results directory: what `reproduce` and `table` write there (runs.csv, the
// tables of runner/tables.h, manifest.json, metrics.json, distributions/*.json, the plan variants'
// distributions/VARIANT/ and scenarios variants/VARIANT/) and what
// `make figures` and `scripts/sensitivity.py` add (figures/, REPORT.md, sensitivity.csv, fit.csv,
// SENSITIVITY.md), with the temporaries an atomic write of one of them
// killed midway left (runner/atomic_file.h). Not outputs: run_config.json, the journal and the
// lock file, which say what the directory is a run of and who writes it.
#include <filesystem>
#include <string>
#include <vector>

namespace rrtbench::cli {

/// DIR's outputs that exist, runs.csv first.
std::vector<std::filesystem::path> run_outputs(const std::string& dir);

/// `outputs` (of run_outputs(dir)) for a message, by their paths in DIR: the first ten, then
/// "and K more".
std::string output_names(const std::string& dir, const std::vector<std::filesystem::path>& outputs);

/// Removes DIR's outputs, runs.csv first: from that moment no command takes the directory as a
/// finished result, so a kill partway leaves an incomplete set that `table` refuses and a rerun
/// does not reuse, never a mix. Returns whether there was anything to remove.
bool remove_run_outputs(const std::string& dir);

}  // namespace rrtbench::cli
