#include "analysis/floquet.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <complex>
#include <vector>

#include "scenario/scenario.h"
#include "sim/simulation.h"

namespace xquad {
namespace {

// The only use of the step loop's log API in this file: (t_s, roll, pitch, yaw) [s, rad] of every logged step.
std::vector<std::array<double, 4>> RunAndRecord(const Scenario& s) {
  struct Recorder : LogSink {
    std::vector<std::array<double, 4>> rows;
    void Write(const LogRow& r) override {
      rows.push_back({r.t_s, r.attitude.roll_rad, r.attitude.pitch_rad, r.attitude.yaw_rad});
    }
  } recorder;
  const RunResult result = Simulate(s, &recorder);
  EXPECT_EQ(result.status, RunStatus::kOk) << result.message;
  return recorder.rows;
}

// The paper's sine case with pitch seeded at 1e-6 rad (instead of rounding's 1e-16), so that the growth shows
// in 150 s and pitch stays below 1e-4 rad, where the linearisation holds to O(pitch²) ~ 1e-8 relative.
Scenario SeededSine(const std::string& plant, const std::vector<Override>& extra = {}) {
  std::vector<Override> o = {{"physics.plant", plant}, {"initial.pitch_rad", "1e-6"}, {"duration_s", "150"}};
  o.insert(o.end(), extra.begin(), extra.end());
  return LoadScenario(XQUAD_SOURCE_DIR "/scenarios/paper/sine.yaml", o);
}

// Growth rate [1/s] of pitch in a run, from the roll period's stroboscopic samples s_k(j) = pitch(k·T + j·dt).
// Once the fast multipliers (|μ| ≈ 0.02 per period) have died, s_k(j) = R_j ρ^k cos(kα + β_j): one complex pair.
// Its envelope is exact: s_k² - s_{k+1} s_{k-1} = R_j² ρ^{2k} sin²α, so E_k = sqrt(Σ_j (s_k² - s_{k+1} s_{k-1}))
// grows as ρ^k with no beat at the pair's slow rotation (α ≈ 0.055 rad per period, a 143 s beat in |pitch|, which
// biases a fit of the plain |pitch| peaks over any window shorter than that; a real multiplier has no such
// envelope, Compare checks). Least-squares slope of log E_k
// against t over the periods that start at or after from_s.
double MeasuredGrowthRatePerS(const std::vector<std::array<double, 4>>& rows, int period_steps, double from_s) {
  const int periods = static_cast<int>(rows.size()) / period_steps;
  std::vector<double> t, log_e;
  for (int k = 1; k + 1 < periods; ++k) {
    if (rows[k * period_steps][0] < from_s) continue;
    double e2 = 0.0;
    for (int j = 0; j < period_steps; ++j) {
      const double s = rows[k * period_steps + j][2];
      e2 += s * s - rows[(k + 1) * period_steps + j][2] * rows[(k - 1) * period_steps + j][2];
    }
    t.push_back(rows[k * period_steps][0]);
    log_e.push_back(0.5 * std::log(e2));
  }
  const double n = static_cast<double>(t.size());
  double t_mean = 0.0, y_mean = 0.0;
  for (size_t i = 0; i < t.size(); ++i) t_mean += t[i] / n, y_mean += log_e[i] / n;
  double num = 0.0, den = 0.0;
  for (size_t i = 0; i < t.size(); ++i)
    num += (t[i] - t_mean) * (log_e[i] - y_mean), den += (t[i] - t_mean) * (t[i] - t_mean);
  return num / den;
}

// The tolerance on simulated vs predicted growth rate, derived. The step loop holds the PD torques over each step
// (zero-order hold), which to first order in dt is a delay of dt/2: τ(t - dt/2) ≈ τ - (dt/2) τ' with
// τ = -kp·angle - kd·w gives -kp·angle - (kd - kp·dt/2)·w + (kd·dt/2)·w', i.e. on every axis kd → kd - kp·dt/2 and
// I → I - kd·dt/2 (taking angle' = w). Holding Dis(t) too only shifts the forcing in time, which leaves the
// multipliers unchanged. The Floquet rate of that shifted loop minus the nominal one is the first-order
// discretisation error δ. What that estimate leaves out is smaller than δ itself: angle' ≠ w off the roll axis
// (pitch' = cos(roll) q - sin(roll) r, 1 - cos 0.4 = 8% of δ), the O(dt²) rest (δ·Ω·dt ~ 1e-3 δ), RK4's own error
// (O(dt⁴)), the fit (exact for one complex pair; the fast multipliers 0.02^4 ~ 1e-7 after the 10 s skipped) and
// the nonlinearity (pitch ≤ 1e-4 rad: O(1e-8) relative). So the run must lie within 2|δ| of the prediction.
double DiscretisationBoundPerS(const PitchYawLoop& m, double dt_s) {
  PitchYawLoop held = m;
  const double h = dt_s / 2;
  held.Ixx_kgm2 -= m.gains.roll.kd * h;
  held.Iyy_kgm2 -= m.gains.pitch.kd * h;
  held.Izz_kgm2 -= m.gains.yaw.kd * h;
  for (AxisGains* g : {&held.gains.roll, &held.gains.pitch, &held.gains.yaw}) g->kd -= g->kp * h;
  return 2.0 * std::abs(PitchYawFloquet(held).growth_rate_per_s - PitchYawFloquet(m).growth_rate_per_s);
}

// Simulated and predicted growth rate of one seeded run, and the bound they must agree within.
struct Comparison {
  double measured_per_s, predicted_per_s, tolerance_per_s;
};

Comparison Compare(const Scenario& s) {
  const std::vector<std::array<double, 4>> rows = RunAndRecord(s);
  const PitchYawLoop m = PitchYawLoopOf(s);
  const int period_steps = static_cast<int>(std::lround(1.0 / (m.frequency_Hz * s.physics.dt_s)));
  const FloquetResult f = PitchYawFloquet(m);
  // The envelope of MeasuredGrowthRatePerS needs the slowest mode to be a complex pair.
  EXPECT_GT(std::abs(f.multipliers[0].imag()), 1e-3) << "largest multiplier real: the envelope does not apply";
  // From 10 s: the roll transient (rate kd/(2 Ixx) = 1.5 /s) is down by e^-15 and 4 periods have passed.
  return {MeasuredGrowthRatePerS(rows, period_steps, 10.0), f.growth_rate_per_s,
          DiscretisationBoundPerS(m, s.physics.dt_s)};
}

TEST(Floquet, RigidGrowthRateMatchesSimulation) {
  const Comparison c = Compare(SeededSine("rigid"));
  EXPECT_GT(c.predicted_per_s, 0.0);  // the paper's loop is unstable in pitch and yaw
  EXPECT_NEAR(c.measured_per_s, c.predicted_per_s, c.tolerance_per_s);
}

TEST(Floquet, PaperPlantGrowsAtItsOwnRate) {
  // Eq. 10 drops the Euler kinematics, not the instability: seeded, it grows too, at the rate of its own
  // linearisation (Euler rates for body rates), which differs from the rigid body's by far more than the bound.
  const Scenario s = SeededSine("paper");
  const Comparison c = Compare(s);
  EXPECT_NEAR(c.measured_per_s, c.predicted_per_s, c.tolerance_per_s);
  const double rigid_per_s = PitchYawFloquet(PitchYawLoopOf(SeededSine("rigid"))).growth_rate_per_s;
  EXPECT_GT(std::abs(rigid_per_s - c.predicted_per_s), 10.0 * c.tolerance_per_s);
}

TEST(Floquet, YawGainsThatTheMapAdvisesStabilise) {
  // Yaw kp 1.368e-3, kd 1e-2 (10 and 146 times Table 2's; the largest multiplier crosses 1 at kd 4.5e-3 for
  // 0.2 N): predicted and simulated pitch both decay, at the same rate.
  const Comparison c = Compare(SeededSine("rigid", {{"controller.yaw.kp", "1.368e-3"}, {"controller.yaw.kd", "1e-2"}}));
  EXPECT_LT(c.predicted_per_s, 0.0);
  EXPECT_NEAR(c.measured_per_s, c.predicted_per_s, c.tolerance_per_s);
}

TEST(Floquet, WithoutForceMultipliersAreThePdPoles) {
  // No force, no roll: A(t) is constant and Φ(T) = exp(A T), so the multipliers are exp(λ T) for the roots λ of
  // I s² + kd s + kp on pitch and on yaw.
  PitchYawLoop m;
  m.amplitude_N = 0.0;
  const FloquetResult f = PitchYawFloquet(m);
  const auto roots = [&](double I, const AxisGains& g) {
    const std::complex<double> disc = std::sqrt(std::complex<double>(g.kd * g.kd - 4.0 * I * g.kp));
    return std::array<std::complex<double>, 2>{(-g.kd + disc) / (2.0 * I), (-g.kd - disc) / (2.0 * I)};
  };
  for (const auto& pair : {roots(m.Iyy_kgm2, m.gains.pitch), roots(m.Izz_kgm2, m.gains.yaw)}) {
    for (const std::complex<double>& lambda : pair) {
      const std::complex<double> mu = std::exp(lambda * f.period_s);
      double nearest = 1e300;
      for (int i = 0; i < 4; ++i) nearest = std::min(nearest, std::abs(f.multipliers[i] - mu));
      // RK4 at T/20000: (h·|λ|)^4 ~ 1e-14 per unit of |μ|; 1e-10 leaves room for rounding over 20000 steps.
      EXPECT_LT(nearest, 1e-10) << "mu = " << mu;
    }
  }
}

}  // namespace
}  // namespace xquad
