// collection.csv: Table 1 beside ours (runner/tables.h).
#include <charconv>
#include <cmath>
#include <cstdio>
#include <map>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "core/json_reader.h"
#include "core/text_file.h"
#include "runner/csv.h"
#include "runner/paper_files.h"
#include "runner/tables.h"

namespace rrtbench::cli {
namespace {

std::string fixed4(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4f", v);
  return buf;
}

// The member of a distribution file at `pointer` ("/collection/tests"), of the type `is` checks,
// or what is missing in words (nlohmann's at() says "[json.exception.out_of_range.403]").
const nlohmann::json& member(const nlohmann::json& d, const std::string& pointer,
                             bool (nlohmann::json::*is)() const noexcept, const char* expected) {
  const nlohmann::json::json_pointer p(pointer);
  if (!d.contains(p)) throw std::runtime_error(pointer + ": missing (every distribution rrtbench collect writes has it)");
  if (!(d.at(p).*is)()) throw std::runtime_error(pointer + ": expected " + expected);
  return d.at(p);
}

long long integer_at(const nlohmann::json& d, const std::string& pointer) {
  return member(d, pointer, &nlohmann::json::is_number_integer, "an integer").get<long long>();
}

double number_at(const nlohmann::json& d, const std::string& pointer) {
  return member(d, pointer, &nlohmann::json::is_number, "a number").get<double>();
}

}  // namespace

std::string collection_csv(const std::string& table1_path, const std::vector<std::string>& files) {
  // The layout of scripts/collection_table.py, value for value (its csv module ends lines with
  // CRLF; these end with LF).
  const CsvFile t1 = read_csv(table1_path);
  const int c_task = t1.column("task"), c_rate = t1.column("success_rate"), c_m = t1.column("m");
  std::map<int, std::pair<std::string, std::string>> paper;  // task -> (success_rate, m) as printed
  for (std::size_t i = 0; i < t1.rows.size(); ++i) {
    const int task = parse_csv_task(t1.rows[i][c_task], t1.where(i));
    parse_csv_number(t1.rows[i][c_rate], t1.where(i), "success_rate");
    paper[task] = {t1.rows[i][c_rate], t1.rows[i][c_m]};
  }
  struct Row {
    std::string task, file;
    std::vector<std::string> fields;
  };
  std::vector<Row> rows;
  for (const std::string& path : files) {
    std::vector<std::string> f;
    std::string name;
    const nlohmann::json d = parse_json_or_throw(read_text_file_or_throw(path), path);
    try {
      if (!d.is_object()) throw std::runtime_error("not a JSON object");
      name = member(d, "/scenario", &nlohmann::json::is_string, "a string").get<std::string>();
      if (member(d, "/collection/success_wilson95", &nlohmann::json::is_array, "[low, high]").size() != 2)
        throw std::runtime_error("/collection/success_wilson95: expected [low, high]");
      const std::vector<double> wilson = {number_at(d, "/collection/success_wilson95/0"),
                                          number_at(d, "/collection/success_wilson95/1")};
      // "taskN" is paper task N; another scenario gets a row without the paper's figures.
      const int number = paper_task_number(name);
      const bool digits = number > 0;
      const auto p = digits ? paper.find(number) : paper.end();
      std::string paper_rate, paper_in_ci, paper_m;
      if (p != paper.end()) {
        const double rate = parse_csv_number(p->second.first, table1_path, "success_rate");
        paper_rate = p->second.first;
        paper_in_ci = wilson[0] <= rate && rate <= wilson[1] ? "true" : "false";
        paper_m = p->second.second;
      }
      f = {digits ? std::to_string(number) : name,
           std::to_string(integer_at(d, "/collection/construction_queries")),
           std::to_string(integer_at(d, "/collection/tests")),
           std::to_string(integer_at(d, "/collection/successes")),
           std::to_string(integer_at(d, "/collection/runs")),
           fixed4(number_at(d, "/collection/success_rate")),
           fixed4(wilson[0]),
           fixed4(wilson[1]),
           paper_rate,
           paper_in_ci,
           std::to_string(integer_at(d, "/m")),
           paper_m};
    } catch (const nlohmann::json::exception& e) {
      throw std::runtime_error(path + ": not a distribution file: " + e.what());
    } catch (const std::runtime_error& e) {
      throw std::runtime_error(path + ": " + e.what());
    }
    for (const Row& r : rows)
      if (r.task == name)
        throw std::runtime_error("two distribution files for " + name + ": " + r.file + " and " + path);
    rows.push_back({name, path, std::move(f)});
  }
  std::stable_sort(rows.begin(), rows.end(), [](const Row& a, const Row& b) { return task_less(a.task, b.task); });
  std::string out = csv_line({"task", "construction_queries", "tests", "successes", "runs", "success_rate",
                              "success_ci95_low", "success_ci95_high", "paper_success_rate", "paper_in_ci",
                              "m", "paper_m"});
  for (const Row& r : rows) out += csv_line(r.fields);
  return out;
}

}  // namespace rrtbench::cli
