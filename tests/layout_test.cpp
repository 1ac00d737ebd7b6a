// Rotor layouts (x4, plus4, hex6, a custom list) against closed forms: hover balances the weight with no torque,
// a roll command rolls the body the right way, the least-squares mixer inverts the allocation, and the paper's
// sine case under PD follows the linear second-order response on each airframe.

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <string>
#include <vector>

#include "model/airframe.h"
#include "model/mixer.h"
#include "plant/bullet_plant.h"
#include "scenario/scenario.h"
#include "sim/simulation.h"
#include "test_support.h"

namespace xquad {
namespace {

constexpr double kEps = 2.220446049250313e-16;  // double's machine epsilon

// A layout under test: its name and the shipped scenario (with overrides) that puts it on an airframe.
struct LayoutCase {
  const char* name;
  int rotor_count;
  const char* scenario;  // under scenarios/
  std::vector<Override> sets;
};

// A rectangular frame, wider than long, as a `rotors:` list: symmetric, so equal speeds give no torque.
const char* const kCustomRotors =
    "[{position_m: [0.20, 0.30, 0.0], spin: ccw}, {position_m: [-0.20, 0.30, 0.0], spin: cw},"
    " {position_m: [-0.20, -0.30, 0.0], spin: ccw}, {position_m: [0.20, -0.30, 0.0], spin: cw}]";

std::vector<LayoutCase> Layouts() {
  return {{"x4", 4, "paper/sine.yaml", {}},
          {"plus4", 4, "airframes/plus4_sine.yaml", {}},
          {"hex6", 6, "airframes/hex6_sine.yaml", {}},
          {"custom", 4, "paper/sine.yaml", {{"model.rotors", kCustomRotors}}}};
}

Scenario Load(const LayoutCase& c, std::vector<Override> more = {}) {
  std::vector<Override> sets = c.sets;
  sets.insert(sets.end(), more.begin(), more.end());
  return LoadScenario(test::kSourceDir + "/scenarios/" + c.scenario, sets);
}

// The largest single-rotor torque term kt·|p|·w² at hover [N m]: the scale of rounding in any torque sum.
double TorqueScaleNm(const Airframe& a) {
  const double w = HoverSpeedRadps(a);
  double s = 0.0;
  for (const Rotor& r : Rotors(a)) s = std::max(s, r.kt_Ns2 * r.p_BR_B.norm() * w * w);
  return s;
}

TEST(Layout, HoverSpeedBalancesTheWeightWithNoTorque) {
  for (const LayoutCase& c : Layouts()) {
    SCOPED_TRACE(c.name);
    const Airframe a = Load(c).model;
    const int n = RotorCount(a);
    ASSERT_EQ(n, c.rotor_count);
    ASSERT_EQ(a.layout == Layout::kCustom, std::string(c.name) == "custom");
    const Wrench w = Allocate(Allocation(a), RotorSpeeds(n, HoverSpeedRadps(a)));
    // Thrust: N·kt·(sqrt(mg/(N kt)))² = m g up to a few roundings of the square root and the sum: 4 N ulp.
    EXPECT_NEAR(w.u1_N, a.mass_kg * a.gravity_mps2, 4.0 * n * kEps * a.mass_kg * a.gravity_mps2);
    // Torques: sums of N terms that cancel by symmetry; each term rounds by an ulp of the largest one.
    const double tol = 4.0 * n * kEps * TorqueScaleNm(a);
    EXPECT_NEAR(w.tau_B.x(), 0.0, tol);
    EXPECT_NEAR(w.tau_B.y(), 0.0, tol);
    EXPECT_NEAR(w.tau_B.z(), 0.0, tol);
  }
}

TEST(Layout, FreeHoverStaysLevelAndInPlace) {
  for (const LayoutCase& c : Layouts()) {
    SCOPED_TRACE(c.name);
    const Scenario s =
        Load(c, {{"duration_s", "2"}, {"physics.translation", "free"}, {"disturbance.waveform", "none"}});
    test::RecordingSink sink;
    const RunResult r = Simulate(s, &sink);
    ASSERT_EQ(r.status, RunStatus::kOk) << r.message;
    ASSERT_EQ(sink.rows.size(), 2001u);
    // Rounding leaves a torque of order N·eps·kt·L·w² ~ 1e-15 N m; even unopposed for 2 s that turns the body by
    // τ t² / (2 I) ~ 2e-13 rad and, through the tilt, moves it by g θ t² / 2 ~ 4e-12 m. 1e-10 leaves 500x margin.
    for (const LogRow& row : sink.rows) {
      EXPECT_LE(std::abs(row.attitude.roll_rad), 1e-10) << "t = " << row.t_s;
      EXPECT_LE(std::abs(row.attitude.pitch_rad), 1e-10) << "t = " << row.t_s;
      EXPECT_LE(std::abs(row.attitude.yaw_rad), 1e-10) << "t = " << row.t_s;
      EXPECT_LE(row.p_WB_W.norm(), 1e-10) << "t = " << row.t_s;
    }
  }
}

// One Bullet step from rest under the mixed speeds of a pure positive roll torque.
void ExpectRollTorqueRollsPositive(const LayoutCase& c) {
  SCOPED_TRACE(c.name);
  const Airframe a = Load(c).model;
  const Mixer mixer(a);
  Wrench cmd;
  cmd.u1_N = a.mass_kg * a.gravity_mps2;
  cmd.tau_B = Eigen::Vector3d(0.01, 0.0, 0.0);
  const MixResult mix = mixer.Mix(cmd);
  ASSERT_FALSE(mix.saturated);
  const Wrench applied = Allocate(mixer.allocation(), mix.w_radps);

  BulletPlant plant(a, Translation::kLocked);
  plant.Reset(RigidState{});
  PlantInput in;
  in.w_radps = mix.w_radps;
  const double dt = 1e-3;
  plant.Step(in, dt);
  const Eigen::Vector3d w = plant.state().w_WB_B;
  // From rest the gyroscopic term is zero, so one (semi-implicit Euler) step gives p = τx dt / Ixx. Bullet sums
  // r × F over N rotors whose torques (~0.7 N m each) cancel down to 0.01 N m: N·eps·0.7/0.01 ~ 1e-13 relative.
  const double alpha_radps2 = w.x() / dt;
  EXPECT_GT(w.x(), 0.0);
  EXPECT_NEAR(alpha_radps2, applied.tau_B.x() / a.inertia_kgm2[0], 1e-10 * applied.tau_B.x() / a.inertia_kgm2[0]);
  EXPECT_NEAR(applied.tau_B.x(), cmd.tau_B.x(), 1e-12 * cmd.tau_B.x());
  // q and r only from rounding: torques ~eps·0.7 N m give rates ~1e-17 rad/s; 1e-12 is 1e-9 of p.
  EXPECT_LE(std::abs(w.y()), 1e-12);
  EXPECT_LE(std::abs(w.z()), 1e-12);
}

TEST(Layout, RollTorqueRollsPlus4TheRightWay) { ExpectRollTorqueRollsPositive(Layouts()[1]); }

TEST(Layout, RollTorqueRollsHex6TheRightWay) { ExpectRollTorqueRollsPositive(Layouts()[2]); }

TEST(Layout, Hex6MixerRoundTripsAllocation) {
  const Airframe a = Load(Layouts()[2]).model;
  const Mixer mixer(a);
  ASSERT_EQ(mixer.rotor_count(), 6);
  Wrench cmd;
  cmd.u1_N = 1.1 * a.mass_kg * a.gravity_mps2;
  cmd.tau_B = Eigen::Vector3d(0.05, -0.04, 0.004);
  const MixResult mix = mixer.Mix(cmd);
  ASSERT_FALSE(mix.saturated);  // inside the feasible set: the least-squares solution is exact
  const Wrench back = Allocate(mixer.allocation(), mix.w_radps);
  // A·Aᵀ(AAᵀ)⁻¹ = I; rounding of w² (sqrt, square) and of the sums is ~12 eps of the largest term (0.7 N m for
  // roll and pitch, kd w² = 0.014 N m for yaw), 2e-13 of the smallest command here: 1e-12 relative holds.
  EXPECT_NEAR(back.u1_N, cmd.u1_N, 1e-12 * cmd.u1_N);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(back.tau_B[k], cmd.tau_B[k], 1e-12 * std::abs(cmd.tau_B[k])) << "axis " << k;
}

// The paper's sine case under PD on airframe `c`: the run ends ok, roll follows the linear closed form.
void ExpectPaperSineHeld(const LayoutCase& c) {
  SCOPED_TRACE(c.name);
  const Scenario s = Load(c);
  test::RecordingSink sink;
  const RunResult r = Simulate(s, &sink);
  ASSERT_EQ(r.status, RunStatus::kOk) << r.message;

  // Linear roll dynamics I φ'' = -kd φ' - kp φ + A L sin(2π f t): steady amplitude A L / |I s² + kd s + kp|,
  // s = j 2π f. The scenario's own numbers: A = 0.2 N, L = 0.19 m, f = 0.4 Hz, Table 2's kp, kd.
  const double I = s.model.inertia_kgm2[0], kp = 0.097, kd = 0.036, A = 0.2, L = 0.19, f = 0.4;
  const std::complex<double> j_w(0.0, 2.0 * M_PI * f);
  const double amp_lin = A * L / std::abs(I * j_w * j_w + kd * j_w + kp);
  double amp = 0.0;
  for (const LogRow& row : sink.rows) {
    if (row.t_s >= 10.0) amp = std::max(amp, std::abs(row.attitude.roll_rad));
  }
  // Tolerance. The transient decays as exp(-kd t / (2 I)): by t = 10 s below 1e-4 of itself (I <= 0.018). The
  // force is vertical at a point that rolls with the body, so its torque is A L sin(2π f t)·cos φ: at most
  // φ²/2 (≤ 0.085 at φ = 0.41) less than the linear model's, never more. Bullet's first-order step (dt = 1 ms
  // against a 2.5 s period) and the transient add well under 1%.
  EXPECT_LE(amp, amp_lin * 1.01);
  EXPECT_GE(amp, amp_lin * (1.0 - amp_lin * amp_lin / 2.0 - 0.01));
  // The disturbance torques body x alone; pitch and yaw move only by rounding (~1e-15 rad).
  EXPECT_LE(r.pitch.max_abs_error_rad, 1e-10);
  EXPECT_LE(r.yaw.max_abs_error_rad, 1e-10);
}

TEST(Layout, Hex6HoldsThePaperSine) { ExpectPaperSineHeld(Layouts()[2]); }

TEST(Layout, Plus4HoldsThePaperSine) { ExpectPaperSineHeld(Layouts()[1]); }

TEST(Layout, X4RotorsSitAtOddMultiplesOf45Degrees) {
  const Airframe a = Load(Layouts()[0]).model;
  const RotorSet rotors = Rotors(a);
  const AllocationMatrix m = Allocation(a);
  ASSERT_EQ(rotors.count, 4);
  for (int i = 0; i < 4; ++i) {
    SCOPED_TRACE(i);
    const double b = (2.0 * i + 1.0) * M_PI / 4.0;
    EXPECT_EQ(rotors[i].p_BR_B.x(), a.arm_m * std::cos(b));
    EXPECT_EQ(rotors[i].p_BR_B.y(), a.arm_m * std::sin(b));
    EXPECT_EQ(rotors[i].p_BR_B.z(), 0.0);
    EXPECT_EQ(rotors[i].spin, i % 2 == 0 ? 1.0 : -1.0);  // 1 and 3 counter-clockwise
    // The allocation's torque rows in the paper's polar form (eq. 9): kt L sin b, -kt L cos b.
    EXPECT_EQ(m(1, i), a.kt_Ns2 * a.arm_m * std::sin(b));
    EXPECT_EQ(m(2, i), -a.kt_Ns2 * a.arm_m * std::cos(b));
  }
}

}  // namespace
}  // namespace xquad
