#include "control/pid_controller.h"

#include <gtest/gtest.h>

#include <cmath>

#include "scenario/scenario.h"
#include "sim/simulation.h"
#include "test_support.h"

namespace xquad {
namespace {

using test::PaperScenario;
using test::RecordingSink;

// The paper's constant case under PID (roll ki 0.05): the integrator removes the constant disturbance torque,
// so the steady error goes to zero. Linear loop: I s³ + kd s² + kp s + ki = 0, I = 0.012, kd = 0.036,
// kp = 0.097; its slowest root σ (a real one near −0.63/s, found here) sets how fast: after the first 5 s
// (large-angle transient, |e| < 0.5 rad) the error is below 0.5·e^{σ (t − 5)}. The steady-state metric is the
// mean of the last second of a 40 s run: bound 0.5·e^{σ·34} (1e-9), plus 1e-12 of rounding.
TEST(Pid, ConstantCaseSteadyErrorGoesToZero) {
  const std::vector<std::complex<double>> roots = test::PolynomialRoots({0.05, 0.097, 0.036, 0.012});
  double slowest = -1e9;
  for (const auto& r : roots) {
    if (std::abs(r.imag()) < 1e-12) slowest = std::max(slowest, r.real());
  }
  ASSERT_LT(slowest, 0.0);
  const RunResult r = Simulate(
      PaperScenario("constant", {{"controller.type", "pid"}, {"physics.plant", "rigid"}, {"duration_s", "40"}}),
      nullptr);
  ASSERT_EQ(r.status, RunStatus::kOk);
  const double bound = 0.5 * std::exp(slowest * 34.0) + 1e-12;
  EXPECT_LT(std::abs(*r.roll.steady_state_error_rad), bound);
  // PD alone holds 0.366 rad there: the integral is what removes it.
  const RunResult pd = Simulate(PaperScenario("constant", {{"physics.plant", "rigid"}, {"duration_s", "40"}}), nullptr);
  EXPECT_GT(std::abs(*pd.roll.steady_state_error_rad), 0.3);
}

// A 3 s pulse of three times the paper's force with the rotors limited to 930 rad/s (2.4% above hover): the
// mixer saturates during the pulse. With anti_windup freeze the integral torque does not move on any update that
// follows a saturated one (bit for bit), so after the pulse it holds less and the overshoot is smaller than
// with none (which keeps integrating while the torque cannot follow).
TEST(Pid, IntegratorDoesNotWindUpWhileRotorsSaturate) {
  auto run = [](const char* anti_windup, RecordingSink* sink) {
    return Simulate(PaperScenario("constant", {{"controller.type", "pid"},
                                               {"controller.pid.anti_windup", anti_windup},
                                               {"physics.plant", "rigid"},
                                               {"disturbance.waveform", "pulse"},
                                               {"disturbance.amplitude_N", "0.6"},
                                               {"disturbance.start_s", "0.5"},
                                               {"disturbance.length_s", "3"},
                                               {"model.w_max_radps", "930"},
                                               {"duration_s", "12"}}),
                    sink);
  };
  RecordingSink freeze, none;
  const RunResult rf = run("freeze", &freeze);
  const RunResult rn = run("none", &none);
  ASSERT_GT(rf.saturated_steps, 100);  // the case does saturate
  long long frozen_updates = 0;
  for (size_t k = 1; k < freeze.values.size(); ++k) {
    if (freeze.At(k - 1, "saturated") == 1.0) {
      ASSERT_EQ(freeze.At(k, "i_x_Nm"), freeze.At(k - 1, "i_x_Nm"))
          << "integrated after a saturated update, step " << k;
      ++frozen_updates;
    }
  }
  EXPECT_GT(frozen_updates, 100);
  const size_t pulse_end = 3500;  // t = 3.5 s
  EXPECT_LT(std::abs(freeze.At(pulse_end, "i_x_Nm")), std::abs(none.At(pulse_end, "i_x_Nm")));
  double over_f = 0.0, over_n = 0.0;
  for (size_t k = pulse_end; k < freeze.rows.size(); ++k) over_f = std::max(over_f, freeze.rows[k].attitude.roll_rad);
  for (size_t k = pulse_end; k < none.rows.size(); ++k) over_n = std::max(over_n, none.rows[k].attitude.roll_rad);
  EXPECT_LT(over_f, over_n);
  EXPECT_EQ(rn.status, RunStatus::kOk);
}

}  // namespace
}  // namespace xquad
