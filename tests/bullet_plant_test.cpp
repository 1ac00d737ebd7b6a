#include "plant/bullet_plant.h"

#include <gtest/gtest.h>

#include <cmath>

#include "model/attitude.h"

namespace xquad {
namespace {

constexpr double kDt = 0.001;

// Torque about the centre of mass, body axes of the start attitude, measured from Bullet's angular
// velocity after one step from rest: τ_B = I R0ᵀ ω_W(dt) / dt. Bullet integrates ω += I_W⁻¹ τ_W dt
// with I_W = R0 I R0ᵀ, and at rest the gyroscopic term vanishes, so this is exact up to rounding.
Eigen::Vector3d MeasuredTorque_B(const Airframe& a, const RigidState& start, const PlantInput& in) {
  BulletPlant plant(a, Translation::kLocked);
  plant.Reset(start);
  plant.Step(in, kDt);
  const RigidState& s = plant.state();
  const Eigen::Vector3d w_W = s.q_WB * s.w_WB_B;
  return InertiaMatrix(a) * (start.q_WB.conjugate() * w_W) / kDt;
}

// Relative agreement of two torque vectors: rounding only, so 1e-9 leaves six orders of margin over
// the ~1e-15 relative error of a handful of double operations.
void ExpectTorqueNear(const Eigen::Vector3d& got, const Eigen::Vector3d& want) {
  EXPECT_LT((got - want).norm(), 1e-9 * want.norm()) << "got " << got.transpose() << "\nwant " << want.transpose();
}

class BulletRotor : public ::testing::TestWithParam<int> {};

TEST_P(BulletRotor, ThrustAtItsArmGivesRCrossF) {
  const int i = GetParam();
  const Airframe a;
  RigidState start;
  start.q_WB = QuaternionFromEuler({0.2, -0.1, 0.7});  // a tilted body: the body-axes torque must not change
  PlantInput in;
  in.w_radps = {0.0, 0.0, 0.0, 0.0};
  in.w_radps[i] = 950.0;
  const double F = a.kt_Ns2 * 950.0 * 950.0;
  const Eigen::Vector3d want = RotorPosition_B(a, i).cross(Eigen::Vector3d(0.0, 0.0, F)) +
                               Eigen::Vector3d(0.0, 0.0, -RotorSpinSign(i) * a.kd_Nms2 * 950.0 * 950.0);
  const Eigen::Vector3d got = MeasuredTorque_B(a, start, in);
  ExpectTorqueNear(got, want);

  // The signs of SPEC §1: left rotors (1, 2) roll +, front rotors (1, 4) pitch - (nose up), CCW (1, 3) yaw -.
  const double roll_sign = (i == 0 || i == 1) ? 1.0 : -1.0;
  const double pitch_sign = (i == 0 || i == 3) ? -1.0 : 1.0;
  EXPECT_EQ(std::copysign(1.0, got.x()), roll_sign);
  EXPECT_EQ(std::copysign(1.0, got.y()), pitch_sign);
  EXPECT_EQ(std::copysign(1.0, got.z()), -RotorSpinSign(i));
}

INSTANTIATE_TEST_SUITE_P(EachRotor, BulletRotor, ::testing::Range(0, kRotorCount),
                         [](const auto& p) { return "rotor" + std::to_string(p.param + 1); });

TEST(BulletPlant, DragTorquesOfCounterClockwiseRotorsYawTheBodyClockwise) {
  const Airframe a;
  PlantInput in;
  in.w_radps = {1000.0, 0.0, 1000.0, 0.0};  // 1 and 3 are opposite: their thrust torques cancel
  const Eigen::Vector3d got = MeasuredTorque_B(a, RigidState{}, in);
  // Reaction of two CCW rotors: -2 kd w² about +z.
  ExpectTorqueNear(got, Eigen::Vector3d(0.0, 0.0, -2.0 * a.kd_Nms2 * 1e6));
  EXPECT_LT(got.z(), 0.0);
}

TEST(BulletPlant, OffsetForceGivesRCrossFInBodyAxesAtCombinedAngles) {
  const Airframe a;
  RigidState start;
  start.q_WB = QuaternionFromEuler({0.3, -0.25, 0.4});
  PlantInput in;
  in.w_radps = {0.0, 0.0, 0.0, 0.0};
  in.f_dist = Eigen::Vector3d(0.0, 0.0, -0.2);     // world down, like a weight
  in.p_dist_B = Eigen::Vector3d(0.08, 0.19, 0.0);  // Loxe and Loye both non-zero
  const Eigen::Vector3d want = in.p_dist_B.cross(start.q_WB.conjugate() * in.f_dist);
  ExpectTorqueNear(MeasuredTorque_B(a, start, in), want);
  // Every component is non-zero at these angles, so the whole vector is checked.
  EXPECT_GT(want.cwiseAbs().minCoeff(), 1e-3);
}

TEST(BulletPlant, BodyFrameDisturbanceTurnsWithTheBody) {
  const Airframe a;
  RigidState start;
  start.q_WB = QuaternionFromEuler({0.3, -0.25, 0.4});
  PlantInput in;
  in.w_radps = {0.0, 0.0, 0.0, 0.0};
  in.f_dist = Eigen::Vector3d(0.0, 0.0, -0.2);
  in.dist_frame = ForceFrame::kBody;
  in.p_dist_B = Eigen::Vector3d(0.08, 0.19, 0.0);
  ExpectTorqueNear(MeasuredTorque_B(a, start, in), in.p_dist_B.cross(in.f_dist));
}

TEST(BulletPlant, FreeBodyFallsWithGravity) {
  const Airframe a;
  BulletPlant plant(a, Translation::kFree);
  PlantInput in;
  in.w_radps = {0.0, 0.0, 0.0, 0.0};
  const int n = 100;
  for (int k = 0; k < n; ++k) plant.Step(in, kDt);
  // Semi-implicit Euler: v_n = -g n dt exactly; z_n = -g dt² n(n+1)/2 (one step ahead of the midpoint rule).
  EXPECT_NEAR(plant.state().v_WB_W.z(), -a.gravity_mps2 * n * kDt, 1e-12);  // rounding over 100 sums
  EXPECT_NEAR(plant.state().p_WB_W.z(), -a.gravity_mps2 * kDt * kDt * n * (n + 1) / 2.0, 1e-12);
}

TEST(BulletPlant, LockedTranslationKeepsTheCentreOfMassInPlace) {
  const Airframe a;
  BulletPlant plant(a, Translation::kLocked);
  RigidState start;
  start.p_WB_W = Eigen::Vector3d(1.0, 2.0, 3.0);
  plant.Reset(start);
  PlantInput in;
  in.w_radps = {0.0, 0.0, 2000.0, 0.0};  // net force and torque
  for (int k = 0; k < 50; ++k) plant.Step(in, kDt);
  EXPECT_EQ(plant.state().p_WB_W, start.p_WB_W);
  EXPECT_EQ(plant.state().v_WB_W, Eigen::Vector3d::Zero());
  EXPECT_GT(plant.state().w_WB_B.norm(), 0.1);  // while it still rotates
}

}  // namespace
}  // namespace xquad
