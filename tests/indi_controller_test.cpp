#include "control/indi_controller.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>

#include "config/input_error.h"
#include "scenario/scenario.h"
#include "sim/simulation.h"
#include "test_support.h"

namespace xquad {
namespace {

using test::PaperScenario;
using test::RecordingSink;

// Table 1 and Table 2 (roll): the linear loop's numbers.
constexpr double kIxx = 0.012, kKp = 0.097, kKd = 0.036;
constexpr double kFilterHz = 50.0;

// Largest |value| of column `name` over a run, for relative tolerances.
double MaxAbs(const RecordingSink& s, const std::string& name) {
  double m = 0.0;
  for (size_t k = 0; k < s.values.size(); ++k) m = std::max(m, std::abs(s.At(k, name)));
  return m;
}

// Torque AFC computes τ_PD − (I·LPF(α) − LPF(τ_applied)); INDI computes LPF(τ_model) + I·(τ_PD/I − LPF(α)).
// With the motor model equal to the plant's motor (same τ, same hover start, same commands), τ_model is
// τ_applied bit for bit, so the two differ only in the order of three additions and one division-then-
// multiplication: a few ulps (1e-16 relative) per step. The loop is stable, so those differences are damped, not
// amplified; even summed without damping over the 5000 steps they stay below 5000·4·1e-16 = 2e-12. 1e-9
// relative to each signal's largest value is far above that and far below any difference of method.
TEST(Indi, RollPitchWithMatchedMotorModelEqualsTorqueAfcAtGainOne) {
  const std::vector<Override> base = {{"duration_s", "5"}, {"model.tau_motor_s", "0.03"}};
  std::vector<Override> indi = base, afc = base;
  indi.insert(indi.end(), {{"controller.type", "indi"},
                           {"controller.indi.axes", "[roll, pitch]"},
                           {"controller.indi.filter_hz", "50"}});  // tau_motor_s: the airframe's 0.03
  afc.insert(afc.end(), {{"controller.type", "pd_afc"},
                         {"controller.afc.form", "torque"},
                         {"controller.afc.gain", "1"},
                         {"controller.afc.filter_hz", "50"}});
  RecordingSink si, sa;
  const RunResult ri = Simulate(PaperScenario("sine", indi), &si);
  const RunResult ra = Simulate(PaperScenario("sine", afc), &sa);
  ASSERT_EQ(ri.status, RunStatus::kOk);
  ASSERT_EQ(si.values.size(), sa.values.size());
  for (const char* col : {"roll_rad", "pitch_rad", "yaw_rad", "p_radps", "q_radps", "r_radps", "w1_radps", "w2_radps",
                          "w3_radps", "w4_radps", "tau_x_cmd_Nm", "tau_y_cmd_Nm"}) {
    const double scale = MaxAbs(sa, col);
    for (size_t k = 0; k < si.values.size(); ++k) {
      ASSERT_NEAR(si.At(k, col), sa.At(k, col), 1e-9 * scale) << col << " at step " << k;
    }
  }
  EXPECT_NEAR(ri.roll.max_abs_error_rad, ra.roll.max_abs_error_rad, 1e-9 * ra.roll.max_abs_error_rad);
}

// The linearised roll loop with the plant's motor lag Gp = 1/(1 + τp s), INDI's model Gm = 1/(1 + τm s) and
// the filter F = 1/(1 + s/ω_f): the command is τ_c = F·Gm·τ_c + τ_PD − F·I·α with I·α = Gp·τ_c, so
//   I s² (1 − F Gm + F Gp) + Gp (kp + kd s) = 0, i.e., cleared of denominators,
//   I s² [(1+τm s)(1+τp s)(1+s/ω_f) − (1+τp s) + (1+τm s)] + (kp + kd s)(1+τm s)(1+s/ω_f) = 0.
// τm = τp reduces it to I s² (1 + τp s) + kp + kd s = 0 — torque AFC's loop whatever τp (it reads the applied
// speeds, so its estimate needs no model).
std::complex<double> PredictedRollPole(double tau_plant_s, double tau_model_s) {
  const double wf = 2.0 * M_PI * kFilterHz;
  const std::vector<double> A = test::PolyMul(test::PolyMul({1.0, tau_model_s}, {1.0, tau_plant_s}), {1.0, 1.0 / wf});
  const std::vector<double> B = test::PolyAdd(test::PolyAdd(A, {-1.0, -tau_plant_s}), {1.0, tau_model_s});
  const std::vector<double> D =
      test::PolyAdd(test::PolyMul({0.0, 0.0, kIxx}, B),
                    test::PolyMul(test::PolyMul({kKp, kKd}, {1.0, tau_model_s}), {1.0, 1.0 / wf}));
  return test::DominantComplexRoot(test::PolynomialRoots(D));
}

// The dominant roll mode of a run from roll 0.01 rad, no disturbance, rigid plant, plant motor lag 0.03 s.
test::DampedMode MeasuredRollMode(const std::vector<Override>& controller) {
  std::vector<Override> sets = {{"physics.plant", "rigid"},
                                {"disturbance.waveform", "none"},
                                {"initial.roll_rad", "0.01"},
                                {"duration_s", "8"},
                                {"model.tau_motor_s", "0.03"}};
  sets.insert(sets.end(), controller.begin(), controller.end());
  RecordingSink sink;
  EXPECT_EQ(Simulate(PaperScenario("constant", sets), &sink).status, RunStatus::kOk);
  std::vector<double> t, roll;
  for (const LogRow& r : sink.rows) {
    t.push_back(r.t_s);
    roll.push_back(r.attitude.roll_rad);
  }
  // From 1 s on: the fast poles (the slowest, -12.4/s at τm = 0.045 s) have decayed by e^-12.
  return test::MeasureDampedMode(t, roll, 1.0, 8.0);
}

// Tolerances: the discrete loop differs from the continuous one by the rate difference (α lags by dt/2) and
// the held command (dt/2): one step of delay, a phase of ω·dt = 2.6e-3 rad at the mode, which moves ω_d and σ by
// that order relative (1e-3 of 2.6 rad/s); 0.5% on ω_d and 3% on σ (measured from extrema 1e-4 rad deep, each
// sampled within (ω dt)²/2 = 3e-6 relative) cover it. The mismatches move ω_d by −3.4% and +3.7%: seven times
// the tolerance, so a wrong motor model is seen, in the direction the linear loop predicts.
TEST(Indi, MotorModelMismatchMovesTheRollModeAsTheLinearLoopPredicts) {
  const double matched_w = PredictedRollPole(0.03, 0.03).imag();
  for (const char* tau_model : {"0.015", "0.03", "0.045"}) {
    const std::complex<double> pole = PredictedRollPole(0.03, std::stod(tau_model));
    const test::DampedMode m = MeasuredRollMode({{"controller.type", "indi"},
                                                 {"controller.indi.axes", "[roll, pitch]"},
                                                 {"controller.indi.tau_motor_s", tau_model}});
    std::cout << "tau_model " << tau_model << " s: omega_d " << m.omega_d_radps << " (linear " << pole.imag()
              << ") rad/s, sigma " << m.sigma_per_s << " (linear " << -pole.real() << ") 1/s\n";
    EXPECT_NEAR(m.omega_d_radps, pole.imag(), 0.005 * pole.imag()) << "tau_model " << tau_model;
    EXPECT_NEAR(m.sigma_per_s, -pole.real(), 0.03 * -pole.real()) << "tau_model " << tau_model;
    if (std::string(tau_model) != "0.03") {
      EXPECT_GT(std::abs(pole.imag() - matched_w), 6.0 * 0.005 * matched_w) << "the prediction must differ";
    }
  }
  // Torque AFC has no motor model: the matched loop, whatever the plant's lag.
  const test::DampedMode afc = MeasuredRollMode({{"controller.type", "pd_afc"}, {"controller.afc.form", "torque"}});
  EXPECT_NEAR(afc.omega_d_radps, matched_w, 0.005 * matched_w);
  EXPECT_NEAR(afc.sigma_per_s, -PredictedRollPole(0.03, 0.03).real(), 0.03 * -PredictedRollPole(0.03, 0.03).real());
}

TEST(Indi, MotorModelDefaultsToTheAirframesLag) {
  const Scenario s = PaperScenario("constant", {{"controller.type", "indi"}, {"model.tau_motor_s", "0.02"}});
  EXPECT_EQ(test::Resolved(s)["controller"]["indi"]["tau_motor_s"], 0.02);
}

TEST(Indi, BadKeysExitWithTheKeyNamed) {
  for (const auto& [key, value] :
       std::vector<std::pair<std::string, std::string>>{{"controller.indi.filter_hz", "-1"},
                                                        {"controller.indi.tau_motor_s", "-0.1"},
                                                        {"controller.indi.axes", "[roll, roll]"},
                                                        {"controller.indi.axes", "[rol]"}}) {
    try {
      PaperScenario("constant", {{"controller.type", "indi"}, {key, value}});
      ADD_FAILURE() << key << "=" << value << " accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("controller.indi."), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace xquad
