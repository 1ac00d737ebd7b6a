#include "disturbance/waveform.h"

#include <gtest/gtest.h>

#include "disturbance/point_force.h"

namespace xquad {
namespace {

PointForceConfig Wave(Waveform w) {
  PointForceConfig d;
  d.waveform = w;
  return d;  // A = 0.2 N, f = 0.4 Hz: period 2.5 s
}

double DisturbanceN(const PointForceConfig& d, double t_s) { return PointForceN(d, t_s); }

TEST(Waveform, ConstantAndNone) {
  EXPECT_EQ(DisturbanceN(Wave(Waveform::kConstant), 3.7), 0.2);
  EXPECT_EQ(DisturbanceN(Wave(Waveform::kNone), 3.7), 0.0);
}

TEST(Waveform, SinePeaksAtAQuarterPeriod) {
  const PointForceConfig d = Wave(Waveform::kSine);
  EXPECT_EQ(DisturbanceN(d, 0.0), 0.0);
  EXPECT_NEAR(DisturbanceN(d, 0.625), 0.2, 1e-15);   // sin(π/2)
  EXPECT_NEAR(DisturbanceN(d, 1.875), -0.2, 1e-15);  // sin(3π/2)
  EXPECT_NEAR(DisturbanceN(d, 1.25), 0.0, 1e-15);    // sin(π), rounding of π
}

TEST(Waveform, SawtoothRisesFromMinusA) {
  const PointForceConfig d = Wave(Waveform::kSawtooth);
  EXPECT_DOUBLE_EQ(DisturbanceN(d, 0.0), -0.2);
  EXPECT_NEAR(DisturbanceN(d, 1.25), 0.0, 1e-15);       // half period
  EXPECT_NEAR(DisturbanceN(d, 2.5 - 1e-9), 0.2, 1e-9);  // just before the wrap
  EXPECT_NEAR(DisturbanceN(d, 2.5), -0.2, 1e-15);       // MATLAB sawtooth restarts at -A
}

TEST(Waveform, SquareIsPlusAForTheFirstHalf) {
  const PointForceConfig d = Wave(Waveform::kSquare);
  EXPECT_EQ(DisturbanceN(d, 0.0), 0.2);
  EXPECT_EQ(DisturbanceN(d, 1.2), 0.2);
  EXPECT_EQ(DisturbanceN(d, 1.25), -0.2);  // ph = 0.5 is the second half
  EXPECT_EQ(DisturbanceN(d, 2.4), -0.2);
  EXPECT_EQ(DisturbanceN(d, 2.5), 0.2);
}

TEST(Waveform, PulseIsOnForItsLength) {
  PointForceConfig d = Wave(Waveform::kPulse);
  d.start_s = 1.0;
  d.length_s = 0.5;
  EXPECT_EQ(DisturbanceN(d, 0.999), 0.0);
  EXPECT_EQ(DisturbanceN(d, 1.0), 0.2);
  EXPECT_EQ(DisturbanceN(d, 1.499), 0.2);
  EXPECT_EQ(DisturbanceN(d, 1.5), 0.0);
}

TEST(PointForce, IsADownwardForceAtTheOffsetPoint) {
  PointForceConfig d = Wave(Waveform::kConstant);
  d.offset_m = {0.05, 0.19};
  PointForceSource source(d);
  Loads loads;
  double dist_N = 0.0;
  source.AddLoads({}, &loads, &dist_N);
  ASSERT_EQ(loads.force_count, 1);
  EXPECT_EQ(loads.force[0].f, Eigen::Vector3d(0.0, 0.0, -0.2));
  EXPECT_EQ(loads.force[0].p_B, Eigen::Vector3d(0.05, 0.19, 0.0));
  EXPECT_EQ(loads.force[0].frame, ForceFrame::kWorld);
  EXPECT_EQ(dist_N, 0.2);
}

}  // namespace
}  // namespace xquad
