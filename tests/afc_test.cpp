#include "control/afc.h"

#include <gtest/gtest.h>

#include <cmath>

#include "config/input_error.h"
#include "scenario/scenario.h"
#include "sim/simulation.h"
#include "test_support.h"

namespace xquad {
namespace {

using test::Resolved;
using test::RowSpeeds;
using test::Speeds;

using test::PaperScenario;
using test::RecordingSink;

// Every logged quantity of two runs, compared with ==: bit for bit (±0 aside, which no state carries).
void ExpectSameRuns(const Scenario& a, const Scenario& b) {
  RecordingSink sa, sb;
  const RunResult ra = Simulate(a, &sa);
  const RunResult rb = Simulate(b, &sb);
  ASSERT_EQ(sa.rows.size(), sb.rows.size());
  for (size_t k = 0; k < sa.rows.size(); ++k) {
    const LogRow& x = sa.rows[k];
    const LogRow& y = sb.rows[k];
    ASSERT_EQ(x.attitude.roll_rad, y.attitude.roll_rad) << "step " << k;
    ASSERT_EQ(x.attitude.pitch_rad, y.attitude.pitch_rad) << "step " << k;
    ASSERT_EQ(x.attitude.yaw_rad, y.attitude.yaw_rad) << "step " << k;
    ASSERT_EQ(x.w_WB_B, y.w_WB_B) << "step " << k;
    ASSERT_EQ(RowSpeeds(sa, k), RowSpeeds(sb, k)) << "step " << k;
  }
  EXPECT_EQ(ra.roll.max_abs_error_rad, rb.roll.max_abs_error_rad);
  EXPECT_EQ(ra.roll.rms_error_rad, rb.roll.rms_error_rad);
  EXPECT_EQ(ra.yaw.rms_error_rad, rb.yaw.rms_error_rad);
}

TEST(PaperAfc, CsensZeroIsBitForBitPd) {
  const std::vector<Override> base = {{"duration_s", "3"}};
  std::vector<Override> afc = base;
  afc.insert(afc.end(),
             {{"controller.type", "pd_afc"}, {"controller.afc.form", "paper"}, {"controller.afc.csens", "0"}});
  ExpectSameRuns(PaperScenario("sine", base), PaperScenario("sine", afc));
}

TEST(TorqueAfc, GainZeroIsBitForBitPd) {
  const std::vector<Override> base = {{"duration_s", "3"}};
  std::vector<Override> afc = base;
  afc.insert(afc.end(),
             {{"controller.type", "pd_afc"}, {"controller.afc.form", "torque"}, {"controller.afc.gain", "0"}});
  ExpectSameRuns(PaperScenario("sine", base), PaperScenario("sine", afc));
}

// Eqs. 19-23 on one step, worked by hand. Airframe chosen for round numbers: kt L = 1e-6 · 0.25 = 2.5e-7 N m s²,
// I = 0.01 kg m², so I / (kt L) = 40000 and the square roots come out whole. Csens 0.5, dt 1 ms.
//   Step 0: no previous rate: w_afc = 0.
//   Step 1: p = 0.00226, q = -0.00026 rad/s (from 0)  -> γ = (2.26, -0.26) rad/s²           (eq. 19)
//           previous applied speeds (1010, 1000, 990, 1000) -> W_roll = 20, W_pitch = -20    (eq. 20)
//           γ_ref = 2.5e-7 · (±20·20) / 0.01 = (0.01, -0.01) rad/s²                           (eq. 21)
//           γ_afc = γ_ref - γ = (0.01 - 2.26, -0.01 + 0.26) = (-2.25, 0.25) rad/s²            (eq. 22)
//           w_afc = 0.5 · sign · sqrt(|γ_afc| · 40000) = (-0.5·300, +0.5·100) = (-150, 50)    (eq. 23)
TEST(PaperAfc, ReproducesEqs19To23OnOneStep) {
  Airframe a;
  a.kt_Ns2 = 1e-6;
  a.arm_m = 0.25;
  a.inertia_kgm2 = {0.01, 0.01, 0.04};
  PaperAfc afc(a, 0.5);
  const RotorSpeeds hover = Speeds({1000.0, 1000.0, 1000.0, 1000.0});
  const Eigen::Vector2d w0 = afc.Update(Eigen::Vector3d(0.0, 0.0, 0.0), 0.001, hover);
  EXPECT_EQ(w0, Eigen::Vector2d(0.0, 0.0));

  const Eigen::Vector2d w1 =
      afc.Update(Eigen::Vector3d(0.00226, -0.00026, 0.0), 0.001, Speeds({1010.0, 1000.0, 990.0, 1000.0}));
  // 1e-9: the inputs 0.00226 and 0.00026 are not exact in binary; their rounding (~1e-19) divided by dt and
  // scaled by sqrt's slope stays far below it.
  EXPECT_NEAR(afc.gamma_afc_radps2().x(), -2.25, 1e-9);
  EXPECT_NEAR(afc.gamma_afc_radps2().y(), 0.25, 1e-9);
  EXPECT_NEAR(w1.x(), -150.0, 1e-9);
  EXPECT_NEAR(w1.y(), 50.0, 1e-9);
  EXPECT_NEAR(afc.tau_est_B().x(), 0.0225, 1e-12);  // -I γ_afc, same rounding argument
  EXPECT_NEAR(afc.tau_est_B().y(), -0.0025, 1e-12);
}

// The step loop's plumbing (the law's step 2, W from the applied speeds): at step k the law gets the measured rate of
// step k and the speeds applied over step k-1, AFC increment included. Replaying the log through a fresh PaperAfc with
// exactly those inputs must give the logged w_afc bit for bit; feeding it the mixer's speeds, or the
// speeds of step k, would not.
TEST(PaperAfc, StepLoopFeedsItThePreviousStepsAppliedSpeeds) {
  const Scenario s = PaperScenario("square", {{"duration_s", "0.5"},
                                              {"controller.type", "pd_afc"},
                                              {"controller.afc.form", "paper"},
                                              {"controller.afc.csens", "0.15"}});
  RecordingSink sink;
  ASSERT_EQ(Simulate(s, &sink).status, RunStatus::kOk);
  PaperAfc replay(s.model, 0.15);
  RotorSpeeds applied_before(4, HoverSpeedRadps(s.model));  // before the first step: hover
  for (size_t k = 0; k + 1 < sink.rows.size(); ++k) {       // the final row has no update
    const Eigen::Vector2d w_afc = replay.Update(sink.rows[k].w_WB_B, s.physics.dt_s, applied_before);
    ASSERT_EQ(w_afc, Eigen::Vector2d(sink.At(k, "w_afc_roll_radps"), sink.At(k, "w_afc_pitch_radps"))) << "step " << k;
    applied_before = RowSpeeds(sink, k);
  }
}

// The whole increment goes to each rotor, with the differential's sign: w = 1000 + roll (+,+,-,-)·(-150) + pitch
// (-,+,+,-)·50 = (800, 900, 1200, 1100); a 1150 rad/s limit clamps rotor 3.
TEST(PaperAfc, AddsWholeIncrementWithRollAndPitchPatternsThenClamps) {
  RotorSpeeds w = Speeds({1000.0, 1000.0, 1000.0, 1000.0});
  EXPECT_FALSE(AddAfcSpeeds({-150.0, 50.0}, 0.0, &w));
  EXPECT_EQ(w, Speeds({800.0, 900.0, 1200.0, 1100.0}));
  RotorSpeeds v = Speeds({1000.0, 1000.0, 1000.0, 1000.0});
  EXPECT_TRUE(AddAfcSpeeds({-150.0, 50.0}, 1150.0, &v));
  EXPECT_EQ(v, Speeds({800.0, 900.0, 1150.0, 1100.0}));
}

// The literal law's sqrt has infinite gain at 0, so w_afc flips sign every step at ~100 rad/s.
// Kept on purpose (not filtered); this test pins the behaviour the README explains.
TEST(PaperAfc, LiteralLawFlipsSignEveryStep) {
  const Scenario s = PaperScenario("sine", {{"duration_s", "2"},
                                            {"controller.type", "pd_afc"},
                                            {"controller.afc.form", "paper"},
                                            {"controller.afc.csens", "0.18"}});
  RecordingSink sink;
  ASSERT_EQ(Simulate(s, &sink).status, RunStatus::kOk);
  int flips = 0, steps = 0;
  double min_abs = 1e300;
  // The second second; the final row repeats the last applied speeds (no update follows it), so it is left out.
  for (size_t k = 1001; k + 1 < sink.rows.size(); ++k) {
    ++steps;
    if (sink.At(k, "w_afc_roll_radps") * sink.At(k - 1, "w_afc_roll_radps") < 0.0) ++flips;
    min_abs = std::min(min_abs, std::abs(sink.At(k, "w_afc_roll_radps")));
  }
  EXPECT_EQ(flips, steps);
  EXPECT_GT(min_abs, 50.0);  // "of order 100 rad/s"
}

// Torque form, gain 1, 50 Hz: Q tracks the true r×F torque (x axis; A·Loye = 0.038 N m) once settled.
// 2% of A·Loye: the estimate lags the truth by one step plus the filter's 1/(2π·50) s ≈ 3.2 ms; for the 0.4 Hz sine
// that is 2π·0.4·4.2 ms ≈ 1.05% of the amplitude; for the constant case, only the start-up transient.
void ExpectEstimateTracks(const std::string& waveform) {
  const Scenario s = PaperScenario(waveform, {{"duration_s", "5"},
                                              {"controller.type", "pd_afc"},
                                              {"controller.afc.form", "torque"},
                                              {"controller.afc.gain", "1"},
                                              {"controller.afc.filter_hz", "50"}});
  RecordingSink sink;
  ASSERT_EQ(Simulate(s, &sink).status, RunStatus::kOk);
  const double scale = 0.2 * 0.190;
  double worst = 0.0;
  for (size_t k = 0; k < sink.rows.size(); ++k) {
    if (sink.rows[k].t_s < 0.1) continue;  // 0.1 s = 31 filter time constants
    worst = std::max(worst, std::abs(sink.At(k, "tau_est_x_Nm") - sink.At(k, "tau_dist_x_Nm")));
  }
  EXPECT_LT(worst, 0.02 * scale) << waveform;
}

TEST(TorqueAfc, EstimateTracksTrueTorqueConstant) { ExpectEstimateTracks("constant"); }
TEST(TorqueAfc, EstimateTracksTrueTorqueSine) { ExpectEstimateTracks("sine"); }

TEST(TorqueAfc, ConstantSteadyErrorBelowFivePercentOfPd) {
  const RunResult pd = Simulate(PaperScenario("constant"), nullptr);
  const RunResult afc = Simulate(PaperScenario("constant", {{"controller.type", "pd_afc"},
                                                            {"controller.afc.form", "torque"},
                                                            {"controller.afc.gain", "1"},
                                                            {"controller.afc.filter_hz", "50"}}),
                                 nullptr);
  ASSERT_TRUE(pd.roll.steady_state_error_rad && afc.roll.steady_state_error_rad);
  EXPECT_LT(std::abs(*afc.roll.steady_state_error_rad), 0.05 * std::abs(*pd.roll.steady_state_error_rad));
}

// INDI (Smeur et al. 2016): τ_cmd = τ_f + I·(ν - α_f), with ν = I⁻¹·τ_PD the PD's angular-acceleration command,
// α_f the filtered measured acceleration and τ_f the filtered applied torque (same filter: "synchronised").
// Torque-form AFC, gain 1, I_N = I:   τ_cmd = τ_PD - Q = τ_PD - (I·α_f - τ_f) = τ_f + I·(I⁻¹τ_PD - α_f)   — INDI.
// Checked on the second step (the first has no α), with both filters at 50 Hz.
TEST(TorqueAfc, GainOneEqualsIndiIncrement) {
  Airframe a;
  AfcConfig c;
  c.form = AfcForm::kTorque;
  c.gain = 1.0;
  c.filter_hz = 50.0;
  TorqueAfc afc(a, c);
  const double dt = 0.001;
  const Eigen::Vector3d w0(0.01, -0.02, 0.0), w1(0.013, -0.024, 0.0);
  const Eigen::Vector2d tau0(0.001, -0.002), tau1(0.0015, -0.0025), tau_pd(0.004, 0.003);
  afc.Update(w0, dt, tau0);
  const Eigen::Vector2d q = afc.Update(w1, dt, tau1);
  const Eigen::Vector2d afc_cmd = tau_pd - c.gain * q;

  // INDI, written on its own: its own filters, fed the same samples.
  LowPass alpha_f(50.0), tau_f(50.0);
  alpha_f.Update({0.0, 0.0}, dt);
  tau_f.Update(tau0, dt);
  const Eigen::Vector2d alpha = (w1 - w0).head<2>() / dt;
  const Eigen::Vector2d I(a.inertia_kgm2[0], a.inertia_kgm2[1]);
  const Eigen::Vector2d nu = tau_pd.cwiseQuotient(I);
  const Eigen::Vector2d indi_cmd = tau_f.Update(tau1, dt) + I.cwiseProduct(nu - alpha_f.Update(alpha, dt));
  // 1e-15 N m: the two orders of the same sums differ only by rounding (~1e-18 on these ~1e-3 N m values).
  EXPECT_NEAR(afc_cmd.x(), indi_cmd.x(), 1e-15);
  EXPECT_NEAR(afc_cmd.y(), indi_cmd.y(), 1e-15);
}

TEST(AfcConfig, RejectsOutOfRangeValues) {
  const Override afc{"controller.type", "pd_afc"};
  EXPECT_THROW(PaperScenario("sine", {afc, {"controller.afc.gain", "1.5"}}), InputError);
  EXPECT_THROW(PaperScenario("sine", {afc, {"controller.afc.csens", "-0.1"}}), InputError);
  EXPECT_THROW(PaperScenario("sine", {afc, {"controller.afc.inertia_scale", "0"}}), InputError);
  EXPECT_THROW(PaperScenario("sine", {afc, {"controller.afc.form", "lowpass"}}), InputError);
  EXPECT_THROW(PaperScenario("sine", {afc, {"controller.afc.csense", "0.1"}}), InputError);  // unknown key
}

// Keys of another registered type load with a warning (a resolved pd_afc scenario loads back as pd); keys that
// no type knows stay errors.
TEST(AfcConfig, KeysOfAnotherTypeAreWarnedAboutUnderPd) {
  const Scenario s = PaperScenario("sine", {{"controller.afc.csens", "0.5"}});
  ASSERT_EQ(s.warnings.size(), 1u);
  EXPECT_NE(s.warnings[0].find("controller.afc: used by pd_afc, ignored here"), std::string::npos) << s.warnings[0];
  EXPECT_THROW(PaperScenario("sine", {{"controller.afcc.csens", "0.5"}}), InputError);
}

TEST(AfcConfig, EmbeddedDefaultIsPdafcPaperForm018) {
  const Scenario s = LoadScenario("", {});
  const auto c = Resolved(s)["controller"];
  EXPECT_EQ(s.controller.type, "pd_afc");
  EXPECT_EQ(c["afc"]["form"], "paper");
  EXPECT_EQ(c["afc"]["csens"], 0.18);
}

}  // namespace
}  // namespace xquad
