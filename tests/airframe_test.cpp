#include "model/airframe.h"

#include <gtest/gtest.h>

#include <cmath>

namespace xquad {
namespace {

TEST(Airframe, HoverSpeedIsSqrtOfWeightOverFourKt) {
  const Airframe a;  // Table 1
  // Closed form sqrt(m g / (4 kt)) with Table 1's numbers: 908.2025... rad/s (SPEC §2: "908.2").
  EXPECT_NEAR(HoverSpeedRadps(a), 908.2025316882917, 1e-9);  // 1e-9: a few ulps of a number near 1e3
  const double w = HoverSpeedRadps(a);
  EXPECT_NEAR(4.0 * a.kt_Ns2 * w * w, a.mass_kg * a.gravity_mps2, 1e-12);  // rounding of one product
}

TEST(Airframe, RotorsSitAtTheXConfigurationCorners) {
  const Airframe a;
  const double c = a.arm_m / std::sqrt(2.0);
  // SPEC §1: 1 front-left, 2 back-left, 3 back-right, 4 front-right.
  const double expected[4][2] = {{c, c}, {-c, c}, {-c, -c}, {c, -c}};
  for (int i = 0; i < kRotorCount; ++i) {
    const Eigen::Vector3d p = RotorPosition_B(a, i);
    EXPECT_NEAR(p.x(), expected[i][0], 1e-15) << "rotor " << i + 1;  // 1e-15: cos/sin rounding at 0.27 m
    EXPECT_NEAR(p.y(), expected[i][1], 1e-15) << "rotor " << i + 1;
    EXPECT_EQ(p.z(), 0.0);
  }
}

TEST(Airframe, RotorsOneAndThreeSpinCounterClockwise) {
  EXPECT_EQ(RotorSpinSign(0), 1.0);
  EXPECT_EQ(RotorSpinSign(1), -1.0);
  EXPECT_EQ(RotorSpinSign(2), 1.0);
  EXPECT_EQ(RotorSpinSign(3), -1.0);
}

}  // namespace
}  // namespace xquad
