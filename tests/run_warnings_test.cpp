// Settings that defeat themselves are warned about, on stderr and in summary.json's `warnings` list.

#include "sim/run_warnings.h"

#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "io/summary.h"
#include "test_support.h"

namespace xquad {
namespace {

using test::PaperScenario;
using ::testing::AllOf;
using ::testing::HasSubstr;

// Every summary lists its warnings, as strings, and a run with nothing to say lists none.
std::vector<std::string> SummaryWarnings(const Scenario& s, const RunResult& r) {
  const nlohmann::ordered_json j = SummaryJson(s, r);
  EXPECT_TRUE(j.contains("warnings"));
  EXPECT_TRUE(j["warnings"].is_array());
  return j["warnings"].get<std::vector<std::string>>();
}

TEST(RunWarnings, ThePapersPdRunHasNone) {
  const Scenario s = PaperScenario("sine", {{"duration_s", "2"}});
  const RunResult r = Simulate(s, nullptr);
  EXPECT_TRUE(SummaryWarnings(s, r).empty());
  EXPECT_LT(YawDriftRad(s, r), 1e-9);  // yaw is never excited: it stays at rounding
}

// Hover speed from its closed form, sqrt(M g / (N kt)), for identical rotors.
double ClosedFormHoverRadps(const Airframe& a, double mass_kg) {
  return std::sqrt(mass_kg * a.gravity_mps2 / (RotorCount(a) * a.kt_Ns2));
}

TEST(RunWarnings, ASpeedLimitBelowHoverIsWarnedAboutAndSaturatesEveryStep) {
  const Scenario s = PaperScenario("sine", {{"duration_s", "0.2"}, {"model.w_max_radps", "800"}});
  const double hover_radps = ClosedFormHoverRadps(s.model, s.model.mass_kg);
  EXPECT_NEAR(HoverSpeedRadps(s.model), hover_radps, 1e-9 * hover_radps);  // rounding of one sqrt
  ASSERT_GT(hover_radps, 800.0);
  // Both hover speeds are the model's at plant_scale.mass 1: both warnings, each with the closed form's number.
  ASSERT_EQ(s.warnings.size(), 2u);
  EXPECT_THAT(s.warnings[0],
              AllOf(HasSubstr("--set: model.w_max_radps: 800 rad/s is below the controller model's hover speed"),
                    HasSubstr(fmt::format("{:.1f} rad/s", hover_radps)), HasSubstr("every step saturates")));
  EXPECT_THAT(s.warnings[1], AllOf(HasSubstr("below the simulated airframe's hover speed"),
                                   HasSubstr(fmt::format("{:.1f} rad/s", hover_radps)),
                                   HasSubstr("cannot carry the simulated weight")));
  const RunResult r = Simulate(s, nullptr);
  EXPECT_EQ(r.saturated_steps, r.steps);  // every command asks for more than 800 rad/s on some rotor
  const std::vector<std::string> w = SummaryWarnings(s, r);
  ASSERT_EQ(w.size(), 3u);
  EXPECT_EQ(w[0], s.warnings[0]);
  EXPECT_THAT(w[2], HasSubstr("clamped a rotor command on 200 of 200 steps (100.0%)"));
}

TEST(RunWarnings, ASpeedLimitAboveHoverIsNotWarnedAbout) {
  const Scenario s = PaperScenario("sine", {{"model.w_max_radps", "1200"}});
  EXPECT_TRUE(s.warnings.empty());
}

// A heavier simulated airframe: the limit is above the model's hover (the command fits) but below the weight's.
TEST(RunWarnings, ASpeedLimitBelowTheSimulatedWeightsHoverOnly) {
  const Scenario base = PaperScenario("sine");
  const double model_hover = ClosedFormHoverRadps(base.model, base.model.mass_kg);
  const double sim_hover = ClosedFormHoverRadps(base.model, 1.5 * base.model.mass_kg);
  const double w_max = 0.5 * (model_hover + sim_hover);
  const Scenario s =
      PaperScenario("sine", {{"plant_scale.mass", "1.5"}, {"model.w_max_radps", fmt::format("{}", w_max)}});
  ASSERT_EQ(s.warnings.size(), 1u);
  EXPECT_THAT(s.warnings[0],
              AllOf(HasSubstr("below the simulated airframe's hover speed"),
                    HasSubstr(fmt::format("{:.1f} rad/s", sim_hover)), HasSubstr("cannot carry the simulated weight")));
}

// A lighter simulated airframe: it can hover, but the controller's hover command is past the limit.
TEST(RunWarnings, ASpeedLimitBelowTheModelsHoverOnly) {
  const Scenario base = PaperScenario("sine");
  const double model_hover = ClosedFormHoverRadps(base.model, base.model.mass_kg);
  const double sim_hover = ClosedFormHoverRadps(base.model, 0.5 * base.model.mass_kg);
  const double w_max = 0.5 * (model_hover + sim_hover);
  const Scenario s =
      PaperScenario("sine", {{"plant_scale.mass", "0.5"}, {"model.w_max_radps", fmt::format("{}", w_max)}});
  ASSERT_EQ(s.warnings.size(), 1u);
  EXPECT_THAT(s.warnings[0],
              AllOf(HasSubstr("below the controller model's hover speed"),
                    HasSubstr(fmt::format("{:.1f} rad/s", model_hover)), HasSubstr("every step saturates")));
}

// A disturbance event set at or after the run's end never happens in it: warned about at the line that sets it.
TEST(RunWarnings, EventsAtOrAfterTheEndAreWarnedAboutAtTheirLine) {
  const auto load = [](const std::string& file, const std::vector<Override>& sets) {
    return LoadScenario(test::kSourceDir + "/scenarios/" + file, sets);
  };
  // dropped.yaml releases its payload at drop_s 5 (line 18, column 13).
  const Scenario at_end = load("payload/dropped.yaml", {{"duration_s", "5"}});
  ASSERT_EQ(at_end.warnings.size(), 1u);
  EXPECT_THAT(at_end.warnings[0],
              AllOf(HasSubstr("payload/dropped.yaml:18:13: disturbances.0.drop_s: 5 s is not before the run's end "
                              "(duration_s 5 s)"),
                    HasSubstr("carried all run")));
  // ... and the run is the one that never drops it, bit for bit.
  const Scenario carried = load("payload/dropped.yaml", {{"duration_s", "5"}, {"disturbances.0.drop_s", "-1"}});
  EXPECT_TRUE(carried.warnings.empty());
  const RunResult a = Simulate(at_end, nullptr), b = Simulate(carried, nullptr);
  EXPECT_TRUE(test::SameBits(a.roll.rms_error_rad, b.roll.rms_error_rad));
  ASSERT_TRUE(a.position_rms_error_m && b.position_rms_error_m);  // translation is free
  EXPECT_TRUE(test::SameBits(*a.position_rms_error_m, *b.position_rms_error_m));
  EXPECT_TRUE(load("payload/dropped.yaml", {{"duration_s", "5.001"}}).warnings.empty());

  const Scenario gust = load("wind/gust.yaml", {{"duration_s", "2"}});  // its gust starts at 2 s
  ASSERT_EQ(gust.warnings.size(), 1u);
  EXPECT_THAT(gust.warnings[0], AllOf(HasSubstr("disturbances.0.gust.start_s: 2 s"), HasSubstr("never reaches")));
  EXPECT_TRUE(load("wind/gust.yaml", {{"duration_s", "2"}, {"disturbances.0.gust.amplitude_mps", "0"}})
                  .warnings.empty());  // no gust to miss

  const Scenario pulse = load("pulse/position_pd_free.yaml", {{"duration_s", "1"}});  // a pulse at 2 s
  ASSERT_EQ(pulse.warnings.size(), 1u);
  EXPECT_THAT(pulse.warnings[0], AllOf(HasSubstr("disturbance.start_s: 2 s"), HasSubstr("the pulse never starts")));
  // start_s means nothing to a sine: not warned about.
  EXPECT_TRUE(PaperScenario("sine", {{"duration_s", "1"}, {"disturbance.start_s", "3"}}).warnings.empty());
}

TEST(RunWarnings, SaturationOnHalfTheStepsOrLessIsNotWarnedAbout) {
  RunResult r;
  r.steps = 1000;
  r.saturated_steps = 500;  // exactly half: not more than 50 %
  const Scenario s = PaperScenario("sine");
  EXPECT_TRUE(RunWarnings(s, r).empty());
  r.saturated_steps = 501;
  ASSERT_EQ(RunWarnings(s, r).size(), 1u);
  EXPECT_THAT(RunWarnings(s, r)[0], HasSubstr("on 501 of 1000 steps (50.1%)"));  // 0 decimals would say 50%
}

TEST(RunWarnings, YawDriftInAnAttitudeHoldRunIsWarnedAbout) {
  // The embedded default (the paper's AFC law, Csens 0.18) drives yaw through the drag torques of its chatter;
  // the threshold, not a predicted drift, is what this checks.
  const Scenario s = LoadScenario("", {{"duration_s", "5"}});
  const RunResult r = Simulate(s, nullptr);
  EXPECT_GT(YawDriftRad(s, r), kYawDriftWarning_rad);
  const std::vector<std::string> w = SummaryWarnings(s, r);
  ASSERT_EQ(w.size(), 1u);
  EXPECT_THAT(w[0], HasSubstr("yaw moved"));
  // The embedded default is pd_afc's paper form: the message names the form's known effect, not the yaw gains.
  EXPECT_TRUE(IsPaperFormAfc(s));
  EXPECT_THAT(w[0], AllOf(HasSubstr("the paper's AFC form does this"), HasSubstr("docs/equations.md")));
  EXPECT_EQ(w[0].find("controller.yaw"), std::string::npos);
  EXPECT_THAT(RunSummaryLine(s, r, "out"), HasSubstr("yaw "));
  EXPECT_THAT(RunSummaryLine(s, r, "out"), HasSubstr("drifted"));
}

// Over 15 s the paper form's yaw drift passes a half turn: the wrapped error is capped at π, the drift is not.
TEST(RunWarnings, YawDriftPastAHalfTurnCountsWhole) {
  const Scenario s = LoadScenario("", {});
  const RunResult r = Simulate(s, nullptr);
  EXPECT_LE(r.yaw.max_abs_error_rad, M_PI);
  EXPECT_GT(r.yaw_max_drift_rad, M_PI);
  EXPECT_EQ(YawDriftRad(s, r), r.yaw_max_drift_rad);  // yaw starts at its reference: nothing asked
  EXPECT_EQ(SummaryJson(s, r)["metrics"]["yaw"]["max_drift_rad"].get<double>(), r.yaw_max_drift_rad);
}

TEST(RunWarnings, YawFollowingItsOwnReferenceIsNotDrift) {
  // A yaw sine in the reference: the run does not hold yaw, so yaw moving is what was asked.
  const Scenario s = LoadScenario(
      "", {{"duration_s", "5"}, {"reference.sines", "[{axis: yaw, amplitude_rad: 0.5, frequency_Hz: 0.1}]"}});
  EXPECT_FALSE(HoldsYaw(s));
  EXPECT_TRUE(RunWarnings(s, Simulate(s, nullptr)).empty());
}

TEST(RunWarnings, AnInitialYawOffsetIsNotDrift) {
  // Yaw starts 0.5 rad off and the PD loop brings it back: its error never exceeds the start's.
  const Scenario s = PaperScenario("constant", {{"duration_s", "1"}, {"initial.yaw_rad", "0.5"}});
  const RunResult r = Simulate(s, nullptr);
  EXPECT_NEAR(r.yaw.max_abs_error_rad, 0.5, 1e-9);
  EXPECT_LT(YawDriftRad(s, r), 1e-9);
}

TEST(RunWarnings, KeysOfAControllerNotSelectedGoIntoTheList) {
  const Scenario s = PaperScenario("sine", {{"duration_s", "0.1"}, {"controller.afc.csens", "0.13"}});
  const std::vector<std::string> w = SummaryWarnings(s, Simulate(s, nullptr));
  ASSERT_EQ(w.size(), 1u);
  EXPECT_THAT(w[0], HasSubstr("controller.afc: used by pd_afc, ignored here"));
  EXPECT_EQ(w[0].rfind("warning:", 0), std::string::npos);  // the prefix is the printer's, not the list's
}

TEST(RunSummaryLine, NamesEveryAxisAndFlagsThoseThatDidNotSettle) {
  // PD under the sine case: roll never settles (the disturbance keeps it moving); pitch and yaw stay at 0.
  const Scenario s = PaperScenario("sine", {{"duration_s", "2"}});
  const std::string line = RunSummaryLine(s, Simulate(s, nullptr), "dir");
  EXPECT_THAT(line, AllOf(HasSubstr("ok: 2000 steps"), HasSubstr("-> dir"), HasSubstr("roll "),
                          HasSubstr("(not settled within 0.01 rad)"), HasSubstr(", pitch "), HasSubstr(", yaw ")));
  EXPECT_EQ(line.find("not settled"), line.rfind("not settled"));  // only roll is flagged
}

TEST(RunSummaryLine, AnErrorThatOnlyPassesThroughTheBandAtTheEndHasNotSettled) {
  // Settled at 14.9 s of 15 s, but the last second's mean is 0.03 rad: outside the 0.01 rad band.
  const Scenario s = PaperScenario("sine");
  RunResult r;
  r.steps = 15000;
  r.roll.settling_time_s = 14.9;
  r.roll.steady_state_error_rad = -0.03;
  r.pitch.settling_time_s = 1.0;
  r.pitch.steady_state_error_rad = 0.001;
  r.yaw.settling_time_s = 0.0;
  r.yaw.steady_state_error_rad = 0.0;
  const std::string line = RunSummaryLine(s, r, "dir");
  EXPECT_THAT(line, HasSubstr("roll 0/0 (not settled within 0.01 rad)"));
  EXPECT_EQ(line.find("not settled"), line.rfind("not settled"));  // pitch and yaw held
}

}  // namespace
}  // namespace xquad
