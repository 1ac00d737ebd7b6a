#include "control/position_controller.h"

#include <gtest/gtest.h>

#include <cmath>

#include "config/input_error.h"
#include "scenario/scenario.h"
#include "sim/simulation.h"
#include "test_support.h"

namespace xquad {
namespace {

using test::RecordingSink;

Scenario PulseFree(const std::vector<Override>& sets) {
  return LoadScenario(test::kSourceDir + "/scenarios/pulse/position_pd_free.yaml", sets);
}

// A 1 m step in x (reference.position_m [1, 0, 0]), no disturbance, rigid plant. The outer loop alone is
// ẍ = kp (1 − x) − kd ẋ with kp = 0.25, kd = 1: ω_n = 0.5 rad/s, ζ = 1, x = 1 − (1 + ω_n t) e^{−ω_n t}: no
// overshoot. The inner roll/pitch loop (I θ̈ = KP (θ_des − θ) − KD θ̇, θ_des = a/g, ẍ = g θ) adds a lag; this
// small-angle cascade, integrated here by RK4 at 1 ms, is the prediction. Tolerance 1e-3 m: the run differs from
// it by tan/atan against their arguments at tilts ≤ 0.03 rad (θ²/3 = 3e-4 relative on a 1 m step) and by the
// discrete hold (dt/2 of delay, 1e-3 of the 0.5 rad/s mode's phase).
TEST(Position, StepSettlesWithoutOvershootBeyondTheCascadePrediction) {
  const double kp = 0.25, kd = 1.0, KP = 0.097, KD = 0.036, I = 0.012, g = 9.81, h = 0.001;
  const double T = 30.0;
  RecordingSink sink;
  const RunResult r = Simulate(PulseFree({{"physics.plant", "rigid"},
                                          {"disturbance.waveform", "none"},
                                          {"reference.position_m", "[1, 0, 0]"},
                                          {"duration_s", "30"}}),
                               &sink);
  ASSERT_EQ(r.status, RunStatus::kOk);
  // The linear cascade: state x, v, θ, q.
  auto f = [&](const std::array<double, 4>& s) {
    const double theta_des = (kp * (1.0 - s[0]) - kd * s[1]) / g;
    return std::array<double, 4>{s[1], g * s[2], s[3], (KP * (theta_des - s[2]) - KD * s[3]) / I};
  };
  std::array<double, 4> s{0.0, 0.0, 0.0, 0.0};
  double lin_max = 0.0, sim_max = 0.0;
  for (size_t k = 0; k < sink.rows.size(); ++k) {
    const double x_sim = sink.rows[k].p_WB_W.x();
    ASSERT_NEAR(x_sim, s[0], 1e-3) << "t = " << sink.rows[k].t_s;
    lin_max = std::max(lin_max, s[0]);
    sim_max = std::max(sim_max, x_sim);
    const auto k1 = f(s);
    std::array<double, 4> a{}, b{}, c{};
    for (int i = 0; i < 4; ++i) a[i] = s[i] + h / 2 * k1[i];
    const auto k2 = f(a);
    for (int i = 0; i < 4; ++i) b[i] = s[i] + h / 2 * k2[i];
    const auto k3 = f(b);
    for (int i = 0; i < 4; ++i) c[i] = s[i] + h * k3[i];
    const auto k4 = f(c);
    for (int i = 0; i < 4; ++i) s[i] += h / 6 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
  }
  EXPECT_LE(sim_max - 1.0, std::max(lin_max - 1.0, 0.0) + 1e-3);
  // Settled: the ideal outer loop's remaining error at T, (1 + ω_n T) e^{−ω_n T} = 5e-6, plus the tolerance.
  EXPECT_NEAR(sink.rows.back().p_WB_W.x(), 1.0, (1.0 + 0.5 * T) * std::exp(-0.5 * T) + 1e-3);
  ASSERT_TRUE(r.position_max_error_m.has_value());
  EXPECT_NEAR(*r.position_max_error_m, 1.0, 1e-9);  // the start, 1 m away
}

TEST(Position, NeedsFreeTranslation) { EXPECT_THROW(PulseFree({{"physics.translation", "locked"}}), InputError); }

TEST(Position, InnerIsDecodedByItsRow) {
  const Scenario s = PulseFree({{"controller.inner.type", "pid"}, {"controller.inner.pid.ki", "[0.02, 0.02, 0]"}});
  const auto j = test::Resolved(s)["controller"]["inner"];
  EXPECT_EQ(j["type"], "pid");
  EXPECT_EQ(j["pid"]["ki"][0], 0.02);
  EXPECT_THROW(PulseFree({{"controller.inner.type", "position"}}), InputError);
  EXPECT_THROW(PulseFree({{"controller.inner.pid.ki", "[-1, 0, 0]"}, {"controller.inner.type", "pid"}}), InputError);
  EXPECT_THROW(PulseFree({{"controller.position.max_tilt_rad", "2"}}), InputError);
}

// Yaw 90°: a wanted +y acceleration is "forward" in the yawed frame, so it takes pitch, not roll.
TEST(Position, AttitudeFollowsTheYaw) {
  const AttitudeThrust a = AttitudeForAcceleration(Eigen::Vector3d(0.0, 0.5, 0.0), M_PI / 2, 1.0, 9.81, 0.35);
  EXPECT_NEAR(a.pitch_rad, std::atan2(0.5, 9.81), 1e-12);
  EXPECT_NEAR(a.roll_rad, 0.0, 1e-12);
  const AttitudeThrust b = AttitudeForAcceleration(Eigen::Vector3d(0.0, 0.5, 0.0), 0.0, 1.0, 9.81, 0.35);
  EXPECT_NEAR(b.roll_rad, -std::atan2(0.5, 9.81), 1e-12);  // +y needs a negative roll (thrust tilts left)
}

}  // namespace
}  // namespace xquad
