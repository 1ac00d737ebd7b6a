// The run reader (src/io/run_log): a run folder as `xquad run` writes it, read back: the summary's reference as the
// scenario gave it, a slung load's joint, sphere and logged position, the rotors as simulated (or the x4 layout of an
// older summary), the first point force, and located errors for bad values.

#include "io/run_log.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "io/csv.h"
#include "io/summary.h"
#include "model/airframe.h"
#include "test_support.h"

namespace xquad {
namespace {

namespace fs = std::filesystem;

class RunLogTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("run_log_test_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  // Runs `s` into the folder as `xquad run` does.
  void Run(const Scenario& s) {
    CsvWriter csv((dir_ / "timeseries.csv").string());
    const RunResult result = Simulate(s, &csv);
    csv.Close();
    ASSERT_EQ(result.status, RunStatus::kOk);
    WriteJsonFile((dir_ / "summary.json").string(), SummaryJson(s, result));
  }
  void WriteSummary(const std::string& json) { std::ofstream(dir_ / "summary.json") << json; }
  void WriteCsv(const std::string& text) { std::ofstream(dir_ / "timeseries.csv") << text; }
  void Write(const std::string& summary, const std::string& csv) {
    WriteSummary(summary);
    WriteCsv(csv);
  }
  std::string LoadError() {
    try {
      LoadRun(dir_.string());
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  }
  fs::path dir_;
};

constexpr const char* kHeader = "t_s,roll_rad,pitch_rad,yaw_rad,x_m,y_m,z_m,w1_radps,w2_radps,w3_radps,w4_radps";

TEST_F(RunLogTest, TheSummarysReferenceIsTheScenarios) {
  const Scenario s = LoadScenario(test::kSourceDir + "/scenarios/paper/sine.yaml",
                                  {{"duration_s", "1", "test"},
                                   {"reference",
                                    "{roll_rad: 0.01, pitch_rad: -0.02, yaw_rad: 0.3, position_m: [1, 2, 3],"
                                    " steps: [{t_s: 0.4, axis: pitch, value_rad: 0.1}],"
                                    " sines: [{axis: yaw, amplitude_rad: 0.2, frequency_Hz: 0.5,"
                                    " phase_rad: 0.7}]}",
                                    "test"}});
  Run(s);
  RunLog log;
  std::ifstream in(dir_ / "summary.json");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const ReferenceConfig r = ParseRunSummary(text, "summary.json", &log).reference;
  // Every field as the scenario decoded it: JSON numbers round-trip exactly.
  EXPECT_EQ(r.roll_rad, 0.01);
  EXPECT_EQ(r.pitch_rad, -0.02);
  EXPECT_EQ(r.yaw_rad, 0.3);
  EXPECT_EQ(r.position_m, s.reference.position_m);
  ASSERT_EQ(r.steps.size(), 1u);
  EXPECT_EQ(r.steps[0].t_s, 0.4);
  EXPECT_EQ(r.steps[0].axis, Axis::kPitch);
  EXPECT_EQ(r.steps[0].value_rad, 0.1);
  ASSERT_EQ(r.sines.size(), 1u);
  EXPECT_EQ(r.sines[0].axis, Axis::kYaw);
  EXPECT_EQ(r.sines[0].amplitude_rad, 0.2);
  EXPECT_EQ(r.sines[0].frequency_Hz, 0.5);
  EXPECT_EQ(r.sines[0].phase_rad, 0.7);
  // And the strip's error is that reference minus the logged state, row by row, to the bit.
  const RunLog run = LoadRun(dir_.string());
  for (size_t k = 0; k < run.t_s.size(); k += 97) {
    const Euler ref = ReferenceAt(s.reference, run.t_s[k]).attitude;
    EXPECT_EQ(run.pitch_error_rad[k], ref.pitch_rad - run.poses[k].attitude.pitch_rad) << "t = " << run.t_s[k];
  }
}

TEST_F(RunLogTest, ABadReferenceValueIsLocatedByFileAndKey) {
  const std::string json = (dir_ / "summary.json").string();
  const std::string csv = std::string(kHeader) + "\n0,0,0,0,0,0,0,900,900,900,900\n";
  Write(R"({"scenario": {"model": {"arm_m": 0.27}, "reference": {"steps": [{"t_s": 1, "axis": "rol"}]}}})", csv);
  EXPECT_EQ(LoadError(), "error: " + json + ": scenario.reference.steps.0.axis: expected one of roll, pitch, yaw");
  Write(R"({"scenario": {"model": {"arm_m": 0.27}, "reference": {"roll_rad": "0.1"}}})", csv);
  EXPECT_EQ(LoadError(), "error: " + json + ": scenario.reference.roll_rad: expected a finite number");
  Write(R"({"scenario": {"model": {"arm_m": 0.27}, "reference": [0.1]}})", csv);
  EXPECT_EQ(LoadError(), "error: " + json + ": scenario.reference: expected a map of keys");
  // A key the reader does not know (a summary of another version) is passed over; an absent one keeps its default.
  Write(R"({"scenario": {"model": {"arm_m": 0.27}, "reference": {"roll_rad": 0.1, "ramp": 1}}})", csv);
  EXPECT_EQ(LoadRun(dir_.string()).roll_error_rad[0], 0.1);
}

TEST_F(RunLogTest, ASlungRunGivesTheJointTheSphereAndWhereItIs) {
  const Scenario s = LoadScenario(test::kSourceDir + "/scenarios/payload/slung.yaml", {{"duration_s", "1", "test"}});
  Run(s);
  const RunLog log = LoadRun(dir_.string());
  ASSERT_TRUE(log.scene.has_slung);
  EXPECT_EQ(log.scene.slung_attach_m, (std::array<double, 3>{0.0, 0.0, -0.05}));  // the scenario's
  EXPECT_EQ(log.scene.slung_radius_m, 0.02);
  EXPECT_DOUBLE_EQ(log.scene.slung_reach_m, 0.05 + 0.5 + 0.02);  // |attach_m| + rod_m + radius_m
  // Released level, at 0.3 rad about x: the sphere 0.5 m from the joint (0, 0, -0.05) (rounding of the placement).
  const Eigen::Vector3d want0(0.0, 0.5 * std::sin(0.3), -0.05 - 0.5 * std::cos(0.3));
  EXPECT_LT((log.poses[0].p_BS_W - want0).norm(), 1e-12);
  // The ground lies 0.35 m below the lowest the sphere got, which is below the airframe.
  double lowest = 0.0;
  for (const RenderPose& p : log.poses) lowest = std::min(lowest, p.p_W.z() + p.p_BS_W.z() - 0.02);
  EXPECT_LT(lowest, -0.5);
  EXPECT_DOUBLE_EQ(log.scene.ground_z_m, lowest - 0.35);
}

TEST_F(RunLogTest, SlungIsDrawnOnlyWithTheSummarysEntryAndTheLogsColumns) {
  const std::string slung =
      R"({"scenario": {"model": {"arm_m": 0.27}, "disturbances": [{"type": "slung", "mass_kg": 0.1,
          "radius_m": 0.03, "rod_m": 0.4, "attach_m": [0.01, 0.0, -0.02], "initial_angle_rad": 0.0}]}})";
  const std::string cols = std::string(kHeader) +
                           ",slung_angle_rad,slung_tension_N,slung_dx_m,slung_dy_m,slung_dz_m\n" +
                           "0,0,0,0,0,0,-1,900,900,900,900,0,0,0.01,0.2,-0.3\n";
  Write(slung, cols);
  RunLog log = LoadRun(dir_.string());
  ASSERT_TRUE(log.scene.has_slung);
  EXPECT_EQ(log.poses[0].p_BS_W, Eigen::Vector3d(0.01, 0.2, -0.3));
  EXPECT_EQ(log.scene.slung_radius_m, 0.03);
  EXPECT_DOUBLE_EQ(log.scene.ground_z_m, -1.0 - 0.3 - 0.03 - 0.35);  // below the sphere's bottom
  // A log from before the columns existed: the angle and tension only, nothing to draw.
  Write(slung, std::string(kHeader) + ",slung_angle_rad,slung_tension_N\n0,0,0,0,0,0,0,900,900,900,900,0,0\n");
  EXPECT_FALSE(LoadRun(dir_.string()).scene.has_slung);
  // Columns but no slung entry in the summary: not drawn either.
  Write(R"({"scenario": {"model": {"arm_m": 0.27}}})", cols);
  EXPECT_FALSE(LoadRun(dir_.string()).scene.has_slung);
  // A slung entry with a bad sphere is named.
  Write(R"({"scenario": {"model": {"arm_m": 0.27}, "disturbances": [{"type": "torque"}, {"type": "slung",
          "radius_m": 0, "rod_m": 0.4, "attach_m": [0, 0, 0]}]}})",
        cols);
  EXPECT_EQ(LoadError(),
            "error: " + (dir_ / "summary.json").string() + ": scenario.disturbances.1.radius_m: must be > 0");
}

TEST_F(RunLogTest, SomeOfAColumnGroupOrANonFiniteValueBeforeTheLastRowIsBadInput) {
  const std::string csv = (dir_ / "timeseries.csv").string();
  const std::string slung =
      R"({"scenario": {"model": {"arm_m": 0.27}, "disturbances": [{"type": "slung", "mass_kg": 0.1,
          "radius_m": 0.03, "rod_m": 0.4, "attach_m": [0.0, 0.0, -0.02], "initial_angle_rad": 0.0}]}})";
  // xquad writes slung_d{x,y,z}_m (and wind_{x,y,z}_mps, roll_des_rad with pitch_des_rad) together.
  Write(slung, std::string(kHeader) + ",slung_dx_m,slung_dy_m\n0,0,0,0,0,0,0,900,900,900,900,0,0\n");
  EXPECT_EQ(LoadError(),
            "error: " + csv + ": missing column 'slung_dz_m' (the header has 'slung_dy_m', which is written with it)");
  Write(slung, std::string(kHeader) + ",wind_y_mps\n0,0,0,0,0,0,0,900,900,900,900,0\n");
  EXPECT_EQ(LoadError(),
            "error: " + csv + ": missing column 'wind_z_mps' (the header has 'wind_y_mps', which is written with it)");
  // A run stops at its first non-finite row: on the last row it is a diverged run's end, dropped; before the last
  // row it is not a log xquad wrote.
  const std::string head = std::string(kHeader) + ",slung_dx_m,slung_dy_m,slung_dz_m\n";
  Write(slung, head + "0,0,0,0,0,0,0,900,900,900,900,0,0,-0.4\n0.1,0,0,0,0,0,0,900,900,900,900,nan,0,-0.4\n");
  EXPECT_EQ(LoadRun(dir_.string()).poses.size(), 1u);
  Write(slung, head + "0,0,0,0,0,0,0,900,900,900,900,nan,0,-0.4\n0.1,0,0,0,0,0,0,900,900,900,900,0,0,-0.4\n");
  EXPECT_EQ(LoadError(), "error: " + csv +
                             ":2: slung_dx_m: not finite ('nan') before the last row (a diverged run's log ends at "
                             "its first non-finite row)");
}

TEST_F(RunLogTest, NamesOfTheWrongKindAreReadAsUnknownNotAnInternalError) {
  // A disturbance's type, the plant and the AFC form name what is drawn or printed; one that is not a string names
  // nothing (these threw nlohmann's type_error, exit 70).
  Write(R"({"scenario": {"model": {"arm_m": 0.27}, "physics": "bullet",
          "controller": {"type": "pd_afc", "afc": {"form": 1}},
          "disturbances": [{"type": 5, "radius_m": 0.03, "rod_m": 0.4, "attach_m": [0, 0, 0]}]}})",
        std::string(kHeader) + ",slung_dx_m,slung_dy_m,slung_dz_m\n0,0,0,0,0,0,0,900,900,900,900,0,0,-0.4\n");
  const RunLog log = LoadRun(dir_.string());
  EXPECT_FALSE(log.scene.has_slung);
  EXPECT_EQ(log.plant, "");
  EXPECT_EQ(log.controller, "pd_afc");
}

TEST_F(RunLogTest, OldSummaryGivesTheX4LayoutFromTheArm) {
  WriteSummary(R"({"scenario": {"model": {"arm_m": 0.3, "mass_kg": 1.05, "gravity_mps2": 9.81, "kt_Ns2": 3.122e-6},
                    "disturbance": {"offset_m": [0.0, 0.19], "frame": "body"}}})");
  WriteCsv(
      "t_s,roll_rad,pitch_rad,yaw_rad,x_m,y_m,z_m,w1_radps,w2_radps,w3_radps,w4_radps,dist_N\n"
      "0,0,0,0,0,0,0,900,901,902,903,0.1\n");
  const RunLog log = LoadRun(dir_.string());
  const std::vector<RenderRotor> x4 = X4RenderRotors(0.3);
  ASSERT_EQ(log.scene.rotors.size(), 4u);
  for (size_t i = 0; i < 4; ++i) EXPECT_EQ(log.scene.rotors[i].p_BR_B, x4[i].p_BR_B);
  EXPECT_EQ(log.poses[0].w_radps, (std::vector<double>{900, 901, 902, 903}));
  EXPECT_TRUE(log.scene.has_point_force);
  EXPECT_TRUE(log.scene.force_in_body_frame);
  EXPECT_EQ(log.scene.hover_radps, std::sqrt(1.05 * 9.81 / (4.0 * 3.122e-6)));  // the x4 formula, as before
}

TEST_F(RunLogTest, Hex6RunFolderGivesSixRotorsAsSimulated) {
  // A real run folder of the hex6 sine case, written as `xquad run` writes it.
  const Scenario s =
      LoadScenario(std::string(XQUAD_SOURCE_DIR) + "/scenarios/airframes/hex6_sine.yaml", {{"duration_s", "0.5"}});
  CsvWriter csv((dir_ / "timeseries.csv").string());
  const RunResult result = Simulate(s, &csv);
  csv.Close();
  ASSERT_EQ(result.status, RunStatus::kOk);
  WriteJsonFile((dir_ / "summary.json").string(), SummaryJson(s, result));

  const RunLog log = LoadRun(dir_.string());
  const RotorSet rotors = Rotors(s.model);
  ASSERT_EQ(rotors.count, 6);
  ASSERT_EQ(log.scene.rotors.size(), 6u);
  for (int i = 0; i < 6; ++i) {
    SCOPED_TRACE(i);
    EXPECT_EQ(log.scene.rotors[static_cast<size_t>(i)].p_BR_B, rotors[i].p_BR_B);  // JSON numbers round-trip
    EXPECT_EQ(log.scene.rotors[static_cast<size_t>(i)].ccw, rotors[i].spin > 0.0);
  }
  ASSERT_EQ(log.poses.size(), 501u);
  for (const RenderPose& p : log.poses) EXPECT_EQ(p.w_radps.size(), 6u);
  EXPECT_EQ(log.scene.hover_radps, result.hover_speed_radps);  // from metrics, not the x4 formula
  // Dis(0) = 0: the first row hovers, at the mixer's least-squares w² for u1 = m g (a few roundings off).
  EXPECT_NEAR(log.poses[0].w_radps[5], result.hover_speed_radps, 1e-12 * result.hover_speed_radps);
  EXPECT_TRUE(log.scene.has_point_force);
  EXPECT_EQ(log.scene.offset_m, (std::array<double, 2>{0.0, 0.19}));
  EXPECT_FALSE(log.scene.force_in_body_frame);
}

TEST_F(RunLogTest, TheArrowIsTheFirstPointForceOfTheList) {
  const char* const kRotors = R"("rotors": [{"position_m": [0.27, 0, 0], "spin": "ccw"},
      {"position_m": [0, 0.27, 0], "spin": "cw"}, {"position_m": [-0.27, 0, 0], "spin": "ccw"},
      {"position_m": [0, -0.27, 0], "spin": "cw"}])";
  WriteSummary(std::string("{") + kRotors + R"(, "scenario": {"model": {"arm_m": 0.27}, "disturbances": [
      {"type": "torque"}, {"type": "point_force", "offset_m": [0.1, -0.2], "frame": "body"},
      {"type": "point_force", "offset_m": [0.3, 0.3], "frame": "world"}]}})");
  WriteCsv(
      "t_s,roll_rad,pitch_rad,yaw_rad,x_m,y_m,z_m,w1_radps,w2_radps,w3_radps,w4_radps,dist_torque_Nm,dist_N,dist2_N\n"
      "0,0,0,0,0,0,0,900,900,900,900,0.5,0.1,0.3\n");
  const RunLog log = LoadRun(dir_.string());
  EXPECT_EQ(log.scene.rotors[1].p_BR_B, Eigen::Vector3d(0, 0.27, 0));
  EXPECT_FALSE(log.scene.rotors[1].ccw);
  EXPECT_TRUE(log.scene.has_point_force);
  EXPECT_EQ(log.scene.offset_m, (std::array<double, 2>{0.1, -0.2}));
  EXPECT_TRUE(log.scene.force_in_body_frame);
  EXPECT_EQ(log.poses[0].dist_N, 0.1);
  EXPECT_EQ(log.scene.hover_radps, 900.0);  // no hover speed in the summary: the first row's mean speed

  // Only a torque: no arrow, and no dist_N column needed.
  WriteSummary(std::string("{") + kRotors + R"(, "scenario": {"model": {}, "disturbances": [{"type": "torque"}]}})");
  WriteCsv(
      "t_s,roll_rad,pitch_rad,yaw_rad,x_m,y_m,z_m,w1_radps,w2_radps,w3_radps,w4_radps,dist_torque_Nm\n"
      "0,0,0,0,0,0,0,900,900,900,900,0.5\n");
  EXPECT_FALSE(LoadRun(dir_.string()).scene.has_point_force);
}

TEST_F(RunLogTest, BadRotorsAreLocatedByFileAndKey) {
  const std::string json = (dir_ / "summary.json").string();
  const std::string csv = (dir_ / "timeseries.csv").string();
  WriteCsv(
      "t_s,roll_rad,pitch_rad,yaw_rad,x_m,y_m,z_m,w1_radps,w2_radps,w3_radps,w4_radps,w5_radps,dist_N\n"
      "0,0,0,0,0,0,0,900,900,900,900,900,0\n");
  WriteSummary(R"({"rotors": [{"position_m": [0.2, 0, 0], "spin": "ccw"}, {"spin": "cw"}],
                   "scenario": {"model": {}, "disturbance": {"offset_m": [0, 0.19]}}})");
  EXPECT_EQ(LoadError(), "error: " + json + ": rotors.1.position_m: missing");
  WriteSummary(R"({"rotors": [{"position_m": [0.2, 0, 0], "spin": "up"}], "scenario": {"model": {}}})");
  EXPECT_EQ(LoadError(), "error: " + json + ": rotors.0.spin: want ccw or cw");
  WriteSummary(R"({"scenario": {"model": {"arm_m": 0.27}, "disturbances": [{"type": "point_force"}]}})");
  EXPECT_EQ(LoadError(), "error: " + json + ": scenario.disturbances.0.offset_m: missing");
  // Six rotors in the summary, five speeds in the log; four in the summary, a fifth speed in the log.
  std::string six = R"({"rotors": [)";
  for (int i = 0; i < 6; ++i) six += std::string(i ? "," : "") + R"({"position_m": [0.2, 0, 0], "spin": "ccw"})";
  WriteSummary(six + R"(], "scenario": {"model": {}, "disturbance": {"offset_m": [0, 0.19]}}})");
  EXPECT_EQ(LoadError(), "error: " + csv + ": missing column 'w6_radps'");
  WriteSummary(R"({"scenario": {"model": {"arm_m": 0.27}, "disturbance": {"offset_m": [0, 0.19]}}})");
  EXPECT_EQ(LoadError(), "error: " + csv + ": column 'w5_radps', but summary.json has 4 rotors");
}

}  // namespace
}  // namespace xquad
