// The reference: constant, steps at given times, sines on top; tracked by the loop and used by the metrics.

#include "control/reference.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "config/input_error.h"
#include "test_support.h"

namespace xquad {
namespace {

using test::PaperScenario;
using test::RecordingSink;

TEST(Reference, StepsReplaceAndSinesAdd) {
  ReferenceConfig c;
  c.pitch_rad = 0.05;
  c.steps = {{1.0, Axis::kRoll, 0.1}, {2.0, Axis::kRoll, -0.2}};
  c.sines = {{Axis::kYaw, 0.3, 0.5, 0.0}};
  EXPECT_EQ(ReferenceAt(c, 0.5).attitude.roll_rad, 0.0);
  EXPECT_EQ(ReferenceAt(c, 1.0).attitude.roll_rad, 0.1);  // from t_s on
  EXPECT_EQ(ReferenceAt(c, 2.5).attitude.roll_rad, -0.2);
  EXPECT_EQ(ReferenceAt(c, 2.5).attitude.pitch_rad, 0.05);
  EXPECT_NEAR(ReferenceAt(c, 0.5).attitude.yaw_rad, 0.3, 1e-15);  // sin(2π·0.5·0.5) = 1
}

// A roll step with no disturbance: PD has no steady error, so the error settles to 0 and roll to the step; the
// transient decays at ζω_n = kd/(2 Ixx) = 1.5 /s, e^-18 of 0.1 rad by 13 s after the step: 1e-8 rad covers it.
TEST(Reference, PdTracksARollStep) {
  RecordingSink sink;
  const RunResult r = Simulate(PaperScenario("sine", {{"disturbance.waveform", "none"},
                                                      {"reference.steps", "[{t_s: 2, axis: roll, value_rad: 0.1}]"}}),
                               &sink);
  ASSERT_EQ(r.status, RunStatus::kOk);
  EXPECT_NEAR(sink.rows.back().attitude.roll_rad, 0.1, 1e-8);
  EXPECT_NEAR(*r.roll.steady_state_error_rad, 0.0, 1e-8);
  EXPECT_NEAR(r.roll.max_abs_error_rad, 0.1, 1e-12);  // the step itself, at t = 2 s
  EXPECT_GT(*r.roll.settling_time_s, 2.0);
}

TEST(Reference, StepsOfOneAxisMustBeInTimeOrder) {
  EXPECT_THROW(PaperScenario("sine", {{"reference.steps", "[{t_s: 2, axis: roll}, {t_s: 1, axis: roll}]"}}),
               InputError);
  EXPECT_NO_THROW(PaperScenario("sine", {{"reference.steps", "[{t_s: 2, axis: roll}, {t_s: 1, axis: pitch}]"}}));
}

}  // namespace
}  // namespace xquad
