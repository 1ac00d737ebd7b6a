// The wind entry and the airframe's aerodynamics: drag forces against their formulas, a still body pushed
// downwind, the moment of hub-height drag against r × F through the plant, zero coefficients changing nothing,
// the turbulence axes, and located input errors.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "config/input_error.h"
#include "model/aero.h"
#include "test_support.h"

namespace xquad {
namespace {

using ::testing::HasSubstr;

// The borrowed coefficients of models/tamami2014_aero.yaml, with a hub height large enough to read.
AeroConfig Aero() {
  AeroConfig a;
  a.rotor_drag_kg_per_rad = 1.291e-4;
  a.body_drag_coefficient = 1.0;
  a.body_area_m2 = 0.0206;
  a.hub_height_m = 0.02;
  return a;
}

std::string WindFile(const test::TempDir& dir, const std::string& header, const std::string& wind) {
  return dir.Write("wind.yaml", header + "disturbances:\n  - " + wind + "\n");
}

const std::string kAeroLocked =
    "name: w\nduration_s: 1\nmodel: " + test::kSourceDir + "/models/tamami2014_aero.yaml\ncontroller: {type: pd}\n";

std::string ErrorOf(const std::string& path, const std::vector<Override>& sets) { return test::LoadError(path, sets); }

TEST(Aero, SteadyWindOnAStillBodyGivesTheDragFormulas) {
  const AeroConfig a = Aero();
  const RotorSet rotors = Rotors(Airframe{});
  const RigidState still;
  const RotorSpeeds w = test::Speeds({900.0, 910.0, 905.0, 915.0});
  const Eigen::Vector3d v_wind(2.0, -1.0, 0.5);
  Loads loads;
  const AeroWrench got = AddAeroLoads(a, rotors, still, Eigen::Matrix3d::Identity(), w, v_wind, &loads);
  // Level body, no rotation: every hub sees v_rel = −v_wind; its in-plane part is −(2, −1, 0), so rotor i pushes
  // k_D w_i (2, −1, 0); the body drag −½ρC_dA|v_rel|v_rel = +½ρC_dA|v_wind| v_wind.
  const double sum_w = 900.0 + 910.0 + 905.0 + 915.0;
  const Eigen::Vector3d want = a.rotor_drag_kg_per_rad * sum_w * Eigen::Vector3d(2.0, -1.0, 0.0) +
                               0.5 * 1.225 * 1.0 * 0.0206 * v_wind.norm() * v_wind;
  EXPECT_LT((got.f_W - want).norm(), 1e-14 * want.norm());  // a few roundings of sums of five terms
  EXPECT_EQ(loads.force_count, 5);                          // four hubs and the centre of pressure
  for (int i = 0; i < 4; ++i) EXPECT_EQ(loads.force[static_cast<size_t>(i)].p_B.z(), 0.02);  // at hub height
}

TEST(Aero, WindAlongXPitchesPositive) {
  const AeroConfig a = Aero();
  const RotorSpeeds w(4, 900.0);
  Loads loads;
  const AeroWrench got =
      AddAeroLoads(a, Rotors(Airframe{}), RigidState{}, Eigen::Matrix3d::Identity(), w, {3.0, 0.0, 0.0}, &loads);
  // Each hub at (x_i, y_i, h) carries F = (k_D w 3, 0, 0): r × F = (0, h F, −y_i F); the z-parts cancel.
  const double want = 4.0 * a.hub_height_m * a.rotor_drag_kg_per_rad * 900.0 * 3.0;
  EXPECT_NEAR(got.tau_B.y(), want, 1e-14 * want);
  EXPECT_NEAR(got.tau_B.x(), 0.0, 1e-15);
  EXPECT_NEAR(got.tau_B.z(), 0.0, 1e-15);
}

TEST(Aero, SpinningBodyFeelsHubVelocityAsYawDamping) {
  const AeroConfig a = Aero();
  const Airframe frame;
  RigidState spinning;
  spinning.w_WB_B = Eigen::Vector3d(0.0, 0.0, 2.0);  // r = 2 rad/s, still air
  const RotorSpeeds w(4, 900.0);
  Loads loads;
  const AeroWrench got = AddAeroLoads(a, Rotors(frame), spinning, Eigen::Matrix3d::Identity(), w, {0, 0, 0}, &loads);
  // Hub i moves at ω × p = r (−y_i, x_i, 0), all in plane; the drag −k_D w (that) has the moment
  // −k_D w r (x_i² + y_i²) about z each: −4 k_D w r L² in all, and no net force.
  const double want = -4.0 * a.rotor_drag_kg_per_rad * 900.0 * 2.0 * frame.arm_m * frame.arm_m;
  EXPECT_NEAR(got.tau_B.z(), want, 1e-14 * std::abs(want));
  EXPECT_LT(got.f_W.norm(), 1e-15);
}

TEST(Aero, StillBodyInPlusXWindIsPushedTowardPlusX) {
  const test::TempDir dir;
  const std::string header = "name: w\nduration_s: 0.1\nmodel: " + test::kSourceDir +
                             "/models/tamami2014_aero.yaml\nphysics: {translation: free}\ncontroller: {type: pd}\n";
  test::RecordingSink sink;
  Simulate(LoadScenario(WindFile(dir, header, "{type: wind, mean_mps: [5, 0, 0]}"), {}), &sink);
  const double x = sink.rows.back().p_WB_W.x(), t = sink.rows.back().t_s;
  // At hover in a 5 m/s wind: F = 4 k_D w_hover V + ½ρC_dA V² (rotor and body drag), x = ½ (F/m) t². Over 0.1 s
  // the body reaches 0.25 m/s (5% of the wind, the drag falls by ≤ 5%) and pitches by ~0.02 rad downwind (its
  // tilted thrust adds ~1%): 10% covers both.
  const double F = 4.0 * 1.291e-4 * HoverSpeedRadps(Airframe{}) * 5.0 + 0.5 * 1.225 * 0.0206 * 25.0;
  const double want = 0.5 * F / 1.05 * t * t;
  EXPECT_GT(x, 0.0);
  EXPECT_NEAR(x / want, 1.0, 0.10) << "x = " << x << " m, want " << want << " m";
  EXPECT_GT(sink.At(sink.rows.size() - 1, "aero_fx_N"), 0.0);
}

TEST(Aero, HorizontalWindRollMomentIsRCrossFThroughThePlant) {
  const test::TempDir dir;
  for (const char* plant : {"bullet", "rigid"}) {
    const std::string header = "name: w\nduration_s: 0.002\nmodel: " + test::kSourceDir +
                               "/models/tamami2014_aero.yaml\nphysics: {plant: " + plant +
                               ", translation: locked}\ncontroller: {type: pd}\n";
    test::RecordingSink sink;
    Simulate(LoadScenario(WindFile(dir, header, "{type: wind, mean_mps: [0, 3, 0]}"), {}), &sink);
    // Step 0 from rest, level, zero error: the PD asks no torque, every rotor runs at w_hover. Each hub at
    // (x_i, y_i, h) carries F = (0, k_D w V, 0); r × F has x-part −h k_D w V: the wind toward +y rolls the
    // body negative (its top goes downwind). y-parts x_i F cancel over the symmetric rotors.
    const double w = HoverSpeedRadps(Airframe{});
    const double tau_x = -4.0 * 0.02 * 1.291e-4 * w * 3.0;
    EXPECT_NEAR(sink.At(0, "aero_mx_Nm"), tau_x, 1e-12 * std::abs(tau_x)) << plant;
    EXPECT_NEAR(sink.At(0, "tau_dist_x_Nm"), tau_x, 1e-12 * std::abs(tau_x)) << plant;
    // After one step from rest the body rate is τ_x dt / Ixx (Bullet's explicit velocity update is exact for a
    // constant torque over the step; RK4 too, to second order in the rate): rounding and the thrusts' 1e-16
    // imbalance only.
    EXPECT_NEAR(sink.rows[1].w_WB_B.x(), tau_x * 0.001 / 0.012, 1e-9 * std::abs(tau_x * 0.001 / 0.012)) << plant;
    EXPECT_LT(sink.rows[1].w_WB_B.x(), 0.0) << plant;
  }
}

TEST(Wind, ZeroCoefficientsLeaveEveryOtherColumnBitIdentical) {
  const test::TempDir dir;
  const std::string with_wind =
      "name: w\nduration_s: 15\nmodel: " + test::kSourceDir +
      "/models/tamami2014.yaml\ncontroller: {type: pd}\ndisturbances:\n"
      "  - {type: point_force, waveform: sine, amplitude_N: 0.2, frequency_Hz: 0.4, offset_m: [0.0, 0.190]}\n"
      "  - {type: wind, mean_mps: [1, 3, 0.5], turbulence: {severity: severe, altitude_m: 10},\n"
      "     gust: {amplitude_mps: 2, length_m: 5, start_s: 1}}\n";
  test::RecordingSink plain, windy;
  Simulate(test::PaperScenario("sine"), &plain);
  Simulate(LoadScenario(dir.Write("w.yaml", with_wind), {}), &windy);
  ASSERT_EQ(plain.values.size(), windy.values.size());
  // The wind run's columns are the plain run's plus the wind entry's nine, which all but wind_* are 0 here.
  std::vector<std::string> extra;
  for (const std::string& c : windy.columns)
    if (ColumnIndex(plain.columns, c) < 0) extra.push_back(c);
  EXPECT_EQ(extra, (std::vector<std::string>{"wind_x_mps", "wind_y_mps", "wind_z_mps", "aero_fx_N", "aero_fy_N",
                                             "aero_fz_N", "aero_mx_Nm", "aero_my_Nm", "aero_mz_Nm"}));
  for (size_t c = 0; c < plain.columns.size(); ++c) {
    const int cw = ColumnIndex(windy.columns, plain.columns[c]);
    for (size_t k = 0; k < plain.values.size(); ++k)
      ASSERT_EQ(plain.values[k][c], windy.values[k][static_cast<size_t>(cw)]) << plain.columns[c] << " row " << k;
  }
  EXPECT_NE(windy.At(2000, "wind_y_mps"), 3.0);  // the wind itself did blow, turbulent
}

TEST(Wind, NoWindEntryNoAeroColumns) {
  const std::vector<std::string> c = LogColumns(test::PaperScenario("sine"));
  for (const char* name : {"wind_x_mps", "aero_fx_N", "aero_mx_Nm"}) EXPECT_EQ(ColumnIndex(c, name), -1) << name;
  const std::vector<std::string> w = LogColumns(LoadScenario(test::kSourceDir + "/scenarios/wind/steady.yaml", {}));
  for (const char* name : {"wind_x_mps", "wind_y_mps", "wind_z_mps", "aero_fx_N", "aero_fz_N", "aero_mx_Nm"})
    EXPECT_NE(ColumnIndex(w, name), -1) << name;
}

TEST(Wind, TurbulenceUIsAlongTheMeanWindAndWUp) {
  const test::TempDir dir;
  auto rms_of = [&](const std::string& turbulence) {
    test::RecordingSink sink;
    Simulate(LoadScenario(
                 WindFile(dir, kAeroLocked, "{type: wind, mean_mps: [0, 3, 0], turbulence: " + turbulence + "}"), {}),
             &sink);
    Eigen::Vector3d ms(0.0, 0.0, 0.0);
    for (size_t k = 0; k < sink.rows.size(); ++k) {
      const Eigen::Vector3d d(sink.At(k, "wind_x_mps"), sink.At(k, "wind_y_mps") - 3.0, sink.At(k, "wind_z_mps"));
      ms += d.cwiseAbs2();
    }
    return ms;
  };
  // u only: the mean wind blows along world +y, so only wind_y moves; v only: to u's left, world −x; w: up.
  const Eigen::Vector3d u = rms_of("{sigma_mps: [1, 0, 0], length_m: [3, 3, 3]}");
  EXPECT_GT(u.y(), 0.0);
  EXPECT_EQ(u.x(), 0.0);
  EXPECT_EQ(u.z(), 0.0);
  const Eigen::Vector3d v = rms_of("{sigma_mps: [0, 1, 0], length_m: [3, 3, 3]}");
  EXPECT_GT(v.x(), 0.0);
  EXPECT_LT(v.y(), 1e-20 * v.x());  // rounding of a cos(90°) that is not exactly 0
  EXPECT_EQ(v.z(), 0.0);
  const Eigen::Vector3d w = rms_of("{sigma_mps: [0, 0, 1], length_m: [3, 3, 3]}");
  EXPECT_GT(w.z(), 0.0);
  EXPECT_EQ(w.x() + w.y(), 0.0);
}

TEST(Wind, BadKeysRangesAndCombinationsNameTheKey) {
  const test::TempDir dir;
  const std::string path = WindFile(dir, kAeroLocked, "{type: wind, mean_mps: [0, 3, 0]}");
  const std::string t = "disturbances.0.turbulence";
  const std::vector<std::pair<std::vector<Override>, std::string>> cases = {
      {{{t, "{altitude_m: 10}"}}, t + ": give the intensity"},
      {{{t, "{severity: light, w20_mps: 5, altitude_m: 10}"}}, t + ".w20_mps: give one of severity, w20_mps"},
      {{{t, "{severity: extreme, altitude_m: 10}"}}, t + ".severity: expected one of light, moderate, severe"},
      {{{t, "{severity: light}"}}, t + ": missing altitude_m"},
      {{{t, "{severity: light, altitude_m: 2}"}}, t + ".altitude_m: must lie in [3.048, 304.8]"},
      {{{t, "{severity: light, altitude_m: 400}"}}, t + ".altitude_m: must lie in"},
      {{{t, "{w20_mps: 0, altitude_m: 10}"}}, t + ".w20_mps: must be > 0"},
      {{{t, "{sigma_mps: [1, 1, 1], length_m: [1, 1, 1], altitude_m: 10}"}}, t + ".altitude_m: not used"},
      {{{t, "{sigma_mps: [1, 1, 1], length_m: [1, 0, 1]}"}}, t + ".length_m: each must be > 0"},
      {{{t, "{sigma_mps: [1, -1, 1], length_m: [1, 1, 1]}"}}, t + ".sigma_mps: each must be >= 0"},
      {{{t, "{severity: light, altitude_m: 10, airspeed_mps: 0}"}}, t + ".airspeed_mps: must be > 0"},
      {{{t, "{severity: light, altitude_m: 10, min_airspeed_mps: -1}"}}, t + ".min_airspeed_mps: must be > 0"},
      {{{t, "{severity: light, altitude_m: 10, scale: 2}"}}, t + ".scale: unknown key"},
      {{{"disturbances.0.turbulance", "{}"}}, "disturbances.0.turbulance: unknown key (did you mean 'turbulence'?)"},
      {{{"disturbances.0.gust", "{length_m: 0}"}}, "disturbances.0.gust.length_m: must be > 0"},
      {{{"disturbances.0.gust", "{direction: [1, 1, 0]}"}}, "disturbances.0.gust.direction: must be a unit vector"},
      {{{"disturbances.0.gust", "{start_s: -1}"}}, "disturbances.0.gust.start_s: must be >= 0"},
      {{{"disturbances.0.mean_mps", "[1, 2]"}}, "disturbances.0.mean_mps: expected a list of 3 numbers"},
      {{{"model.aero.rotor_drag_kg_per_rad", "-1"}}, "model.aero.rotor_drag_kg_per_rad: must be >= 0"},
      {{{"model.aero.air_density_kg_per_m3", "0"}}, "model.aero.air_density_kg_per_m3: must be > 0"},
  };
  for (const auto& [sets, want] : cases) EXPECT_THAT(ErrorOf(path, sets), HasSubstr(want)) << want;
  EXPECT_EQ(ErrorOf(path, {{t, "{severity: severe, altitude_m: 304.8}"}}), "no error");
}

TEST(Wind, ResolvedScenarioWritesBackOnlyTheKeysGiven) {
  const Scenario s = LoadScenario(test::kSourceDir + "/scenarios/wind/dryden_light.yaml", {});
  const auto j = test::Resolved(s)["disturbances"][0];
  EXPECT_EQ(j["type"], "wind");
  EXPECT_EQ(j["turbulence"].size(), 2u);
  EXPECT_EQ(j["turbulence"]["severity"], "light");
  EXPECT_EQ(test::Resolved(s)["model"]["aero"]["hub_height_m"], 0.02);
}

}  // namespace
}  // namespace xquad
