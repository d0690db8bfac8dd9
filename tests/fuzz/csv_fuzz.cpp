// libFuzzer target: the CSV readers. Each line of the input through split_csv_line and
// parse_csv_line (a runs.csv / journal line); the whole input, written to a file in this process's
// temporary directory, through read_csv, read_runs_csv and read_journal (which repairs a cut-off
// last line by rename: a second read must then find the same rows and nothing left to repair).
#include <vector>

#include "runner/csv.h"
#include "runner/journal.h"
#include "runner/runs_csv.h"
#include "tests/fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace rrtbench;
  const std::string text = fuzz::input_text(data, size);
  for (std::size_t begin = 0; begin <= text.size();) {
    std::size_t end = text.find('\n', begin);
    if (end == std::string::npos) end = text.size();
    const std::string line = text.substr(begin, end - begin);
    fuzz::expect_input_errors_only([&] { (void)cli::split_csv_line(line, "fuzz line"); });
    fuzz::expect_input_errors_only([&] {
      const cli::RunResult row = cli::parse_csv_line(line, "fuzz line");
      (void)cli::to_csv_line(row);  // a row read back must be writable again
    });
    begin = end + 1;
  }
  const std::string path = fuzz::temp_dir().write("input.csv", text);
  fuzz::expect_input_errors_only([&] {
    const cli::CsvFile f = cli::read_csv(path);
    for (std::size_t r = 0; r < f.rows.size(); ++r) (void)f.where(r);
  });
  fuzz::expect_input_errors_only([&] { (void)cli::read_runs_csv(path); });
  const std::string journal = fuzz::temp_dir().write("runs.journal.csv", text);
  fuzz::expect_input_errors_only([&] {
    const std::vector<cli::RunResult> rows = cli::read_journal(journal);
    const std::vector<cli::RunResult> again = cli::read_journal(journal);
    if (again.size() != rows.size()) __builtin_trap();
    for (std::size_t i = 0; i < rows.size(); ++i)
      if (cli::to_csv_line(again[i]) != cli::to_csv_line(rows[i])) __builtin_trap();
  });
  return 0;
}
