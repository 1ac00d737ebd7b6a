#include "disturbance/disturbance.h"

#include <gtest/gtest.h>

namespace xquad {
namespace {

DisturbanceConfig Wave(Waveform w) {
  DisturbanceConfig d;
  d.waveform = w;
  return d;  // A = 0.2 N, f = 0.4 Hz: period 2.5 s
}

TEST(Disturbance, ConstantAndNone) {
  EXPECT_EQ(DisturbanceN(Wave(Waveform::kConstant), 3.7), 0.2);
  EXPECT_EQ(DisturbanceN(Wave(Waveform::kNone), 3.7), 0.0);
}

TEST(Disturbance, SinePeaksAtAQuarterPeriod) {
  const DisturbanceConfig d = Wave(Waveform::kSine);
  EXPECT_EQ(DisturbanceN(d, 0.0), 0.0);
  EXPECT_NEAR(DisturbanceN(d, 0.625), 0.2, 1e-15);   // sin(π/2)
  EXPECT_NEAR(DisturbanceN(d, 1.875), -0.2, 1e-15);  // sin(3π/2)
  EXPECT_NEAR(DisturbanceN(d, 1.25), 0.0, 1e-15);    // sin(π), rounding of π
}

TEST(Disturbance, SawtoothRisesFromMinusA) {
  const DisturbanceConfig d = Wave(Waveform::kSawtooth);
  EXPECT_DOUBLE_EQ(DisturbanceN(d, 0.0), -0.2);
  EXPECT_NEAR(DisturbanceN(d, 1.25), 0.0, 1e-15);       // half period
  EXPECT_NEAR(DisturbanceN(d, 2.5 - 1e-9), 0.2, 1e-9);  // just before the wrap
  EXPECT_NEAR(DisturbanceN(d, 2.5), -0.2, 1e-15);       // MATLAB sawtooth restarts at -A
}

TEST(Disturbance, SquareIsPlusAForTheFirstHalf) {
  const DisturbanceConfig d = Wave(Waveform::kSquare);
  EXPECT_EQ(DisturbanceN(d, 0.0), 0.2);
  EXPECT_EQ(DisturbanceN(d, 1.2), 0.2);
  EXPECT_EQ(DisturbanceN(d, 1.25), -0.2);  // ph = 0.5 is the second half
  EXPECT_EQ(DisturbanceN(d, 2.4), -0.2);
  EXPECT_EQ(DisturbanceN(d, 2.5), 0.2);
}

TEST(Disturbance, PulseIsOnForItsLength) {
  DisturbanceConfig d = Wave(Waveform::kPulse);
  d.start_s = 1.0;
  d.length_s = 0.5;
  EXPECT_EQ(DisturbanceN(d, 0.999), 0.0);
  EXPECT_EQ(DisturbanceN(d, 1.0), 0.2);
  EXPECT_EQ(DisturbanceN(d, 1.499), 0.2);
  EXPECT_EQ(DisturbanceN(d, 1.5), 0.0);
}

TEST(Disturbance, IsADownwardForceAtTheOffsetPoint) {
  DisturbanceConfig d = Wave(Waveform::kConstant);
  d.offset_m = {0.05, 0.19};
  PlantInput in;
  SetDisturbance(d, 0.0, &in);
  EXPECT_EQ(in.f_dist, Eigen::Vector3d(0.0, 0.0, -0.2));
  EXPECT_EQ(in.p_dist_B, Eigen::Vector3d(0.05, 0.19, 0.0));
  EXPECT_EQ(in.dist_frame, ForceFrame::kWorld);
}

}  // namespace
}  // namespace xquad
