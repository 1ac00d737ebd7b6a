// The HUD's text for a logged row, read back from a run folder the way `xquad render` reads it: the time, the
// angles in rad and degrees, the disturbance, the controller and plant, the ghost, the arrow scales.

#include "render/hud_text.h"

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace xquad {
namespace {

namespace fs = std::filesystem;

class HudTextTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("hud_text_test_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  RunLog Load(const std::string& summary, const std::string& csv) {
    std::ofstream(dir_ / "summary.json") << summary;
    std::ofstream(dir_ / "timeseries.csv") << csv;
    return LoadRun(dir_.string());
  }
  fs::path dir_;
};

constexpr const char* kHeader = "t_s,roll_rad,pitch_rad,yaw_rad,x_m,y_m,z_m,w1_radps,w2_radps,w3_radps,w4_radps";

TEST_F(HudTextTest, SaysTheRowsTimeAnglesDisturbanceAndController) {
  const RunLog log = Load(
      R"({"scenario": {"model": {"arm_m": 0.27}, "physics": {"plant": "bullet"},
          "controller": {"type": "pd_afc", "afc": {"form": "paper", "csens": 0.18}},
          "disturbance": {"offset_m": [0.0, 0.19]}}})",
      std::string(kHeader) + ",dist_N\n0,0,0,0,0,0,0,900,900,900,900,0\n" +
          "1.25,0.1,-0.2,3,1,-2,0.5,900,900,900,900,0.1234\n");
  const HudText text = HudTextOf(log, 1, nullptr);
  // 0.1 rad = 5.73°, -0.2 rad = -11.46°, 3 rad = 171.89°: one decimal of degrees, three of rad.
  EXPECT_EQ(text.left,
            (std::vector<std::string>{"t = 1.25 s", "roll  +0.100 rad (+5.7\u00b0)", "pitch -0.200 rad (-11.5\u00b0)",
                                      "yaw   +3.000 rad (+171.9\u00b0)", "Dis   +0.123 N"}));
  EXPECT_EQ(text.right,
            (std::vector<std::string>{"pd_afc (paper, Csens 0.18)", "bullet plant", "x y z  +1.00 -2.00 +0.50 m"}));
  // The largest force, 0.1234 N, is drawn at 1 m per N (0.12 m, under the 0.3 m limit).
  EXPECT_EQ(text.bottom, "force arrow 1 m per N");
}

TEST_F(HudTextTest, NoNegativeZeroAndTheGhostIsNamed) {
  const RunLog log = Load(
      R"({"scenario": {"model": {"arm_m": 0.27}, "physics": {"plant": "rigid"}, "controller": {"type": "pd"},
          "disturbance": {"offset_m": [0.0, 0.19]}}})",
      std::string(kHeader) + ",dist_N\n0,-0.0004,0.0004,-0.0004999,0,0,0,900,900,900,900,-0.0004\n");
  RunLog ghost = log;
  ghost.controller = "position around indi";
  ghost.plant = "bullet";
  const HudText text = HudTextOf(log, 0, &ghost);
  // Below half the last digit shown (5e-4) a value prints as +0.000, not -0.000.
  EXPECT_EQ(text.left[1], "roll  +0.000 rad (+0.0\u00b0)");
  EXPECT_EQ(text.left[2], "pitch +0.000 rad (+0.0\u00b0)");
  EXPECT_EQ(text.left[3], "yaw   +0.000 rad (+0.0\u00b0)");
  EXPECT_EQ(text.left[4], "Dis   +0.000 N");
  ASSERT_EQ(text.right.size(), 4u);
  EXPECT_EQ(text.right[0], "pd");
  EXPECT_EQ(text.right[1], "rigid plant");
  EXPECT_EQ(text.right[3], "ghost (purple): position around indi, bullet plant");
}

TEST_F(HudTextTest, ASlungLoadsAngleIsTheRodsFromTheVertical) {
  // Joint 5 cm below B; the sphere 0.5 m from it at 0.3 rad about x (as released), the airframe level.
  const std::string summary = R"({"scenario": {"model": {"arm_m": 0.27}, "disturbances": [{"type": "slung",
      "mass_kg": 0.1, "radius_m": 0.02, "rod_m": 0.5, "attach_m": [0, 0, -0.05], "initial_angle_rad": 0.3}]}})";
  const std::string row = fmt::format("{},{},{}", 0.0, 0.5 * std::sin(0.3), -0.05 - 0.5 * std::cos(0.3));
  const RunLog log = Load(summary, std::string(kHeader) + ",slung_dx_m,slung_dy_m,slung_dz_m\n" +
                                       "0,0,0,0,0,0,0,900,900,900,900," + row + "\n");
  // 0.3 rad = 17.19°.
  EXPECT_EQ(HudTextOf(log, 0, nullptr).left.back(), "slung 0.300 rad (17.2\u00b0) from vertical");
  // The airframe rolled 0.3 rad the same way puts the joint at R_x(0.3)·(0, 0, -0.05) = 0.05 (0, sin 0.3, -cos 0.3),
  // on the line from B to a sphere at 0.5 (0, sin 0.3, -cos 0.3): the rod is still 0.3 rad from the vertical (an
  // unturned joint would make it 0.333 rad).
  RunLog rolled = log;
  rolled.poses[0].attitude.roll_rad = 0.3;
  rolled.poses[0].p_BS_W = Eigen::Vector3d(0.0, 0.5 * std::sin(0.3), -0.5 * std::cos(0.3));
  EXPECT_EQ(HudTextOf(rolled, 0, nullptr).left.back(), "slung 0.300 rad (17.2\u00b0) from vertical");
}

TEST_F(HudTextTest, NoPointForceNoDisLineAndNoScale) {
  const RunLog log = Load(R"({"scenario": {"model": {"arm_m": 0.27}, "disturbances": [{"type": "torque"}]}})",
                          std::string(kHeader) + "\n0,0,0,0,0,0,0,900,900,900,900\n");
  const HudText text = HudTextOf(log, 0, nullptr);
  EXPECT_EQ(text.left.size(), 4u);  // time and the three angles
  EXPECT_EQ(text.right[0], "?");    // a summary that names no controller
  EXPECT_EQ(text.bottom, "");
}

}  // namespace
}  // namespace xquad
