#include "model/mixer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace xquad {
namespace {

TEST(Mixer, AllocationHasTheRowsOfEq9InFluSigns) {
  const Airframe a;
  const AllocationMatrix allocation = Allocation(a);
  ASSERT_EQ(allocation.rows(), 4);
  ASSERT_EQ(allocation.cols(), 4);  // x4: one column per rotor
  const Eigen::Matrix4d m = allocation;
  const double arm = a.kt_Ns2 * a.arm_m * std::sin(M_PI / 4);  // effective arm L sin 45°
  const Eigen::Matrix4d expected =
      (Eigen::Matrix4d() << a.kt_Ns2, a.kt_Ns2, a.kt_Ns2, a.kt_Ns2,  //
       arm, arm, -arm, -arm,                                         // τx: left rotors up rolls right side down
       -arm, arm, arm, -arm,                                         // τy: back rotors up pitches nose down
       -a.kd_Nms2, a.kd_Nms2, -a.kd_Nms2, a.kd_Nms2)                 // τz: CCW rotors 1, 3 yaw the body CW
          .finished();
  // Entries ~1e-8..1e-6: agreement to 1e-15 of the largest is rounding of sin/cos and products.
  EXPECT_LT((m - expected).cwiseAbs().maxCoeff(), 1e-15 * expected.cwiseAbs().maxCoeff());
}

TEST(Mixer, RoundTripsAllocation) {
  const Airframe a;
  const Mixer mixer(a);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> torque(-0.05, 0.05);
  for (int trial = 0; trial < 100; ++trial) {
    Wrench cmd;
    cmd.u1_N = a.mass_kg * a.gravity_mps2 * (1.0 + 0.2 * torque(rng));
    cmd.tau_B = Eigen::Vector3d(torque(rng), torque(rng), 0.01 * torque(rng));
    const MixResult mix = mixer.Mix(cmd);
    ASSERT_FALSE(mix.saturated);
    const Wrench back = Allocate(mixer.allocation(), mix.w_radps);
    // 1e-12 relative, per component, to the scale each passes through: w² of 8e5 rad²/s² carries a rounding
    // of ~1e-16 relative, times the row's coefficient: kt·w² (10 N) for u1, kt·L·w² (2 N m) for roll and
    // pitch, kd·w² (0.06 N m) for yaw. The 4x4 inverse and sqrt/square lose a few ulps of those.
    const double w2 = HoverSpeedRadps(a) * HoverSpeedRadps(a);
    const double scale[4] = {a.kt_Ns2 * w2, a.kt_Ns2 * a.arm_m * w2, a.kt_Ns2 * a.arm_m * w2, a.kd_Nms2 * w2};
    EXPECT_NEAR(back.u1_N, cmd.u1_N, 1e-12 * scale[0]);
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(back.tau_B[i], cmd.tau_B[i], 1e-12 * scale[i + 1]) << "axis " << i;
  }
}

TEST(Mixer, HoverThrustGivesHoverSpeedOnEveryRotor) {
  const Airframe a;
  const MixResult mix = Mixer(a).Mix({a.mass_kg * a.gravity_mps2, Eigen::Vector3d::Zero()});
  ASSERT_EQ(mix.w_radps.size(), 4);
  for (double w : mix.w_radps) EXPECT_NEAR(w, HoverSpeedRadps(a), 1e-9);  // 1e-9: ulps at 908 rad/s
}

TEST(Mixer, ClampsNegativeSquaresAtZeroAndSaysSo) {
  const Airframe a;
  // A roll torque larger than the thrust can carry: the right rotors would need w² < 0.
  const MixResult mix = Mixer(a).Mix({1.0, Eigen::Vector3d(1.0, 0.0, 0.0)});
  EXPECT_TRUE(mix.saturated);
  EXPECT_EQ(mix.w_radps[2], 0.0);
  EXPECT_EQ(mix.w_radps[3], 0.0);
  EXPECT_GT(mix.w_radps[0], 0.0);
}

TEST(Mixer, ClampsAtMaximumSpeed) {
  Airframe a;
  a.w_max_radps = 1000.0;
  const MixResult mix = Mixer(a).Mix({4.0 * a.kt_Ns2 * 1100.0 * 1100.0, Eigen::Vector3d::Zero()});
  EXPECT_TRUE(mix.saturated);
  ASSERT_EQ(mix.w_radps.size(), 4);
  for (double w : mix.w_radps) EXPECT_DOUBLE_EQ(w, 1000.0);
}

}  // namespace
}  // namespace xquad
