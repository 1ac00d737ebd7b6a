#include "sweep/sweep.h"

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <utility>

#include "config/input_error.h"
#include "io/text_file.h"
#include "sweep/sweep_plot.h"
#include "test_support.h"

namespace xquad {
namespace {

namespace fs = std::filesystem;
using test::ParseCsv;
using test::TempDir;
const std::string kSource = XQUAD_SOURCE_DIR;
const std::string kBase = kSource + "/scenarios/paper/constant.yaml";

// The message of the InputError that `f` throws, or "no error".
std::string ErrorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

SweepOptions Quiet(const std::string& out_dir, int jobs) {
  SweepOptions o;
  o.out_dir = out_dir;
  o.jobs = jobs;
  o.progress = false;
  o.figures = false;
  return o;
}

TEST(Sweep, RangeRoundsTo12SignificantDigits) {
  const std::vector<std::string> v = RangeValues(0.0, 0.30, 0.01);
  ASSERT_EQ(v.size(), 31u);  // 0, 0.01, ..., 0.30: the end is included despite 30·0.01 = 0.30000000000000004
  EXPECT_EQ(v.front(), "0");
  EXPECT_EQ(v[7], "0.07");  // 7·0.01 = 0.07000000000000001 before rounding
  EXPECT_EQ(v.back(), "0.3");
}

TEST(Sweep, FirstKeyVariesSlowest) {
  Sweep s;
  s.grid = {{"a", {"x", "y"}, {}}, {"b", {"1", "2", "3"}, {}}};
  ASSERT_EQ(CaseCount(s), 6);
  EXPECT_EQ(CaseValues(s, 0), (std::vector<std::string>{"x", "1"}));
  EXPECT_EQ(CaseValues(s, 2), (std::vector<std::string>{"x", "3"}));
  EXPECT_EQ(CaseValues(s, 4), (std::vector<std::string>{"y", "2"}));
}

TEST(Sweep, CsensFileCoversFourDisturbancesBy31Values) {
  const Sweep s = LoadSweep(kSource + "/scenarios/sweeps/csens.yaml");
  ASSERT_EQ(s.grid.size(), 2u);
  EXPECT_EQ(s.grid[0].key_path, "disturbance.waveform");
  EXPECT_EQ(s.grid[1].key_path, "controller.afc.csens");
  EXPECT_EQ(CaseCount(s), 4 * 31);
  // Case 31 is the second disturbance at Csens 0.
  const std::vector<Override> o = CaseOverrides(s, 31);
  EXPECT_EQ(o.back().yaml_value, "0");
  EXPECT_EQ(o[o.size() - 2].yaml_value, "sine");
}

// The metric columns of results.csv, each read straight from a RunResult (not through the sweep code).
using Metric = std::function<std::optional<double>(const RunResult&)>;
std::vector<std::pair<std::string, Metric>> ExpectedMetrics() {
  std::vector<std::pair<std::string, Metric>> m;
  const std::pair<const char*, const AxisMetrics RunResult::*> axes[] = {
      {"roll", &RunResult::roll}, {"pitch", &RunResult::pitch}, {"yaw", &RunResult::yaw}};
  for (const auto& [name, axis] : axes) {
    const std::string a = name;
    m.emplace_back(a + "_max_abs_error_rad", [axis](const RunResult& r) { return (r.*axis).max_abs_error_rad; });
    m.emplace_back(a + "_rms_error_rad", [axis](const RunResult& r) { return (r.*axis).rms_error_rad; });
    m.emplace_back(a + "_settling_time_s", [axis](const RunResult& r) { return (r.*axis).settling_time_s; });
    m.emplace_back(a + "_settling_to_final_s", [axis](const RunResult& r) { return (r.*axis).settling_to_final_s; });
    m.emplace_back(a + "_steady_state_error_rad",
                   [axis](const RunResult& r) { return (r.*axis).steady_state_error_rad; });
  }
  m.emplace_back("rotor_rms_deviation_radps", [](const RunResult& r) { return r.rotor_rms_deviation_radps; });
  m.emplace_back("saturated_steps", [](const RunResult& r) { return static_cast<double>(r.saturated_steps); });
  m.emplace_back("tau_est_rms_error_x_Nm", [](const RunResult& r) { return r.tau_est_rms_error_x_Nm; });
  m.emplace_back("tau_est_rms_error_y_Nm", [](const RunResult& r) { return r.tau_est_rms_error_y_Nm; });
  m.emplace_back("steps", [](const RunResult& r) { return static_cast<double>(r.steps); });
  for (const auto& [name, axis] : axes) {
    const std::string a = name;
    m.emplace_back(a + "_iae_rad_s", [axis](const RunResult& r) { return (r.*axis).iae_rad_s; });
    m.emplace_back(a + "_itae_rad_s2", [axis](const RunResult& r) { return (r.*axis).itae_rad_s2; });
  }
  m.emplace_back("time_saturated_s", [](const RunResult& r) { return r.time_saturated_s; });
  m.emplace_back("tau_rms_x_Nm", [](const RunResult& r) { return r.tau_rms_Nm[0]; });
  m.emplace_back("tau_rms_y_Nm", [](const RunResult& r) { return r.tau_rms_Nm[1]; });
  m.emplace_back("tau_rms_z_Nm", [](const RunResult& r) { return r.tau_rms_Nm[2]; });
  m.emplace_back("position_max_error_m", [](const RunResult& r) { return r.position_max_error_m; });
  m.emplace_back("position_rms_error_m", [](const RunResult& r) { return r.position_rms_error_m; });
  m.emplace_back("controller_delay_steps", [](const RunResult& r) { return static_cast<double>(r.delay_steps); });
  return m;
}

// results.csv: one row per case in case order (first key slowest), each holding the grid values as written and
// exactly the metrics of that case run alone with Simulate.
TEST(Sweep, ResultsRowsEqualSingleRunsInCaseOrder) {
  const TempDir dir;
  const std::string path = dir.Write("s.yaml", "base: " + kBase +
                                                   "\n"
                                                   "set: {duration_s: 0.5, controller.type: pd_afc}\n"
                                                   "grid:\n"
                                                   "  disturbance.waveform: [sine, square]\n"
                                                   "  controller.afc.csens: [0, 0.18]\n");
  RunSweep(LoadSweep(path), Quiet(dir / "out", 2), nullptr);
  const auto table = ParseCsv(ReadTextFile(dir / "out/results.csv"));
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"sine", "0"}, {"sine", "0.18"}, {"square", "0"}, {"square", "0.18"}};
  ASSERT_EQ(table.size(), cases.size() + 1);
  const std::vector<std::string>& header = table[0];
  const auto metrics = ExpectedMetrics();
  ASSERT_EQ(header.size(), 4 + metrics.size());  // case, 2 grid keys, status, the metrics
  auto col = [&](const std::string& name) {
    const auto it = std::find(header.begin(), header.end(), name);
    EXPECT_NE(it, header.end()) << name;
    return static_cast<size_t>(it - header.begin());
  };
  for (size_t i = 0; i < cases.size(); ++i) {
    const RunResult r = Simulate(LoadScenario(kBase, {{"duration_s", "0.5"},
                                                      {"controller.type", "pd_afc"},
                                                      {"disturbance.waveform", cases[i].first},
                                                      {"controller.afc.csens", cases[i].second}}),
                                 nullptr);
    const std::vector<std::string>& row = table[i + 1];
    ASSERT_EQ(row.size(), header.size());
    EXPECT_EQ(row[col("case")], std::to_string(i));
    EXPECT_EQ(row[col("disturbance.waveform")], cases[i].first);
    EXPECT_EQ(row[col("controller.afc.csens")], cases[i].second);
    ASSERT_EQ(r.status, RunStatus::kOk);
    EXPECT_EQ(row[col("status")], "ok");
    for (const auto& [name, metric] : metrics) {
      const std::optional<double> v = metric(r);
      const std::string& cell = row[col(name)];
      if (!v) {
        EXPECT_EQ(cell, "") << name << ", case " << i;
      } else {
        EXPECT_EQ(std::strtod(cell.c_str(), nullptr), *v) << name << ", case " << i;  // exact: round-trip text
      }
    }
  }
}

// A sweep parses its base scenario and model once and loads every case from copies: each case's resolved scenario
// is the one a fresh load gives, every key of every case of the Csens sweep (a model file, set and grid keys).
TEST(Sweep, CasesLoadedFromSharedFilesEqualFreshLoads) {
  const Sweep sweep = LoadSweep(kSource + "/scenarios/sweeps/csens.yaml");
  ScenarioFiles files;
  for (long long i = 0; i < CaseCount(sweep); ++i) {
    const std::vector<Override> o = CaseOverrides(sweep, i);
    EXPECT_EQ(ScenarioToJson(LoadScenario(sweep.base_path, o, &files)).dump(),
              ScenarioToJson(LoadScenario(sweep.base_path, o)).dump())
        << "case " << i;
  }
}

// A case that merges a map into a section, after one that set other keys of it, keeps nothing of that case: each
// load changes a copy of the shared files of its own.
TEST(Sweep, ASharedFileLoadKeepsNothingOfTheLoadBefore) {
  ScenarioFiles files;
  const std::vector<std::vector<Override>> loads = {{{"disturbance", "{waveform: sine, amplitude_N: 0.1}"}},
                                                    {{"disturbance", "{frame: body}"}},
                                                    {{"model.mass_kg", "2.5"}},
                                                    {}};
  for (size_t i = 0; i < loads.size(); ++i) {
    EXPECT_EQ(ScenarioToJson(LoadScenario(kBase, loads[i], &files)).dump(),
              ScenarioToJson(LoadScenario(kBase, loads[i])).dump())
        << "load " << i;
  }
}

// sweep.json's fingerprint is FNV-1a 64 of every case's resolved scenario as a fresh load gives it (its JSON text
// and a newline): the sections that the cases share are the fresh loads' to the byte.
TEST(Sweep, FingerprintHashesTheFreshLoadOfEveryCase) {
  const TempDir dir;
  const std::string path = dir.Write("s.yaml", "base: " + kBase +
                                                   "\n"
                                                   "set: {duration_s: 0.01, controller.type: pd_afc}\n"
                                                   "grid:\n"
                                                   "  disturbance.waveform: [sine, square]\n"
                                                   "  controller.afc.csens: [0, 0.18]\n"
                                                   "  model.mass_kg: [1.05, 1.2]\n");
  const Sweep sweep = LoadSweep(path);
  RunSweep(sweep, Quiet(dir / "out", 1), nullptr);
  std::uint64_t h = 1469598103934665603ULL;
  for (long long i = 0; i < CaseCount(sweep); ++i) {
    for (const char c : ScenarioToJson(LoadScenario(sweep.base_path, CaseOverrides(sweep, i))).dump() + "\n") {
      h ^= static_cast<unsigned char>(c);
      h *= 1099511628211ULL;
    }
  }
  EXPECT_EQ(nlohmann::json::parse(ReadTextFile(dir / "out/sweep.json"))["fingerprint"], fmt::format("{:016x}", h));
}

// The copies do not keep line and column; an error still names them, as a fresh load does.
TEST(Sweep, AnErrorOfASharedFileLoadIsStillLocated) {
  const TempDir dir;
  const std::string base = dir.Write("base.yaml", "name: bad\nphysics:\n  dt_s: -1\n");
  ScenarioFiles files;
  const std::string shared = ErrorOf([&] { LoadScenario(base, {}, &files); });
  EXPECT_EQ(shared, ErrorOf([&] { LoadScenario(base, {}); }));
  EXPECT_NE(shared.find("base.yaml:3:"), std::string::npos) << shared;
  EXPECT_NE(shared.find("physics.dt_s"), std::string::npos) << shared;
}

// -j changes no byte of results.csv.
TEST(Sweep, ResultsCsvIsTheSameBytesForOneAndThreeJobs) {
  const TempDir dir;
  const Sweep s = LoadSweep(dir.Write("s.yaml", "base: " + kBase +
                                                    "\n"
                                                    "set: {duration_s: 0.3, controller.type: pd_afc}\n"
                                                    "grid:\n"
                                                    "  disturbance.waveform: [sine, sawtooth]\n"
                                                    "  controller.afc.csens: {from: 0, to: 0.2, step: 0.1}\n"));
  ASSERT_EQ(CaseCount(s), 6);
  RunSweep(s, Quiet(dir / "j1", 1), nullptr);
  RunSweep(s, Quiet(dir / "j3", 3), nullptr);
  EXPECT_EQ(ReadTextFile(dir / "j1/results.csv"), ReadTextFile(dir / "j3/results.csv"));
}

// The six-case sweep of the -j test, sharded three ways and merged: the same bytes as one unsharded run.
const char* const kSmallSweep =
    "set: {duration_s: 0.3, controller.type: pd_afc}\n"
    "grid:\n"
    "  disturbance.waveform: [sine, sawtooth]\n"
    "  controller.afc.csens: {from: 0, to: 0.2, step: 0.1}\n";

SweepOptions Shard(const std::string& out_dir, int k, int n) {
  SweepOptions o = Quiet(out_dir, 1);
  o.shard_index = k;
  o.shard_count = n;
  return o;
}

TEST(Sweep, ShardsMergeToTheUnshardedBytes) {
  const TempDir dir;
  const Sweep s = LoadSweep(dir.Write("s.yaml", "base: " + kBase + "\n" + kSmallSweep));
  RunSweep(s, Quiet(dir / "full", 2), nullptr);
  for (int k = 0; k < 3; ++k) RunSweep(s, Shard(dir / ("s" + std::to_string(k)), k, 3), nullptr);
  // Shard 1 of 3 holds cases 1 and 4, in case order.
  const auto shard1 = ParseCsv(ReadTextFile(dir / "s1/results.csv"));
  ASSERT_EQ(shard1.size(), 3u);
  EXPECT_EQ(shard1[1][0], "1");
  EXPECT_EQ(shard1[2][0], "4");
  MergeSweepResults({dir / "s2", dir / "s0", dir / "s1"}, dir / "merged");
  EXPECT_EQ(ReadTextFile(dir / "merged/results.csv"), ReadTextFile(dir / "full/results.csv"));
}

TEST(Sweep, MergeDrawsThePlotOfTheUnshardedRun) {
  const TempDir dir;
  const std::string plot = "plot: {x: controller.afc.csens, series: disturbance.waveform, y: [roll_rms_error_rad]}\n";
  const Sweep s = LoadSweep(dir.Write("s.yaml", "base: " + kBase + "\n" + kSmallSweep + plot));
  RunSweep(s, Quiet(dir / "full", 1), nullptr);
  for (int k = 0; k < 2; ++k) RunSweep(s, Shard(dir / ("s" + std::to_string(k)), k, 2), nullptr);
  EXPECT_FALSE(std::filesystem::exists(dir / "s0/sweep_plot.csv"));  // a shard has half the rows: no plot
  MergeSweepResults({dir / "s0", dir / "s1"}, dir / "merged", false);
  EXPECT_EQ(ReadTextFile(dir / "merged/sweep_plot.csv"), ReadTextFile(dir / "full/sweep_plot.csv"));
  EXPECT_EQ(ReadTextFile(dir / "merged/sweep_plot.gp"), ReadTextFile(dir / "full/sweep_plot.gp"));
  // The labels are quantities with units, and the title names what was swept.
  const std::string gp = ReadTextFile(dir / "full/sweep_plot.gp");
  EXPECT_NE(gp.find("set ylabel 'RMS roll error (rad)'"), std::string::npos) << gp;
  EXPECT_NE(gp.find("set xlabel 'AFC Csens (dimensionless)'"), std::string::npos) << gp;
  EXPECT_NE(gp.find("Sweep s: controller.afc.csens from 0 to 0.2, one line per disturbance.waveform"),
            std::string::npos)
      << gp;
}

TEST(SweepPlot, LabelsNameTheQuantityAndItsUnit) {
  EXPECT_EQ(SweepAxisLabel("roll_max_abs_error_rad"), "max |roll error| (rad)");
  EXPECT_EQ(SweepAxisLabel("yaw_itae_rad_s2"), "yaw ITAE (rad s²)");
  EXPECT_EQ(SweepAxisLabel("controller.yaw.kd"), "yaw kd (N m s/rad)");
  EXPECT_EQ(SweepAxisLabel("controller.position.z.kp"), "z kp (1/s²)");
  EXPECT_EQ(SweepAxisLabel("disturbance.waveform"), "disturbance waveform");
  EXPECT_EQ(SweepAxisLabel("disturbance.amplitude_N"), "disturbance amplitude (N)");
  EXPECT_EQ(SweepAxisLabel("physics.dt_s"), "physics step (s)");
  EXPECT_EQ(SweepAxisLabel("saturated_steps"), "saturated steps");
}

// The title gives x's range only when every x reads whole as a number; a waveform, or "0.1x", has none.
TEST(SweepPlot, TitleGivesARangeOnlyForNumbers) {
  const TempDir dir;
  const auto title = [&](const std::vector<std::string>& xs) {
    std::vector<std::string> rows;
    for (const std::string& x : xs) rows.push_back(x + ",0.5");
    WriteSweepPlot("n", {"k", "", {"roll_rms_error_rad"}}, {"k", "roll_rms_error_rad"}, rows, dir.path().string(),
                   false);
    const std::string gp = ReadTextFile(dir / "sweep_plot.gp");
    const size_t at = gp.find("title 'Sweep n:");
    return at == std::string::npos ? gp : gp.substr(at, gp.find('\n', at) - at);
  };
  EXPECT_EQ(title({"0.5", "2", "1e-1"}), "title 'Sweep n: k from 0.1 to 2'");
  EXPECT_EQ(title({"sine", "square"}), "title 'Sweep n: k'");
  EXPECT_EQ(title({"0.1", "0.1x"}), "title 'Sweep n: k'");
}

// Every panel draws the same lines: the legend is given once.
TEST(SweepPlot, OneLegendForAllPanels) {
  const TempDir dir;
  WriteSweepPlot("n", {"k", "", {"a", "b"}}, {"k", "a", "b"}, {"1,2,3", "2,3,4"}, dir.path().string(), false);
  const std::string gp = ReadTextFile(dir / "sweep_plot.gp");
  const size_t first_plot = gp.find("\nplot "), second_plot = gp.find("\nplot ", first_plot + 1);
  ASSERT_NE(second_plot, std::string::npos);
  EXPECT_NE(gp.substr(first_plot, second_plot - first_plot).find("unset key"), std::string::npos) << gp;
}

TEST(Sweep, MergeNeedsEveryCaseExactlyOnce) {
  const TempDir dir;
  const Sweep s = LoadSweep(dir.Write("s.yaml", "base: " + kBase + "\n" + kSmallSweep));
  RunSweep(s, Shard(dir / "s0", 0, 2), nullptr);
  RunSweep(s, Shard(dir / "s1", 1, 2), nullptr);
  auto merge_error = [&](const std::vector<std::string>& dirs) {
    try {
      MergeSweepResults(dirs, dir / "merged");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(merge_error({dir / "s0"}).find("case 1 of 6 is in none of the folders"), std::string::npos);
  EXPECT_NE(merge_error({dir / "s0", dir / "s1", dir / "s0"}).find("case 0 is also in an earlier folder"),
            std::string::npos);
  EXPECT_FALSE(std::filesystem::exists(dir / "merged"));  // a failed merge writes nothing
}

TEST(Sweep, MergeRejectsShardsOfDifferentSweeps) {
  const TempDir dir;
  const Sweep a = LoadSweep(dir.Write("a.yaml", "base: " + kBase + "\n" + kSmallSweep));
  // Same grid, one fixed value changed: a different sweep whose case numbers would fit.
  std::string other = kSmallSweep;
  other.replace(other.find("0.3"), 3, "0.4");
  const Sweep b = LoadSweep(dir.Write("b.yaml", "base: " + kBase + "\n" + other));
  RunSweep(a, Shard(dir / "a0", 0, 2), nullptr);
  RunSweep(b, Shard(dir / "b1", 1, 2), nullptr);
  EXPECT_THROW(MergeSweepResults({dir / "a0", dir / "b1"}, dir / "merged"), InputError);
}

TEST(Sweep, ShardTextIsKOverNWithKBelowN) {
  EXPECT_EQ(ParseShard("2/5"), std::make_pair(2, 5));
  for (const char* bad : {"5/5", "-1/2", "1/0", "1", "1/2x", "a/b"}) EXPECT_THROW(ParseShard(bad), InputError) << bad;
}

// Every mistake in a sweep file reads `error: FILE:LINE:COL: key.path: what`, at the offending node.
TEST(Sweep, BadFileErrorsNameFileLineColumnAndKey) {
  const TempDir dir;
  const std::string base = "base: " + kBase + "\n";
  const std::pair<std::string, std::string> cases[] = {
      {base + "[a, b]: 1\n", "2:1: [a, b]: a key must be a plain name, not a list, map or empty"},
      {base + "name: [a]\n", "2:7: name: expected a folder name (the default result folder is results/<name>)"},
      {base + "name: a/b\n", "2:7: name: 'a/b' is not a folder name (no '/', not empty, '.' or '..')"},
      {base + "grid: {duration_s: [1]}\nplot: {x: [1], y: [steps]}\n", "3:11: plot.x: expected a grid key"},
      {base + "grid: {duration_s: [1]}\nplot: {x: seed, y: [steps]}\n",
       "3:11: plot.x: 'seed' is not a grid key (grid keys: duration_s)"},
      {base + "grid:\n  duration_s: {from: 0, to: 1}\n",
       "3:15: grid.duration_s.step: required: the step between values"},
      {base + "grid:\n  duration_s: {from: 0, to: 1, step: 0}\n", "3:38: grid.duration_s.step: must be > 0"},
      {base + "grid:\n  duration_s: []\n", "3:15: grid.duration_s: no values"},
      {base + "grid:\n  duration_s: 1\n", "3:15: grid.duration_s: expected a list of values or {from, to, step}"},
      {base + "set:\n  duration_s: 1\n  duration_s: 2\n", "4:3: set.duration_s: the key is given twice"},
      {base + "base: x.yaml\n", "2:1: base: the key is given twice"},
      {"grid: {duration_s: [1]}\n", "1:1: base: required: the base scenario file"},
      {"base: nofile.yaml\n", fmt::format("1:7: base: no file '{}' (a relative path starts at the sweep file's folder)",
                                          (dir / "nofile.yaml").string())},
  };
  for (const auto& [text, expected] : cases) {
    const std::string path = dir.Write("bad.yaml", text);
    EXPECT_EQ(ErrorOf([&] { LoadSweep(path); }), "error: " + path + ":" + expected) << text;
  }
}

TEST(Sweep, UnknownKeySuggestsTheNearest) {
  const TempDir dir;
  const std::string path = dir.Write("bad.yaml", "base: " + kBase + "\ngird: {}\n");
  EXPECT_EQ(ErrorOf([&] { LoadSweep(path); }), "error: " + path + ":2:1: gird: unknown key (did you mean 'grid'?)");
}

// A bad `set` entry or grid value is blamed on its place in the sweep file, not on --set; nothing is written.
TEST(Sweep, SetAndGridErrorsPointAtTheSweepFile) {
  const TempDir dir;
  const std::string set_path = dir.Write("set.yaml", "base: " + kBase + "\nset:\n  controller.rol.kp: 1\n");
  EXPECT_EQ(ErrorOf([&] { RunSweep(LoadSweep(set_path), Quiet(dir / "out", 1), nullptr); }),
            "error: " + set_path + ":3:3: controller.rol: unknown key (did you mean 'roll'?) (sweep case 0)");
  const std::string grid_path = dir.Write("grid.yaml", "base: " + kBase + "\ngrid:\n  controller.roll.kp: [1, x]\n");
  EXPECT_EQ(ErrorOf([&] { RunSweep(LoadSweep(grid_path), Quiet(dir / "out", 1), nullptr); }),
            "error: " + grid_path + ":3:27: controller.roll.kp: expected a number, got 'x' (sweep case 1)");
  EXPECT_FALSE(fs::exists(dir / "out"));
}

// One key inside another (or one key twice across set and grid) would label results.csv with values the case
// did not run: an error naming both keys and where they are.
TEST(Sweep, OverlappingKeysAreRejected) {
  const TempDir dir;
  const std::string nested = dir.Write("nested.yaml", "base: " + kBase +
                                                          "\ngrid:\n  controller.roll.kp: [1, 2]\n"
                                                          "  controller.roll: [{kp: 3}]\n");
  EXPECT_EQ(ErrorOf([&] { LoadSweep(nested); }),
            "error: " + nested + ":4:3: grid.controller.roll: overlaps grid.controller.roll.kp at " + nested +
                ":3:3: one key holds the other, so one would overwrite the other; give each key once, and no key "
                "inside another");
  const std::string twice = dir.Write("twice.yaml", "base: " + kBase +
                                                        "\nset: {controller.roll.kp: 1}\n"
                                                        "grid:\n  controller.roll.kp: [1, 2]\n");
  EXPECT_EQ(ErrorOf([&] { LoadSweep(twice); }),
            "error: " + twice + ":4:3: grid.controller.roll.kp: overlaps set.controller.roll.kp at " + twice +
                ":2:7: the same key twice; give each key once, and no key inside another");
  // A prefix only at a dot: disturbance.start and disturbance.start_s are different keys.
  const std::string apart = dir.Write("apart.yaml", "base: " + kBase +
                                                        "\nset: {disturbance.start_s: 1}\n"
                                                        "grid:\n  disturbance.start: [1]\n");
  EXPECT_EQ(ErrorOf([&] { LoadSweep(apart); }), "no error");
}

// `model` (a file) and `model.X` may be combined: LoadScenario applies `model` before any `model.X`.
TEST(Sweep, ModelFileWithModelKeysIsNoOverlap) {
  const TempDir dir;
  const std::string path = dir.Write("s.yaml", "base: " + kBase +
                                                   "\nset: {model.mass_kg: 1.5}\n"
                                                   "grid:\n  model: [tamami2014.yaml]\n");
  const Sweep s = LoadSweep(path);
  EXPECT_EQ(LoadScenario(s.base_path, CaseOverrides(s, 0)).model.mass_kg, 1.5);
}

}  // namespace
}  // namespace xquad
