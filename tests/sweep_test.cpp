#include "sweep/sweep.h"

#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "scenario/input_error.h"

namespace xquad {
namespace {

namespace fs = std::filesystem;
const std::string kSource = XQUAD_SOURCE_DIR;

std::string WriteSweep(const std::string& name, const std::string& text) {
  const fs::path p = fs::temp_directory_path() / name;
  std::ofstream(p) << text;
  return p.string();
}

std::string ReadFile(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

TEST(Sweep, RangeRoundsTo12SignificantDigits) {
  const std::vector<std::string> v = RangeValues(0.0, 0.30, 0.01);
  ASSERT_EQ(v.size(), 31u);  // 0, 0.01, ..., 0.30: the end is included despite 30·0.01 = 0.30000000000000004
  EXPECT_EQ(v.front(), "0");
  EXPECT_EQ(v[7], "0.07");   // 7·0.01 = 0.07000000000000001 before rounding
  EXPECT_EQ(v.back(), "0.3");
}

TEST(Sweep, FirstKeyVariesSlowest) {
  Sweep s;
  s.grid = {{"a", {"x", "y"}}, {"b", {"1", "2", "3"}}};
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

// results.csv: one row per case in case order, each the metrics of that case run alone.
TEST(Sweep, ResultsRowsEqualSingleRunsInCaseOrder) {
  const std::string path = WriteSweep("xquad_sweep_test.yaml",
                                      "base: " + kSource + "/scenarios/paper/constant.yaml\n"
                                      "set: {duration_s: 0.5, controller.type: pd_afc}\n"
                                      "grid:\n  controller.afc.csens: [0, 0.18]\n");
  // base is relative to the sweep file's folder; an absolute path stays as it is.
  const Sweep s = LoadSweep(path);
  SweepOptions o;
  o.out_dir = (fs::temp_directory_path() / "xquad_sweep_test_out").string();
  o.progress = false;
  o.figures = false;
  RunSweep(s, o, nullptr);
  std::string expected = "";
  for (const std::string& c : ResultsColumns(s)) expected += (expected.empty() ? "" : ",") + c;
  expected += "\n";
  for (long long i = 0; i < CaseCount(s); ++i) {
    expected += ResultsRow(s, i, Simulate(LoadScenario(s.base_path, CaseOverrides(s, i)), nullptr)) + "\n";
  }
  EXPECT_EQ(ReadFile(fs::path(o.out_dir) / "results.csv"), expected);
}

TEST(Sweep, UnknownKeyIsInputError) {
  const std::string path = WriteSweep("xquad_sweep_bad.yaml", "base: x.yaml\ngird: {}\n");
  EXPECT_THROW(LoadSweep(path), InputError);
}

}  // namespace
}  // namespace xquad
