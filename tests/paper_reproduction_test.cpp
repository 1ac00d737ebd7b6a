#include "paper/paper_reproduction.h"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cli/run_command.h"

namespace xquad {
namespace {

namespace fs = std::filesystem;

std::string ReadFile(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

std::vector<std::vector<std::string>> ParseCsv(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  std::stringstream ss(text);
  std::string line;
  while (std::getline(ss, line)) {
    std::vector<std::string> f;
    size_t start = 0;
    for (size_t i = 0; i <= line.size(); ++i) {
      if (i == line.size() || line[i] == ',') { f.push_back(line.substr(start, i - start)); start = i + 1; }
    }
    rows.push_back(f);
  }
  return rows;
}

// One reproduction for the whole suite (20 runs of 15 s), without drawing figures.
class PaperReproduction : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new fs::path(fs::temp_directory_path() / "xquad_paper_test_j2");
    PaperOptions o;
    o.out_dir = dir_->string();
    o.jobs = 2;
    o.progress = false;
    o.figures = false;
    summary_ = new PaperSummary(ReproducePaper(o, nullptr));
  }
  static void TearDownTestSuite() {
    delete summary_;
    delete dir_;
  }
  static fs::path* dir_;
  static PaperSummary* summary_;
};
fs::path* PaperReproduction::dir_ = nullptr;
PaperSummary* PaperReproduction::summary_ = nullptr;

TEST_F(PaperReproduction, RowsAreSpecSection7PlusTorqueForm) {
  const std::vector<PaperRun> runs = PaperRuns();
  ASSERT_EQ(runs.size(), 20u);
  int with_paper_numbers = 0;
  for (const PaperRun& r : runs) with_paper_numbers += r.paper_rms_error_rad ? 1 : 0;
  EXPECT_EQ(with_paper_numbers, 16);
  EXPECT_EQ(summary_->runs, 20);
  EXPECT_EQ(summary_->diverged, 0);
  EXPECT_EQ(summary_->claims.size(), 6u);
}

// Every number of paper_table.csv is what `xquad run scenarios/paper/<d>.yaml --set ...` writes to summary.json.
TEST_F(PaperReproduction, CsvNumbersEqualXquadRun) {
  const auto table = ParseCsv(ReadFile(*dir_ / "paper_table.csv"));
  const std::vector<PaperRun> runs = PaperRuns();
  ASSERT_EQ(table.size(), runs.size() + 1);
  const std::vector<std::string>& header = table[0];
  auto col = [&](const std::string& name) {
    const auto it = std::find(header.begin(), header.end(), name);
    EXPECT_NE(it, header.end()) << name;
    return static_cast<size_t>(it - header.begin());
  };
  for (size_t i = 0; i < runs.size(); ++i) {
    RunOptions opt;
    opt.scenario_path = PaperScenarioPath(runs[i].disturbance);
    opt.out_dir = (fs::temp_directory_path() / "xquad_paper_test_run").string();
    opt.quiet = true;
    for (const Override& o : runs[i].overrides) opt.sets.push_back(o.key_path + "=" + o.yaml_value);
    ASSERT_EQ(RunCommand(opt, nullptr), kExitOk);
    const auto j = nlohmann::json::parse(ReadFile(fs::path(opt.out_dir) / "summary.json"));
    const auto& row = table[i + 1];
    auto expect_equal = [&](const std::string& column, const nlohmann::json& v) {
      const std::string& cell = row[col(column)];
      if (v.is_null()) {
        EXPECT_EQ(cell, "") << column << " row " << i;
      } else {
        EXPECT_EQ(std::strtod(cell.c_str(), nullptr), v.get<double>()) << column << " row " << i;  // exact
      }
    };
    EXPECT_EQ(row[col("disturbance")], runs[i].disturbance);
    EXPECT_EQ(row[col("status")], j["status"].get<std::string>());
    const auto& roll = j["metrics"]["roll"];
    expect_equal("max_abs_error_rad", roll["max_abs_error_rad"]);
    expect_equal("rms_error_rad", roll["rms_error_rad"]);
    expect_equal("settling_time_s", roll["settling_time_s"]);
    expect_equal("settling_to_final_s", roll["settling_to_final_s"]);
    expect_equal("steady_state_error_rad", roll["steady_state_error_rad"]);
    expect_equal("yaw_max_abs_error_rad", j["metrics"]["yaw"]["max_abs_error_rad"]);
    expect_equal("tau_est_rms_error_x_Nm",
                 j["metrics"].contains("afc") ? j["metrics"]["afc"]["tau_est_rms_error_x_Nm"] : nlohmann::json());
  }
}

// -j changes no byte: the same tables and figure data from one thread as from two.
TEST_F(PaperReproduction, OutputIndependentOfJobs) {
  const fs::path serial = fs::temp_directory_path() / "xquad_paper_test_j1";
  PaperOptions o;
  o.out_dir = serial.string();
  o.jobs = 1;
  o.progress = false;
  o.figures = false;
  ReproducePaper(o, nullptr);
  for (const char* f : {"paper_table.csv", "paper_table.md", "fig_constant.csv", "fig_sine.csv", "fig_sawtooth.csv",
                        "fig_square.csv", "fig_afc_chatter_w.csv", "fig_afc_chatter_yaw.csv", "fig_sine.gp"}) {
    EXPECT_EQ(ReadFile(serial / f), ReadFile(*dir_ / f)) << f;
  }
}

TEST_F(PaperReproduction, TableHasOneLinePerClaim) {
  const std::string md = ReadFile(*dir_ / "paper_table.md");
  size_t lines = 0;
  for (size_t p = md.find("**holds**"); p != std::string::npos; p = md.find("**holds**", p + 1)) ++lines;
  for (size_t p = md.find("**does not hold**"); p != std::string::npos; p = md.find("**does not hold**", p + 1)) ++lines;
  EXPECT_EQ(lines, summary_->claims.size());
}

}  // namespace
}  // namespace xquad
