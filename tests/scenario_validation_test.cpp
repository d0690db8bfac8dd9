// Scenario validation: the corpus of invalid files in tests/data/bad/ (each with its expected
// diagnostic in NAME.expected: a JSON pointer, "/" for the whole document, and a substring of
// the message), the committed scenarios, `rrtbench validate`, and polygon_defect.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/polygon.h"
#include "core/scenario.h"

namespace rrtbench {
namespace {

namespace fs = std::filesystem;

const fs::path kSourceDir = RRTBENCH_SOURCE_DIR;
const fs::path kBadDir = kSourceDir / "tests" / "data" / "bad";
const fs::path kTask1 = kSourceDir / "scenarios" / "task1.json";
// A frozen copy of an early task1.json: the text-editing tests and the bad corpus derive from
// it, so calibrating the real scenarios never breaks them.
const fs::path kFixture = kSourceDir / "tests" / "data" / "good" / "fixture.json";

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + p.string());
  std::ostringstream buf;
  buf << in.rdbuf();
  return buf.str();
}

// The pointer as `rrtbench validate` prints it and .expected files give it.
std::string shown(const Diagnostic& d) { return d.pointer.empty() ? "/" : d.pointer; }

std::string dump(const Diagnostics& ds) {
  std::string out;
  for (const Diagnostic& d : ds) out += "  " + d.str() + "\n";
  return out.empty() ? "  (no diagnostics)\n" : out;
}

struct Expected {
  std::string pointer;
  std::string substring;
};

Expected read_expected(const fs::path& p) {
  std::istringstream in(read_text(p));
  Expected e;
  if (!std::getline(in, e.pointer) || !std::getline(in, e.substring) || e.pointer.empty() ||
      e.pointer[0] != '/' || e.substring.empty())
    throw std::runtime_error(p.string() + ": expected two lines, a JSON pointer and a substring");
  return e;
}

std::vector<fs::path> files_with_extension(const fs::path& dir, const std::string& ext) {
  std::vector<fs::path> out;
  if (!fs::is_directory(dir)) return out;
  for (const auto& entry : fs::directory_iterator(dir))
    if (entry.is_regular_file() && entry.path().extension() == ext) out.push_back(entry.path());
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<fs::path> bad_files() { return files_with_extension(kBadDir, ".json"); }

fs::path sidecar(const fs::path& json) {
  fs::path p = json;
  return p.replace_extension(".expected");
}

bool has_diagnostic(const Diagnostics& ds, const Expected& e) {
  for (const Diagnostic& d : ds)
    if (shown(d) == e.pointer && d.message.find(e.substring) != std::string::npos) return true;
  return false;
}

// The fixture with `from` (which must occur exactly once) replaced.
std::string task1_with(const std::string& from, const std::string& to) {
  std::string text = read_text(kFixture);
  const auto at = text.find(from);
  if (at == std::string::npos || text.find(from, at + 1) != std::string::npos)
    throw std::logic_error("\"" + from + "\" does not occur exactly once in fixture.json");
  return text.replace(at, from.size(), to);
}

// ---------------------------------------------------------------------------------------------
// (a) the corpus of invalid files

TEST(BadScenarioCorpus, HasTheRequiredCasesAndEveryFileHasASidecar) {
  const std::vector<fs::path> files = bad_files();
  ASSERT_FALSE(files.empty()) << "no .json files in " << kBadDir;
  std::set<std::string> names;
  for (const fs::path& f : files) {
    names.insert(f.stem().string());
    EXPECT_TRUE(fs::is_regular_file(sidecar(f))) << f << " has no .expected sidecar";
  }
  for (const fs::path& e : files_with_extension(kBadDir, ".expected")) {
    fs::path json = e;
    EXPECT_TRUE(fs::is_regular_file(json.replace_extension(".json"))) << e << " has no .json";
  }
  for (const char* required :
       {"unknown_key_top_level", "unknown_key_goal_tolerence", "missing_key_goal_bias",
        "wrong_type_string_for_number", "wrong_type_object_for_array", "number_overflow",
        "malformed_trailing_comma", "empty_file", "duplicate_key", "state_bounds_lower_ge_upper",
        "world_bounds_lower_ge_upper", "polygon_non_convex", "polygon_self_intersecting",
        "polygon_short_edge", "polygon_9_vertices", "polygon_collinear", "polygon_2_vertices",
        "start_in_collision", "goal_in_collision", "start_out_of_state_bounds",
        "footprint_outside_world", "goal_tolerance_zero", "goal_tolerance_negative",
        "inputs_empty", "input_range_not_whole_steps", "unknown_model_type",
        "unknown_metric_type", "unknown_integrator", "goal_bias_above_one", "substeps_zero",
        "max_iterations_fractional"})
    EXPECT_TRUE(names.count(required)) << "tests/data/bad/" << required << ".json is missing";
}

TEST(BadScenarioCorpus, EveryFileFailsWithItsExpectedDiagnostic) {
  const std::vector<fs::path> files = bad_files();
  ASSERT_FALSE(files.empty());
  for (const fs::path& f : files) {
    SCOPED_TRACE(f.filename().string());
    if (!fs::is_regular_file(sidecar(f))) {
      ADD_FAILURE() << f << " has no .expected sidecar";
      continue;
    }
    const Expected e = read_expected(sidecar(f));
    const ScenarioLoad load = load_scenario_file(f.string());
    EXPECT_FALSE(load.scenario.has_value()) << "loaded although invalid";
    ASSERT_FALSE(load.diagnostics.empty()) << "no diagnostic";
    for (const Diagnostic& d : load.diagnostics) {
      EXPECT_EQ(d.file, f.string()) << d.str();
      EXPECT_FALSE(d.message.empty()) << d.str();
    }
    EXPECT_TRUE(has_diagnostic(load.diagnostics, e))
        << "expected " << e.pointer << ": ...\"" << e.substring << "\"..., got\n"
        << dump(load.diagnostics);
  }
}

// ---------------------------------------------------------------------------------------------
// (b) the committed scenarios

TEST(GoodScenarios, EveryCommittedScenarioLoadsWithoutDiagnostics) {
  const std::vector<fs::path> files = files_with_extension(kSourceDir / "scenarios", ".json");
  ASSERT_NE(std::find(files.begin(), files.end(), kTask1), files.end()) << kTask1 << " missing";
  for (const fs::path& f : files) {
    SCOPED_TRACE(f.string());
    const ScenarioLoad load = load_scenario_file(f.string());
    EXPECT_TRUE(load.diagnostics.empty()) << dump(load.diagnostics);
    ASSERT_TRUE(load.scenario.has_value());
    EXPECT_EQ(load.scenario->file, f.string());
    EXPECT_NE(load.scenario->content_hash, 0u);
  }
}

TEST(GoodScenarios, FixtureReadsAsWritten) {
  const ScenarioLoad load = load_scenario_file(kFixture.string());
  ASSERT_TRUE(load.scenario.has_value()) << dump(load.diagnostics);
  const Scenario& s = *load.scenario;
  EXPECT_EQ(s.name, "task1");
  EXPECT_EQ(s.space.names, (std::vector<std::string>{"x_m", "y_m", "theta_rad"}));
  EXPECT_DOUBLE_EQ(s.world_bounds.max_x, 1.8);
  EXPECT_DOUBLE_EQ(s.world_bounds.max_y, 1.125);
  ASSERT_EQ(s.obstacles.size(), 1u);
  EXPECT_EQ(s.obstacle_names[0], "blocking box");
  EXPECT_DOUBLE_EQ(s.footprint.rear_overhang_m, 0.0675);
  EXPECT_EQ(s.planner.max_iterations, 10000);
  EXPECT_DOUBLE_EQ(s.planner.goal_tolerance[2], 0.2);
  EXPECT_DOUBLE_EQ(s.start[0], 0.35);
  EXPECT_DOUBLE_EQ(s.goal[0], 1.35);
  EXPECT_EQ(s.random_queries.distribution, StartDistribution::kUniform);
  EXPECT_EQ(s.collection.tests, 20);
  // Input expansion: 1 + 3 groups of 19 steering angles (-45..45 by 5 degrees), in degrees on
  // disk and radians in memory, the last field varying fastest.
  const double deg = std::numbers::pi / 180.0;
  ASSERT_EQ(s.model.inputs.size(), 1u + 3u * 19u);
  EXPECT_DOUBLE_EQ(s.model.inputs[0][0], 0.0);
  EXPECT_DOUBLE_EQ(s.model.inputs[1][0], 0.05);
  EXPECT_DOUBLE_EQ(s.model.inputs[1][1], -45 * deg);
  EXPECT_DOUBLE_EQ(s.model.inputs[2][0], 0.05);
  EXPECT_DOUBLE_EQ(s.model.inputs[2][1], -40 * deg);
  EXPECT_DOUBLE_EQ(s.model.inputs[19][1], 45 * deg);
  EXPECT_DOUBLE_EQ(s.model.inputs[20][0], 0.01);
  EXPECT_DOUBLE_EQ(s.model.inputs[57][0], -0.01);
}

TEST(GoodScenarios, ProductOfTwoRangesVariesTheLastFieldFastest) {
  const ScenarioLoad load = load_scenario_text(
      task1_with(R"({"speed_mps": 0.0, "steer_deg": 0},)",
                 R"({"speed_mps": {"from": 0.1, "to": 0.2, "step": 0.1}, "steer_deg": {"from": -10, "to": 10, "step": 10}},)"),
      "product.json");
  ASSERT_TRUE(load.scenario.has_value()) << dump(load.diagnostics);
  const auto& in = load.scenario->model.inputs;
  ASSERT_EQ(in.size(), 6u + 3u * 19u);
  const double deg = std::numbers::pi / 180.0;
  const double want[6][2] = {{0.1, -10}, {0.1, 0}, {0.1, 10}, {0.2, -10}, {0.2, 0}, {0.2, 10}};
  for (int k = 0; k < 6; ++k) {
    EXPECT_NEAR(in[k][0], want[k][0], 1e-12) << k;
    EXPECT_NEAR(in[k][1], want[k][1] * deg, 1e-12) << k;
  }
}

TEST(GoodScenarios, StartCloseToAWallIsValid) {
  // Footprint half-width 0.0975: at y = 0.0985 the rear-right corner is 1 mm above the wall.
  const ScenarioLoad load = load_scenario_text(
      task1_with(R"("start": {"x_m": 0.35, "y_m": 0.3,)", R"("start": {"x_m": 0.35, "y_m": 0.0985,)"),
      "near_wall.json");
  EXPECT_TRUE(load.scenario.has_value()) << dump(load.diagnostics);
}

// ---------------------------------------------------------------------------------------------
// (c) the command line

struct CliResult {
  int exit_code = -1;
  std::string out, err;
};

std::string quoted(const std::string& arg) {
  if (arg.find('\'') != std::string::npos) throw std::logic_error("quote in " + arg);
  return "'" + arg + "'";
}

CliResult run_validate(const std::vector<std::string>& files) {
  static int counter = 0;
  std::string name = "rrtbench_validate_";
  name += std::to_string(::getpid());
  name += '_';
  name += std::to_string(counter++);
  const fs::path dir = fs::path(::testing::TempDir()) / name;
  fs::create_directories(dir);
  std::string cmd = quoted(RRTBENCH_EXE);
  cmd += " validate";
  for (const std::string& f : files) {
    cmd += ' ';
    cmd += quoted(f);
  }
  cmd += " >";
  cmd += quoted((dir / "out").string());
  cmd += " 2>";
  cmd += quoted((dir / "err").string());
  const int status = std::system(cmd.c_str());
  CliResult r;
  if (status != -1 && WIFEXITED(status)) r.exit_code = WEXITSTATUS(status);
  r.out = read_text(dir / "out");
  r.err = read_text(dir / "err");
  fs::remove_all(dir);
  return r;
}

// The stderr line that starts with "FILE: POINTER: ", or "".
std::string line_for(const std::string& err, const std::string& file, const std::string& pointer) {
  std::istringstream in(err);
  const std::string prefix = file + ": " + pointer + ": ";
  for (std::string line; std::getline(in, line);)
    if (line.rfind(prefix, 0) == 0) return line;
  return "";
}

TEST(ValidateCommand, Task1IsValid) {
  const CliResult r = run_validate({kTask1.string()});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, kTask1.string() + ": ok\n");
  EXPECT_EQ(r.err, "");
}

TEST(ValidateCommand, EveryBadFileExitsOneWithItsDiagnostic) {
  const std::vector<fs::path> files = bad_files();
  ASSERT_FALSE(files.empty());
  for (const fs::path& f : files) {
    SCOPED_TRACE(f.filename().string());
    if (!fs::is_regular_file(sidecar(f))) continue;  // reported by the corpus tests
    const Expected e = read_expected(sidecar(f));
    const CliResult r = run_validate({f.string()});
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_EQ(r.out, "");
    const std::string line = line_for(r.err, f.string(), e.pointer);
    EXPECT_NE(line.find(e.substring), std::string::npos)
        << "expected \"" << f.string() << ": " << e.pointer << ": ..." << e.substring
        << "...\" in stderr:\n"
        << r.err;
  }
}

TEST(ValidateCommand, ValidAndInvalidTogetherExitOne) {
  const fs::path bad = kBadDir / "substeps_zero.json";
  const CliResult r = run_validate({kTask1.string(), bad.string()});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.out, kTask1.string() + ": ok\n");
  EXPECT_NE(line_for(r.err, bad.string(), "/planner/substeps"), "") << r.err;
  EXPECT_EQ(r.err.find(kTask1.string()), std::string::npos) << r.err;
}

TEST(ValidateCommand, MissingArgumentIsAUsageError) {
  const CliResult r = run_validate({});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("usage: rrtbench validate FILE..."), std::string::npos) << r.err;
}

TEST(ValidateCommand, NonexistentFileCannotBeOpened) {
  const std::string missing = (kBadDir / "does_not_exist.json").string();
  ASSERT_FALSE(fs::exists(missing));
  const CliResult r = run_validate({missing});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err, missing + ": /: cannot open file: No such file or directory\n");
}

TEST(ValidateCommand, DirectoryCannotBeOpened) {
  const CliResult r = run_validate({kBadDir.string()});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err, kBadDir.string() + ": /: is a directory, not a file\n");
}

// ---------------------------------------------------------------------------------------------
// (d) polygon_defect and loader details

std::vector<Vec2> regular(int n, double r = 1.0) {
  std::vector<Vec2> v;
  for (int k = 0; k < n; ++k)
    v.push_back({r * std::cos(2 * std::numbers::pi * k / n), r * std::sin(2 * std::numbers::pi * k / n)});
  return v;
}

::testing::AssertionResult defect_contains(const std::vector<Vec2>& v, const std::string& text,
                                           const PolygonLimits& limits = {}) {
  const auto d = polygon_defect(v, limits);
  if (!d) return ::testing::AssertionFailure() << "accepted";
  if (d->find(text) == std::string::npos)
    return ::testing::AssertionFailure() << "\"" << *d << "\" lacks \"" << text << "\"";
  return ::testing::AssertionSuccess();
}

TEST(PolygonDefect, AcceptsConvexPolygonsInEitherWinding) {
  const std::vector<Vec2> ccw = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  const std::vector<Vec2> cw = {{0, 0}, {0, 1}, {1, 1}, {1, 0}};
  EXPECT_EQ(polygon_defect(ccw), std::nullopt);
  EXPECT_EQ(polygon_defect(cw), std::nullopt);
  EXPECT_EQ(polygon_defect({{0, 0}, {1, 0}, {0, 1}}), std::nullopt);
  EXPECT_EQ(polygon_defect(regular(8)), std::nullopt);  // b2_maxPolygonVertices
  EXPECT_EQ(polygon_defect({{0, 0}, {0.003, 0}, {0, 0.003}}), std::nullopt);  // edges at the limit
}

TEST(PolygonDefect, RejectsDegenerateAndNonConvexPolygons) {
  EXPECT_TRUE(defect_contains({{0, 0}, {1, 1}}, "polygon has 2 vertices; at least 3"));
  EXPECT_TRUE(defect_contains({}, "polygon has 0 vertices"));
  EXPECT_TRUE(defect_contains(regular(9), "polygon has 9 vertices; at most 8"));
  EXPECT_TRUE(defect_contains(regular(5), "at most 4", PolygonLimits{.max_vertices = 4}));
  EXPECT_TRUE(defect_contains({{0, 0}, {0.5, 0}, {1, 0}, {1, 1}, {0, 1}}, "collinear"));
  EXPECT_TRUE(defect_contains({{0, 0}, {1, 0}, {1.002, 0.001}, {1, 1}, {0, 1}},
                              "vertices 1 and 2 are 2.24 mm apart"));
  EXPECT_TRUE(defect_contains({{0, 0}, {1, 0}, {1, 1}, {0.5, 0.4}, {0, 1}}, "not convex"));
  EXPECT_TRUE(defect_contains({{0, 0}, {1, 1}, {1, 0}, {0, 1}}, "not convex"));  // bow-tie
  EXPECT_TRUE(defect_contains({{0, 0}, {1, 0}, {0.5, 1e-6}}, "zero area"));
  EXPECT_TRUE(defect_contains({{0, 0}, {1, 0}, {0, std::nan("")}}, "non-finite"));
  // A pentagram turns the same way at every vertex but winds twice.
  const std::vector<Vec2> p = regular(5);
  EXPECT_TRUE(defect_contains({p[0], p[2], p[4], p[1], p[3]}, "self-intersecting"));
  std::vector<Vec2> reversed = {p[3], p[1], p[4], p[2], p[0]};
  EXPECT_TRUE(defect_contains(reversed, "self-intersecting"));
}

TEST(ScenarioDiagnostics, ErrorsAreReportedTogether) {
  std::string text = task1_with(R"("substeps": 1)", R"("substeps": 0)");
  const auto at = text.find(R"("width_m": 0.195)");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, 16, R"("width_m": "wide")");
  const ScenarioLoad load = load_scenario_text(text, "two_defects.json");
  EXPECT_FALSE(load.scenario.has_value());
  ASSERT_EQ(load.diagnostics.size(), 2u) << dump(load.diagnostics);
  EXPECT_EQ(load.diagnostics[0].str(), "two_defects.json: /robot/width_m: expected a number, found a string");
  EXPECT_EQ(load.diagnostics[1].str(), "two_defects.json: /planner/substeps: must be in [1, 100000], found 0");
}

TEST(ScenarioDiagnostics, MisspeltKeyIsUnknownAndTheRealOneMissing) {
  const ScenarioLoad load =
      load_scenario_file((kBadDir / "unknown_key_goal_tolerence.json").string());
  ASSERT_EQ(load.diagnostics.size(), 2u) << dump(load.diagnostics);
  EXPECT_TRUE(has_diagnostic(load.diagnostics, {"/planner", "missing key \"goal_tolerance\""}));
  EXPECT_TRUE(has_diagnostic(load.diagnostics, {"/planner/goal_tolerence", "unknown key"}));
}

TEST(ScenarioDiagnostics, UnknownTypesReportOnlyTheType) {
  for (const char* name : {"unknown_model_type.json", "unknown_metric_type.json"}) {
    const ScenarioLoad load = load_scenario_file((kBadDir / name).string());
    EXPECT_EQ(load.diagnostics.size(), 1u) << name << "\n" << dump(load.diagnostics);
  }
}

TEST(ScenarioDiagnostics, NumberOverflowIsReportedAtItsElement) {
  const ScenarioLoad load = load_scenario_text(
      task1_with(R"("max": [1.8, 1.125])", R"("max": [1.8, -1e400])"), "overflow.json");
  ASSERT_EQ(load.diagnostics.size(), 1u) << dump(load.diagnostics);
  EXPECT_EQ(load.diagnostics[0].pointer, "/world/bounds_m/max/1");
  EXPECT_NE(load.diagnostics[0].message.find("number overflow parsing '-1e400'"), std::string::npos);
  const ScenarioLoad root = load_scenario_text("1e999", "root.json");
  ASSERT_EQ(root.diagnostics.size(), 1u);
  EXPECT_EQ(root.diagnostics[0].pointer, "");
}

TEST(ScenarioDiagnostics, DuplicateKeyInsideAnArrayElement) {
  const ScenarioLoad load = load_scenario_text(
      task1_with(R"({"name": "blocking box",)", R"({"name": "blocking box", "name": "box",)"),
      "dup.json");
  ASSERT_EQ(load.diagnostics.size(), 1u) << dump(load.diagnostics);
  EXPECT_EQ(load.diagnostics[0].str(), "dup.json: /world/obstacles/0/name: duplicate key \"name\"");
}

TEST(ScenarioDiagnostics, SyntaxErrorsGiveLineColumnAndExplanation) {
  const ScenarioLoad load = load_scenario_text("{\n  \"a\": tru\n}\n", "lit.json");
  ASSERT_EQ(load.diagnostics.size(), 1u);
  EXPECT_EQ(load.diagnostics[0].pointer, "");
  EXPECT_EQ(load.diagnostics[0].message.rfind("invalid JSON at line 2, column ", 0), 0u)
      << load.diagnostics[0].message;
  EXPECT_NE(load.diagnostics[0].message.find("syntax error while parsing value - invalid literal"),
            std::string::npos)
      << load.diagnostics[0].message;
  EXPECT_EQ(load.diagnostics[0].message.find("json.exception"), std::string::npos)
      << load.diagnostics[0].message;
}

TEST(ScenarioDiagnostics, CollisionSaysWhatIsHit) {
  const ScenarioLoad wall = load_scenario_file((kBadDir / "footprint_outside_world.json").string());
  ASSERT_EQ(wall.diagnostics.size(), 1u) << dump(wall.diagnostics);
  EXPECT_NE(wall.diagnostics[0].message.find("leaves the world bounds"), std::string::npos);
  EXPECT_EQ(wall.diagnostics[0].message.find("obstacle"), std::string::npos)
      << wall.diagnostics[0].message;
  const ScenarioLoad box = load_scenario_file((kBadDir / "start_in_collision.json").string());
  ASSERT_EQ(box.diagnostics.size(), 1u) << dump(box.diagnostics);
  EXPECT_EQ(box.diagnostics[0].message.find("world bounds"), std::string::npos)
      << box.diagnostics[0].message;
}

}  // namespace
}  // namespace rrtbench
