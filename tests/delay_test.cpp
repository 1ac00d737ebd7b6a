#include "sim/delay.h"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <iostream>

#include "config/input_error.h"
#include "io/summary.h"
#include "scenario/scenario.h"
#include "sim/simulation.h"
#include "test_support.h"

namespace xquad {
namespace {

using test::PaperScenario;
using test::Speeds;

TEST(CommandDelay, HoldsEachCommandForItsSteps) {
  CommandDelay d(3, Speeds({1.0, 1.0, 1.0, 1.0}));
  EXPECT_EQ(d.steps(), 3);
  for (int k = 0; k < 3; ++k) EXPECT_EQ(d.Push(Speeds({10.0 + k, 0.0, 0.0, 0.0}))[0], 1.0) << k;  // the initial
  for (int k = 3; k < 10; ++k) EXPECT_EQ(d.Push(Speeds({10.0 + k, 0.0, 0.0, 0.0}))[0], 10.0 + k - 3) << k;
  CommandDelay none(0, Speeds({1.0, 1.0, 1.0, 1.0}));
  EXPECT_EQ(none.Push(Speeds({5.0, 6.0, 7.0, 8.0})), Speeds({5.0, 6.0, 7.0, 8.0}));
}

TEST(CommandDelay, RoundsToWholeStepsAndRecordsThemInTheSummary) {
  const Scenario s = PaperScenario("constant", {{"duration_s", "0.1"}, {"controller.delay_s", "0.0104"}});
  EXPECT_EQ(DelaySteps(s), 10);
  const RunResult r = Simulate(s, nullptr);
  const auto j = SummaryJson(s, r);
  EXPECT_EQ(j["controller_delay_steps"], 10);
  EXPECT_EQ(j["controller_delay_s"], 10 * 0.001);
  EXPECT_EQ(j["scenario"]["controller"]["delay_s"], 0.0104);
  EXPECT_THROW(PaperScenario("constant", {{"controller.delay_s", "-0.01"}}), InputError);
  EXPECT_THROW(PaperScenario("constant", {{"controller.delay_s", "2000"}}), InputError);  // 2e6 steps
}

// The PD roll loop with a transport delay τ: L(s) = (kp + kd s) e^{−sτ} / (I s²), I = 0.012, kp = 0.097,
// kd = 0.036. |L(jω)| = 1 at ω_c⁴ I² = kp² + kd² ω_c² (ω_c = 3.708 rad/s); phase margin atan(kd ω_c / kp) =
// 54.0°, so the delay margin is τ* = PM / ω_c = 0.254 s.
struct DelayMargin {
  double omega_c_radps, tau_star_s;
  double dsigma_dtau;  // d Re(s)/dτ of the crossing root at τ*, per second of delay [1/s²]
};

DelayMargin PdRollDelayMargin() {
  const double I = 0.012, kp = 0.097, kd = 0.036;
  const double w2 = (kd * kd + std::sqrt(kd * kd * kd * kd + 4.0 * I * I * kp * kp)) / (2.0 * I * I);
  const double wc = std::sqrt(w2);
  const double tau = std::atan(kd * wc / kp) / wc;
  // F(s, τ) = I s² + (kp + kd s) e^{−sτ}; ds/dτ = −F_τ / F_s at s = jω_c.
  const std::complex<double> s(0.0, wc);
  const std::complex<double> e = std::exp(-s * tau);
  const std::complex<double> F_tau = -s * (kp + kd * s) * e;
  const std::complex<double> F_s = 2.0 * I * s + (kd - tau * (kp + kd * s)) * e;
  return {wc, tau, (-F_tau / F_s).real()};
}

// Max |roll error| over a 120 s run from roll 0.01 rad, no disturbance, rigid plant (the exact equations; a
// 120 s run is 120 000 RK4 steps, a fraction of a second), with controller.delay_s = τ.
bool Grows(double tau_s) {
  const RunResult r = Simulate(PaperScenario("constant", {{"physics.plant", "rigid"},
                                                          {"disturbance.waveform", "none"},
                                                          {"initial.roll_rad", "0.01"},
                                                          {"duration_s", "120"},
                                                          {"controller.delay_s", std::to_string(tau_s)}}),
                               nullptr);
  return r.status == RunStatus::kDiverged || r.roll.max_abs_error_rad > 0.1;
}

TEST(DelayMargin, ClosedFormOfThePdRollLoop) {
  const DelayMargin m = PdRollDelayMargin();
  EXPECT_NEAR(m.omega_c_radps, 3.708, 5e-4);  // the stated 4 digits
  EXPECT_NEAR(m.tau_star_s, 0.254, 5e-4);
  EXPECT_GT(m.dsigma_dtau, 0.0);  // more delay, less damping
}

// The bisection finds the smallest delay_s whose run crosses 0.1 rad. Where it lands, against τ*:
//  − the held command of each step adds dt/2 of delay, so the loop turns unstable at delay_s = τ* − dt/2;
//  − delay_s is rounded to whole steps (±dt/2), and the bisection stops at a bracket of dt/2 or less;
//  − run-length bias: just above τ* the mode grows as e^{σt}, σ ≈ σ'·(τ − τ*); from an amplitude c near the
//    initial 0.01 rad it reaches 0.1 rad within T = 120 s only if σ > ln(0.1/c)/T, so the criterion trips
//    b = ln(0.1/c)/(σ' T) above τ*; with c between 0.005 and 0.1 rad, 0 ≤ b ≤ ln(20)/(σ' T).
// So τ* − dt/2 − dt/2 − dt/2 ≤ found ≤ τ* + dt + b: within dt + dt/2 + b of τ*.
TEST(DelayMargin, RunsBelowDecayAboveGrowAndBisectionLandsOnTheClosedForm) {
  const DelayMargin m = PdRollDelayMargin();
  const double dt = 0.001, T = 120.0;
  EXPECT_FALSE(Grows(0.8 * m.tau_star_s));
  EXPECT_TRUE(Grows(1.2 * m.tau_star_s));
  double lo = 0.8 * m.tau_star_s, hi = 1.2 * m.tau_star_s;
  while (hi - lo > dt / 2) {
    const double mid = 0.5 * (lo + hi);
    (Grows(mid) ? hi : lo) = mid;
  }
  const double bias = std::log(20.0) / (m.dsigma_dtau * T);
  EXPECT_GE(hi, m.tau_star_s - 1.5 * dt);
  EXPECT_LE(hi, m.tau_star_s + 1.5 * dt + bias) << "bias " << bias;
  std::cout << "delay margin: bisection " << hi << " s, closed form " << m.tau_star_s << " s, bias bound " << bias
            << " s\n";
}

}  // namespace
}  // namespace xquad
