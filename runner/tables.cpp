#include "runner/tables.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <set>
#include <stdexcept>

#include "runner/atomic_file.h"

namespace rrtbench::cli {
namespace {

int rank_in(const std::vector<std::string>& order, const std::string& s) {
  return static_cast<int>(std::find(order.begin(), order.end(), s) - order.begin());
}

// Every run of a (task, variant, query) must start from the same state, or queries cannot be paired.
void check_query_starts(const std::vector<RunResult>& rows) {
  std::map<std::tuple<std::string, std::string, int>, const RunResult*> first;
  for (const RunResult& r : rows) {
    const auto [it, inserted] = first.emplace(std::tuple{r.key.task, r.key.variant, r.key.query}, &r);
    if (inserted) continue;
    const RunResult& f = *it->second;
    bool same = f.dim == r.dim;
    for (int i = 0; same && i < r.dim; ++i) same = f.start[i] == r.start[i];
    if (!same)
      throw std::runtime_error(f.key.text() + " and " + r.key.text() +
                               " start from different states, so their queries cannot be paired");
  }
}

}  // namespace

std::string table_number(double v) {
  if (std::isnan(v)) return "";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

bool task_less(const std::string& a, const std::string& b) {
  auto split = [](const std::string& s) {
    std::size_t i = s.size();
    while (i > 0 && std::isdigit(static_cast<unsigned char>(s[i - 1]))) --i;
    std::string digits = s.substr(i);
    digits.erase(0, std::min(digits.find_first_not_of('0'), digits.size()));
    return std::pair{s.substr(0, i), digits};
  };
  const auto [pa, na] = split(a);
  const auto [pb, nb] = split(b);
  if (pa != pb) return pa < pb;
  if (na.size() != nb.size()) return na.size() < nb.size();
  if (na != nb) return na < nb;
  return a < b;
}

bool cell_less(const RunKey& a, const RunKey& b) {
  if (a.task != b.task) return task_less(a.task, b.task);
  const std::vector<std::string> base{std::string(kBaseVariant)}, rrt{std::string(kDefaultPlanner)};
  if (a.variant != b.variant) {
    const int ra = rank_in(base, a.variant), rb = rank_in(base, b.variant);
    return ra != rb ? ra < rb : a.variant < b.variant;
  }
  if (a.planner != b.planner) {
    const int ra = rank_in(rrt, a.planner), rb = rank_in(rrt, b.planner);
    return ra != rb ? ra < rb : a.planner < b.planner;
  }
  const int ra = rank_in(kPaperSamplerOrder, a.sampler), rb = rank_in(kPaperSamplerOrder, b.sampler);
  if (ra != rb) return ra < rb;
  return a.sampler < b.sampler;
}

void check_paper_files(const std::string& paper_dir) {
  (void)read_paper_tables(paper_dir);
  (void)read_claims(paper_dir + "/claims.csv");
  const std::string transfer_file = paper_dir + "/transfer_claims.csv";
  if (std::filesystem::exists(transfer_file)) (void)read_claims(transfer_file);
  const std::string sampler_file = paper_dir + "/sampler_claims.csv";
  if (std::filesystem::exists(sampler_file)) (void)read_claims(sampler_file);
  (void)collection_csv(paper_dir + "/table1.csv", {});
}

void check_out_is_not_paper(const std::string& out_dir, const std::string& paper_dir) {
  std::error_code ignored;  // a directory that does not exist yet is not the paper's
  if (std::filesystem::equivalent(out_dir, paper_dir, ignored))
    throw std::runtime_error("--out " + out_dir + " is the --paper directory (" + paper_dir +
                             "): the tables would replace the paper's claims.csv; use another --out");
}

void write_tables(const std::vector<RunResult>& rows, const std::string& paper_dir,
                  const std::vector<std::string>& distribution_files, const std::string& out_dir) {
  check_query_starts(rows);
  const std::vector<PaperCell> paper = read_paper_tables(paper_dir);
  const std::vector<Claim> claims = read_claims(paper_dir + "/claims.csv");
  std::set<std::string> planners;
  for (const RunResult& r : rows) planners.insert(r.key.planner);
  const std::string transfer_file = paper_dir + "/transfer_claims.csv";
  const bool transfer = planners.size() > 1 && std::filesystem::exists(transfer_file);
  const std::string table = table_csv(rows);
  const std::string comparison = comparison_csv(paper, rows);
  const std::string claim_table = claims_csv(claims, paper, rows);
  const std::string transfer_table = transfer ? claims_csv(read_claims(transfer_file), paper, rows) : "";
  // The claims about samplers beyond the paper, when the run compares any of their pairs.
  const std::string sampler_file = paper_dir + "/sampler_claims.csv";
  std::vector<Claim> sampler_claims;
  if (std::filesystem::exists(sampler_file)) sampler_claims = read_claims(sampler_file);
  std::set<std::pair<std::string, std::string>> ran;  // (task, sampler)
  for (const RunResult& r : rows) ran.emplace(r.key.task, r.key.sampler);
  const bool compares = std::any_of(sampler_claims.begin(), sampler_claims.end(), [&](const Claim& c) {
    const std::string task = paper_task_name(c.task);
    return ran.count({task, c.sampler_a}) && ran.count({task, c.sampler_b});
  });
  const std::string sampler_table = compares ? claims_csv(sampler_claims, paper, rows) : "";
  const std::string collection = collection_csv(paper_dir + "/table1.csv", distribution_files);
  write_file_atomically(out_dir + "/table.csv", table);
  write_file_atomically(out_dir + "/comparison.csv", comparison);
  write_file_atomically(out_dir + "/claims.csv", claim_table);
  if (transfer)
    write_file_atomically(out_dir + "/transfer_claims.csv", transfer_table);
  else
    std::filesystem::remove(out_dir + "/transfer_claims.csv");  // another configuration's
  if (compares)
    write_file_atomically(out_dir + "/sampler_claims.csv", sampler_table);
  else
    std::filesystem::remove(out_dir + "/sampler_claims.csv");
  write_file_atomically(out_dir + "/collection.csv", collection);
}

}  // namespace rrtbench::cli
