#include <gtest/gtest.h>

#include <cmath>

#include "config/input_error.h"
#include "model/mixer.h"
#include "scenario/scenario.h"
#include "sim/simulation.h"
#include "test_support.h"

namespace xquad {
namespace {

using test::PaperScenario;
using test::RecordingSink;

constexpr double kIxx = 0.012, kKp = 0.097, kKd = 0.036;

std::vector<Override> FreeRoll(std::vector<Override> more) {
  std::vector<Override> sets = {
      {"physics.plant", "rigid"}, {"disturbance.waveform", "none"}, {"initial.roll_rad", "0.01"}, {"duration_s", "12"}};
  sets.insert(sets.end(), more.begin(), more.end());
  return sets;
}

// PD on a roll inertia 1.2·Ixx the controller does not know about: I' φ̈ = −kp φ − kd φ̇ (single-axis roll is
// exactly linear in the rigid plant), so ω_d = √(kp/(1.2 Ixx) − (kd/(2.4 Ixx))²). The discrete loop holds each
// command over the step: dt/2 of delay, to first order I' s² + (kd + kp·(−dt/2)) s ... i.e. I' → I' − kd dt/2,
// kd → kd − kp dt/2; twice the ω_d that shift gives (3.8e-3 rad/s) is the tolerance. The zero crossings are
// timed to 1e-7 s (linear interpolation of a 1 ms grid on a 2.3 rad/s sinusoid), far inside it.
TEST(PlantScale, RollFrequencyFollowsTheScaledInertia) {
  RecordingSink sink;
  ASSERT_EQ(Simulate(PaperScenario("constant", FreeRoll({{"plant_scale.inertia", "1.2"}})), &sink).status,
            RunStatus::kOk);
  std::vector<double> t, roll;
  for (const LogRow& r : sink.rows) {
    t.push_back(r.t_s);
    roll.push_back(r.attitude.roll_rad);
  }
  const double I = 1.2 * kIxx;
  const double wd = std::sqrt(kKp / I - std::pow(kKd / (2.0 * I), 2));
  const double dt = 0.001, I_h = I - kKd * dt / 2, kd_h = kKd - kKp * dt / 2;
  const double wd_h = std::sqrt(kKp / I_h - std::pow(kd_h / (2.0 * I_h), 2));
  const test::DampedMode m = test::MeasureDampedMode(t, roll, 0.0, 12.0);
  EXPECT_NEAR(m.omega_d_radps, wd, 2.0 * std::abs(wd_h - wd));
  // σ = kd/(2.4 Ixx) likewise, within the same first-order shift (4e-3/s) twice over.
  const double sigma = kKd / (2.0 * I), sigma_h = kd_h / (2.0 * I_h);
  EXPECT_NEAR(m.sigma_per_s, sigma, 2.0 * std::abs(sigma_h - sigma) + 1e-3);
}

// The controller's airframe is `model` unscaled: its inertia and its allocation bit for bit; the plant's is
// scaled. INDI divides its PD torque by the inertia it knows: ν at t = 0 is τ_PD / Ixx with Ixx = 0.012.
TEST(PlantScale, ControllerModelIsUnchanged) {
  const Scenario plain = PaperScenario("constant", FreeRoll({}));
  const Scenario scaled =
      PaperScenario("constant", FreeRoll({{"plant_scale.inertia", "[1.2, 1.1, 1.0]"}, {"plant_scale.mass", "1.3"}}));
  EXPECT_EQ(scaled.model.inertia_kgm2, plain.model.inertia_kgm2);
  EXPECT_EQ(scaled.model.mass_kg, plain.model.mass_kg);
  EXPECT_TRUE((Allocation(scaled.model).array() == Allocation(plain.model).array()).all());
  const Airframe p = PlantAirframe(scaled);
  EXPECT_EQ(p.inertia_kgm2[0], 1.2 * 0.012);
  EXPECT_EQ(p.inertia_kgm2[1], 1.1 * 0.012);
  EXPECT_EQ(p.mass_kg, 1.3 * 1.05);

  Scenario indi = PaperScenario(
      "constant", FreeRoll({{"plant_scale.inertia", "1.2"}, {"controller.type", "indi"}, {"duration_s", "0.01"}}));
  RecordingSink sink;
  Simulate(indi, &sink);
  const double tau_pd = kKp * (0.0 - sink.rows[0].attitude.roll_rad) - kKd * sink.rows[0].w_WB_B.x();
  EXPECT_EQ(sink.At(0, "nu_x_radps2"), tau_pd / 0.012);
}

TEST(PlantScale, OutOfRangeIsAnInputError) {
  for (const char* v : {"0", "-1", "101", "[1, 1]", "[1, 0, 1]"}) {
    EXPECT_THROW(PaperScenario("constant", {{"plant_scale.inertia", v}}), InputError) << v;
  }
  EXPECT_THROW(PaperScenario("constant", {{"plant_scale.mass", "0"}}), InputError);
  EXPECT_THROW(PaperScenario("constant", {{"plant_scale.volume", "1"}}), InputError);
}

}  // namespace
}  // namespace xquad
