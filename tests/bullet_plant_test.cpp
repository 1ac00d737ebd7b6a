#include "plant/bullet_plant.h"

#include <gtest/gtest.h>

#include <cmath>
#include <thread>
#include <vector>

#include "model/attitude.h"
#include "model/extra_body.h"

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

// Four rotor speeds, in rotor order [rad/s].
RotorSpeeds Speeds(double w1, double w2, double w3, double w4) {
  RotorSpeeds w(4, 0.0);
  w[0] = w1;
  w[1] = w2;
  w[2] = w3;
  w[3] = w4;
  return w;
}

class BulletRotor : public ::testing::TestWithParam<int> {};

TEST_P(BulletRotor, ThrustAtItsArmGivesRCrossF) {
  const int i = GetParam();
  const Airframe a;
  RigidState start;
  start.q_WB = QuaternionFromEuler({0.2, -0.1, 0.7});  // a tilted body: the body-axes torque must not change
  const RotorSet rotors = Rotors(a);
  const Rotor& rotor = rotors[i];
  PlantInput in;
  in.w_radps = RotorSpeeds(4, 0.0);
  in.w_radps[i] = 950.0;
  const double F = a.kt_Ns2 * 950.0 * 950.0;
  const Eigen::Vector3d want = rotor.p_BR_B.cross(Eigen::Vector3d(0.0, 0.0, F)) +
                               Eigen::Vector3d(0.0, 0.0, -rotor.spin * a.kd_Nms2 * 950.0 * 950.0);
  const Eigen::Vector3d got = MeasuredTorque_B(a, start, in);
  ExpectTorqueNear(got, want);

  // The sign conventions of body axes FLU: left rotors (1, 2) roll +, front rotors (1, 4) pitch - (nose up),
  // CCW (1, 3) yaw -.
  const double roll_sign = (i == 0 || i == 1) ? 1.0 : -1.0;
  const double pitch_sign = (i == 0 || i == 3) ? -1.0 : 1.0;
  EXPECT_EQ(std::copysign(1.0, got.x()), roll_sign);
  EXPECT_EQ(std::copysign(1.0, got.y()), pitch_sign);
  EXPECT_EQ(std::copysign(1.0, got.z()), -rotor.spin);
}

// The x layout's four rotors.
INSTANTIATE_TEST_SUITE_P(EachRotor, BulletRotor, ::testing::Range(0, 4),
                         [](const auto& p) { return "rotor" + std::to_string(p.param + 1); });

TEST(BulletPlant, DragTorquesOfCounterClockwiseRotorsYawTheBodyClockwise) {
  const Airframe a;
  PlantInput in;
  in.w_radps = Speeds(1000.0, 0.0, 1000.0, 0.0);  // 1 and 3 are opposite: their thrust torques cancel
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
  in.w_radps = RotorSpeeds(4, 0.0);
  const Eigen::Vector3d f_W(0.0, 0.0, -0.2);   // world down, like a weight
  const Eigen::Vector3d p_B(0.08, 0.19, 0.0);  // Loxe and Loye both non-zero
  in.loads.AddForce({f_W, ForceFrame::kWorld, p_B});
  const Eigen::Vector3d want = p_B.cross(start.q_WB.conjugate() * f_W);
  ExpectTorqueNear(MeasuredTorque_B(a, start, in), want);
  // Every component is non-zero at these angles, so the whole vector is checked.
  EXPECT_GT(want.cwiseAbs().minCoeff(), 1e-3);
}

TEST(BulletPlant, BodyFrameDisturbanceTurnsWithTheBody) {
  const Airframe a;
  RigidState start;
  start.q_WB = QuaternionFromEuler({0.3, -0.25, 0.4});
  PlantInput in;
  in.w_radps = RotorSpeeds(4, 0.0);
  const Eigen::Vector3d f_B(0.0, 0.0, -0.2);
  const Eigen::Vector3d p_B(0.08, 0.19, 0.0);
  in.loads.AddForce({f_B, ForceFrame::kBody, p_B});
  ExpectTorqueNear(MeasuredTorque_B(a, start, in), p_B.cross(f_B));
}

TEST(BulletPlant, FreeBodyFallsWithGravity) {
  const Airframe a;
  BulletPlant plant(a, Translation::kFree);
  PlantInput in;
  in.w_radps = RotorSpeeds(4, 0.0);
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
  in.w_radps = Speeds(0.0, 0.0, 2000.0, 0.0);  // net force and torque
  for (int k = 0; k < 50; ++k) plant.Step(in, kDt);
  EXPECT_EQ(plant.state().p_WB_W, start.p_WB_W);
  EXPECT_EQ(plant.state().v_WB_W, Eigen::Vector3d::Zero());
  EXPECT_GT(plant.state().w_WB_B.norm(), 0.1);  // while it still rotates
}

TEST(BulletPlant, SetMassPropertiesScalesTheResponse) {
  // One step from rest under a constant body torque τ_B. Bullet's semi-implicit Euler sets ω(dt) = I_W⁻¹ τ_W dt:
  // at rest the gyroscopic term vanishes, so for a constant torque the step's first-order error is zero. The step
  // then turns the body about ω itself, which leaves ω's body components as they are, so
  // w_B(dt) / dt = I⁻¹ τ_B = τ / I per axis, to rounding. With the inertia doubled, half of that.
  Airframe a;
  a.inertia_kgm2 = {0.01, 0.02, 0.03};  // three distinct moments: the world-frame tensor must follow the attitude
  RigidState start;
  start.q_WB = QuaternionFromEuler({0.3, -0.25, 0.4});
  const Eigen::Vector3d tau_B(0.02, -0.03, 0.01);  // about every axis [N m]
  PlantInput in;
  in.w_radps = RotorSpeeds(4, 0.0);
  in.loads.AddTorque({tau_B, ForceFrame::kBody});
  const Eigen::Vector3d I(a.inertia_kgm2[0], a.inertia_kgm2[1], a.inertia_kgm2[2]);

  auto angular_acceleration = [&](const Eigen::Vector3d& inertia) {
    BulletPlant plant(a, Translation::kLocked);
    plant.Reset(start);
    plant.SetMassProperties({a.mass_kg, inertia.asDiagonal()});  // at the tilted attitude, after Reset
    plant.Step(in, kDt);
    return Eigen::Vector3d(plant.state().w_WB_B / kDt);
  };
  const Eigen::Vector3d alpha = angular_acceleration(I);
  const Eigen::Vector3d alpha_doubled = angular_acceleration(2.0 * I);
  const Eigen::Vector3d want = tau_B.cwiseQuotient(I);  // 2, -1.5, 0.333 rad/s²
  // Rounding only, as for the torques above: 1e-9 relative.
  EXPECT_LT((alpha - want).norm(), 1e-9 * want.norm()) << alpha.transpose();
  EXPECT_LT((alpha_doubled - 0.5 * want).norm(), 1e-9 * 0.5 * want.norm()) << alpha_doubled.transpose();
  EXPECT_LT((alpha_doubled - 0.5 * alpha).norm(), 1e-9 * 0.5 * alpha.norm());
}

// Every number of the states a free airframe with a sphere on a rod passes through in `steps` steps of an uneven
// input: the rod swings and the joint works.
std::vector<double> SwingTrace(int steps) {
  BulletPlant plant(Airframe{}, Translation::kFree);
  ExtraBody sphere;
  sphere.mass_kg = 0.1;
  sphere.radius_m = 0.02;
  sphere.p_BA_B = {0.0, 0.0, -0.05};
  sphere.p_SA_S = {0.0, 0.0, 0.5};
  sphere.q_WS = Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitX()));
  const int i = plant.AddBody(sphere);
  PlantInput in;
  in.w_radps = Speeds(950.0, 930.0, 955.0, 940.0);
  std::vector<double> trace;
  for (int k = 0; k < steps; ++k) {
    plant.Step(in, kDt);
    const RigidState& s = plant.state();
    const ExtraBodyState b = plant.body_state(i);
    for (const double v : {s.q_WB.w(), s.q_WB.x(), s.q_WB.y(), s.q_WB.z()}) trace.push_back(v);
    for (const Eigen::Vector3d& v : {s.w_WB_B, s.p_WB_W, s.v_WB_W, b.p_WS_W, b.v_WS_W, b.f_A_W}) {
      trace.insert(trace.end(), v.data(), v.data() + 3);
    }
  }
  return trace;
}

// A thread keeps Bullet's collision dispatcher from world to world: a world made after others (jointed and plain)
// runs bit for bit as the first one of a fresh thread did.
TEST(BulletPlant, AWorldAfterOthersRunsAsTheFirstOneDid) {
  std::vector<double> first, again;
  std::thread([&] {
    first = SwingTrace(500);
    {
      BulletPlant plain(Airframe{}, Translation::kLocked);
      PlantInput in;
      in.w_radps = Speeds(960.0, 900.0, 960.0, 900.0);
      for (int k = 0; k < 100; ++k) plain.Step(in, kDt);
    }
    SwingTrace(200);
    again = SwingTrace(500);
  }).join();
  ASSERT_EQ(first.size(), again.size());
  for (size_t k = 0; k < first.size(); ++k) ASSERT_EQ(first[k], again[k]) << "number " << k;
}

}  // namespace
}  // namespace xquad
