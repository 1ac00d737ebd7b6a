#include "plant/rigid_plant.h"

#include <gtest/gtest.h>

#include <cmath>

#include "model/attitude.h"
#include "plant/rotor_wrench.h"
#include "test_support.h"

namespace xquad {
namespace {

using test::AsymmetricAirframe;
using test::NoLoads;

constexpr double kDt = 1e-3;  // [s]

void Advance(Plant* plant, const PlantInput& in, double duration_s) {
  const long long n = std::llround(duration_s / kDt);
  for (long long k = 0; k < n; ++k) plant->Step(in, kDt);
}

Eigen::Vector3d AngularMomentum_W(const Airframe& a, const RigidState& s) {
  return s.q_WB * (InertiaMatrix(a) * s.w_WB_B);
}

double RotationalEnergyJ(const Airframe& a, const RigidState& s) {
  return 0.5 * s.w_WB_B.dot(InertiaMatrix(a) * s.w_WB_B);
}

// A tumbling body: spin mostly about z with a large wobble, from a tilted attitude.
RigidState Tumbling() {
  RigidState s;
  s.q_WB = QuaternionFromEuler({0.3, -0.2, 0.5});
  s.w_WB_B = Eigen::Vector3d(1.0, 0.5, 3.0);
  return s;
}

TEST(RigidPlant, TorqueFreeTumblingConservesAngularMomentum) {
  const Airframe a = AsymmetricAirframe();
  RigidPlant plant(a, Translation::kLocked);
  plant.Reset(Tumbling());
  const Eigen::Vector3d L0 = AngularMomentum_W(a, plant.state());
  Advance(&plant, NoLoads(), 10.0);
  // RK4's local error ~ (|w| dt)^5 ≈ 3e-13 per step, 1e4 steps; bound 1e-9 relative.
  EXPECT_LT((AngularMomentum_W(a, plant.state()) - L0).norm() / L0.norm(), 1e-9);
}

TEST(RigidPlant, TorqueFreeTumblingConservesEnergy) {
  const Airframe a = AsymmetricAirframe();
  RigidPlant plant(a, Translation::kLocked);
  plant.Reset(Tumbling());
  const double E0 = RotationalEnergyJ(a, plant.state());
  Advance(&plant, NoLoads(), 10.0);
  // Same RK4 bound as the momentum: 1e-9 relative.
  EXPECT_LT(std::abs(RotationalEnergyJ(a, plant.state()) - E0) / E0, 1e-9);
}

TEST(RigidPlant, IntermediateAxisSpinFlips) {
  // Dzhanibekov: a spin about the intermediate axis (y) grows any perturbation at the rate
  // λ = w sqrt((Iyy - Ixx)(Izz - Iyy) / (Ixx Izz)) ≈ 1.7 /s for w = 3 rad/s, so 1e-3 grows to O(1) in ~4 s.
  const Airframe a = AsymmetricAirframe();
  RigidPlant plant(a, Translation::kLocked);
  RigidState s;
  s.w_WB_B = Eigen::Vector3d(1e-3, 3.0, 1e-3);
  plant.Reset(s);
  double q_min = s.w_WB_B.y();
  for (int k = 0; k < 10000; ++k) {
    plant.Step(NoLoads(), kDt);
    q_min = std::min(q_min, plant.state().w_WB_B.y());
  }
  // A flip reverses the spin in the body: q reaches near -3 rad/s (Iyy q² ≤ 2E bounds it by 3).
  EXPECT_LT(q_min, -0.9 * s.w_WB_B.y());
}

TEST(RigidPlant, MajorAxisSpinStaysStable) {
  // The same perturbation about the major axis (z) stays small: that spin is stable.
  const Airframe a = AsymmetricAirframe();
  RigidPlant plant(a, Translation::kLocked);
  RigidState s;
  s.w_WB_B = Eigen::Vector3d(1e-3, 1e-3, 3.0);
  plant.Reset(s);
  Advance(&plant, NoLoads(), 10.0);
  // Bounded precession: the transverse rate stays of the size of the perturbation (a few 1e-3 rad/s).
  EXPECT_LT(plant.state().w_WB_B.head<2>().norm(), 1e-2);
}

TEST(RigidPlant, FreeFallMatchesClosedForm) {
  const Airframe a = AsymmetricAirframe();
  RigidPlant plant(a, Translation::kFree);
  RigidState s;
  s.p_WB_W = Eigen::Vector3d(0.5, -1.0, 10.0);
  s.v_WB_W = Eigen::Vector3d(1.0, -2.0, 3.0);
  plant.Reset(s);
  const double t = 2.0;
  Advance(&plant, NoLoads(), t);
  const Eigen::Vector3d g(0.0, 0.0, -a.gravity_mps2);
  // RK4 is exact on a quadratic in t: only rounding over 2000 steps remains, far below 1e-9.
  EXPECT_LT((plant.state().p_WB_W - (s.p_WB_W + s.v_WB_W * t + 0.5 * g * t * t)).norm(), 1e-9);
  EXPECT_LT((plant.state().v_WB_W - (s.v_WB_W + g * t)).norm(), 1e-9);
}

TEST(RigidPlant, ConstantThrustMatchesClosedForm) {
  // Four equal rotors at a tilted attitude: no torque, so the thrust direction stays fixed and the
  // acceleration is constant, a = R_WB e_z 4 kt w² / m + g.
  const Airframe a = AsymmetricAirframe();
  RigidPlant plant(a, Translation::kFree);
  RigidState s;
  s.q_WB = QuaternionFromEuler({0.3, -0.2, 0.1});
  s.v_WB_W = Eigen::Vector3d(0.2, 0.0, -0.5);
  plant.Reset(s);
  PlantInput in;
  in.w_radps = RotorSpeeds(4, 1000.0);
  const double t = 2.0;
  Advance(&plant, in, t);
  const Eigen::Vector3d acc = s.q_WB * Eigen::Vector3d(0.0, 0.0, 4.0 * a.kt_Ns2 * 1000.0 * 1000.0 / a.mass_kg) +
                              Eigen::Vector3d(0.0, 0.0, -a.gravity_mps2);
  // Exact for RK4 (quadratic in t); the rotor torques cancel to rounding (~1e-18 N m).
  EXPECT_LT((plant.state().p_WB_W - (s.p_WB_W + s.v_WB_W * t + 0.5 * acc * t * t)).norm(), 1e-9);
  EXPECT_LT((plant.state().v_WB_W - (s.v_WB_W + acc * t)).norm(), 1e-9);
  EXPECT_LT(plant.state().q_WB.angularDistance(s.q_WB), 1e-9);
}

TEST(RigidPlant, OffsetForceTorqueIsRxF) {
  // From rest, a world -z force F at p_B: the first step's rate change is h I⁻¹ (p_B × F) up to O(h²).
  const Airframe a = AsymmetricAirframe();
  RigidPlant plant(a, Translation::kLocked);
  plant.Reset(RigidState{});
  PlantInput in = NoLoads();
  const Eigen::Vector3d f_W(0.0, 0.0, -0.2);
  const Eigen::Vector3d p_B(0.05, 0.19, 0.0);
  in.loads.AddForce({f_W, ForceFrame::kWorld, p_B});
  const double h = 1e-5;
  plant.Step(in, h);
  const Eigen::Vector3d expected = InertiaMatrix(a).inverse() * p_B.cross(f_W) * h;
  // The attitude turns by h² α / 2 ≈ 2e-10 rad within the step, so the torque changes by that relative amount.
  EXPECT_LT((plant.state().w_WB_B - expected).norm(), 1e-8 * expected.norm());
  EXPECT_LT(expected.x(), 0.0);  // the force at +y pushes the left side down: negative roll rate (FLU axes)
}

TEST(RigidPlant, LockedTranslationKeepsPosition) {
  const Airframe a = AsymmetricAirframe();
  RigidPlant plant(a, Translation::kLocked);
  RigidState s;
  s.p_WB_W = Eigen::Vector3d(1.0, 2.0, 3.0);
  plant.Reset(s);
  Advance(&plant, NoLoads(), 1.0);            // free fall, were it not locked
  EXPECT_EQ(plant.state().p_WB_W, s.p_WB_W);  // untouched, bit for bit
  EXPECT_EQ(plant.state().v_WB_W, Eigen::Vector3d::Zero().eval());
}

// Locked, p and v are not integrated but given what RK4 would make of them, x + h·0: the same values, and a start
// at -0 comes out as +0 (IEEE 754: -0 + +0 = +0), so the printed "-0" of a start does not survive a step.
TEST(RigidPlant, LockedTranslationIsXPlusZero) {
  RigidPlant plant(AsymmetricAirframe(), Translation::kLocked);
  RigidState s;
  s.p_WB_W = Eigen::Vector3d(-0.0, 2.0, -0.0);
  s.v_WB_W = Eigen::Vector3d(-0.0, 0.0, 0.0);
  plant.Reset(s);
  Advance(&plant, NoLoads(), 0.01);
  EXPECT_FALSE(std::signbit(plant.state().p_WB_W.x()));
  EXPECT_FALSE(std::signbit(plant.state().p_WB_W.z()));
  EXPECT_FALSE(std::signbit(plant.state().v_WB_W.x()));
  EXPECT_EQ(plant.state().p_WB_W.y(), 2.0);
}

TEST(RigidPlant, SetMassPropertiesScalesTheResponse) {
  // One step from rest under a constant body torque about one principal axis: the rate stays on that axis, so
  // w_B × I w_B is exactly zero and ẇ = τ / I is constant over the step; RK4 is exact for a constant
  // derivative, w(h) = h τ / I, to rounding. With the inertia doubled, half of that.
  const Airframe a = AsymmetricAirframe();
  const Eigen::Vector3d I(a.inertia_kgm2[0], a.inertia_kgm2[1], a.inertia_kgm2[2]);
  const double tau = 0.02;  // [N m]
  for (int axis = 0; axis < 3; ++axis) {
    SCOPED_TRACE(axis);
    PlantInput in = NoLoads();
    in.loads.AddTorque({tau * Eigen::Vector3d::Unit(axis), ForceFrame::kBody});
    auto angular_acceleration = [&](const Eigen::Vector3d& inertia) {
      RigidPlant plant(a, Translation::kLocked);
      plant.Reset(RigidState{});
      plant.SetMassProperties({a.mass_kg, inertia.asDiagonal()});
      plant.Step(in, kDt);
      return Eigen::Vector3d(plant.state().w_WB_B / kDt);
    };
    const Eigen::Vector3d alpha = angular_acceleration(I);
    const Eigen::Vector3d alpha_doubled = angular_acceleration(2.0 * I);
    const double want = tau / I[axis];  // 2, 1, 0.667 rad/s²
    // A handful of operations on O(1) numbers: 1e-12 relative is far above rounding.
    EXPECT_NEAR(alpha[axis], want, 1e-12 * want);
    EXPECT_NEAR(alpha_doubled[axis], 0.5 * want, 1e-12 * 0.5 * want);
    EXPECT_NEAR(alpha_doubled[axis], 0.5 * alpha[axis], 1e-12 * 0.5 * want);
    // The other axes stay exactly at rest.
    EXPECT_EQ(alpha_doubled[(axis + 1) % 3], 0.0);
    EXPECT_EQ(alpha_doubled[(axis + 2) % 3], 0.0);
  }
}

}  // namespace
}  // namespace xquad
