#include "model/airframe.h"

#include <gtest/gtest.h>

#include <cmath>

namespace xquad {
namespace {

TEST(Airframe, HoverSpeedIsSqrtOfWeightOverFourKt) {
  const Airframe a;  // Table 1
  // Closed form sqrt(m g / (4 kt)) with Table 1's numbers: 908.2025... rad/s (908.2 to one decimal).
  EXPECT_NEAR(HoverSpeedRadps(a), 908.2025316882917, 1e-9);  // 1e-9: a few ulps of a number near 1e3
  const double w = HoverSpeedRadps(a);
  EXPECT_NEAR(4.0 * a.kt_Ns2 * w * w, a.mass_kg * a.gravity_mps2, 1e-12);  // rounding of one product
}

TEST(Airframe, RotorsSitAtTheXConfigurationCorners) {
  const Airframe a;
  const double c = a.arm_m / std::sqrt(2.0);
  // The x layout, in body axes FLU: 1 front-left, 2 back-left, 3 back-right, 4 front-right.
  const double expected[4][2] = {{c, c}, {-c, c}, {-c, -c}, {c, -c}};
  const RotorSet rotors = Rotors(a);
  ASSERT_EQ(RotorCount(a), 4);
  ASSERT_EQ(rotors.count, 4);
  for (int i = 0; i < 4; ++i) {
    const Eigen::Vector3d p = rotors[i].p_BR_B;
    EXPECT_NEAR(p.x(), expected[i][0], 1e-15) << "rotor " << i + 1;  // 1e-15: cos/sin rounding at 0.27 m
    EXPECT_NEAR(p.y(), expected[i][1], 1e-15) << "rotor " << i + 1;
    EXPECT_EQ(p.z(), 0.0);
  }
}

TEST(Airframe, RotorsOneAndThreeSpinCounterClockwise) {
  const RotorSet rotors = Rotors(Airframe{});
  EXPECT_EQ(rotors[0].spin, 1.0);
  EXPECT_EQ(rotors[1].spin, -1.0);
  EXPECT_EQ(rotors[2].spin, 1.0);
  EXPECT_EQ(rotors[3].spin, -1.0);
}

}  // namespace
}  // namespace xquad
