#include "model/attitude.h"

#include <gtest/gtest.h>

#include <cmath>

namespace xquad {
namespace {

TEST(Attitude, EulerAnglesRoundTrip) {
  const Euler e{0.3, -0.2, 2.5};
  const Euler back = EulerFromRotation(QuaternionFromEuler(e).toRotationMatrix());
  EXPECT_NEAR(back.roll_rad, e.roll_rad, 1e-14);  // 1e-14: a few ulps through trig and atan2
  EXPECT_NEAR(back.pitch_rad, e.pitch_rad, 1e-14);
  EXPECT_NEAR(back.yaw_rad, e.yaw_rad, 1e-14);
}

TEST(Attitude, RotationIsZThenYThenX) {
  // R = Rz(yaw) Ry(pitch) Rx(roll): with only roll = 90°, body +y maps to world +z.
  const Eigen::Matrix3d R = QuaternionFromEuler({M_PI / 2, 0.0, 0.0}).toRotationMatrix();
  EXPECT_LT((R * Eigen::Vector3d::UnitY() - Eigen::Vector3d::UnitZ()).norm(), 1e-15);
  // Roll 90° then yaw 90°: body +y -> world +z still (yaw turns about world z after roll), body +x -> world +y.
  const Eigen::Matrix3d R2 = QuaternionFromEuler({M_PI / 2, 0.0, M_PI / 2}).toRotationMatrix();
  EXPECT_LT((R2 * Eigen::Vector3d::UnitX() - Eigen::Vector3d::UnitY()).norm(), 1e-15);
  EXPECT_LT((R2 * Eigen::Vector3d::UnitY() - Eigen::Vector3d::UnitZ()).norm(), 1e-15);
}

TEST(Attitude, WrapAngleIsHalfOpenAtMinusPi) {
  EXPECT_DOUBLE_EQ(WrapAngle(-M_PI), M_PI);
  EXPECT_DOUBLE_EQ(WrapAngle(M_PI), M_PI);
  EXPECT_NEAR(WrapAngle(3.0 * M_PI / 2.0), -M_PI / 2.0, 1e-15);
  EXPECT_NEAR(WrapAngle(-7.0), -7.0 + 2.0 * M_PI, 1e-15);
}

}  // namespace
}  // namespace xquad
