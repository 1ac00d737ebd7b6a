#include "plant/rotor_wrench.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "test_support.h"

namespace xquad {
namespace {

// Loads are O(1) N and N m built from a handful of products: 1e-12 is far above double round-off.
constexpr double kTol = 1e-12;

Eigen::Matrix3d Rx(double a) { return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitX()).toRotationMatrix(); }
Eigen::Matrix3d Ry(double a) { return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitY()).toRotationMatrix(); }

void ExpectNear(const Eigen::Vector3d& got, const Eigen::Vector3d& want, double tol) {
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(got[k], want[k], tol) << "component " << k;
}

TEST(RotorWrench, HoverSpeedsGiveWeightAlongBodyZAndNoTorque) {
  const Airframe a;  // Table 1: m g = 1.05 · 9.81 = 10.3005 N
  PlantInput in = test::NoLoads();
  in.w_radps = RotorSpeeds(4, std::sqrt(a.mass_kg * a.gravity_mps2 / (4.0 * a.kt_Ns2)));
  const Eigen::Matrix3d R_WB = Rx(0.3) * Ry(-0.2);
  const BodyLoads l = TotalLoads(Rotors(a), in, R_WB);
  ExpectNear(l.f_W, R_WB * Eigen::Vector3d(0.0, 0.0, 10.3005), kTol);
  // r × F cancels over the symmetric arms and the drags of CCW and CW pairs cancel.
  ExpectNear(l.tau_B, Eigen::Vector3d::Zero(), kTol);
}

TEST(RotorWrench, OneRotorGivesRCrossFPlusItsDrag) {
  const Airframe a;
  // w = 1000 rad/s: F = kt w² = 3.122 N; |r_x| = |r_y| = L sin 45° = 0.190918830920368 m;
  // L sin45° F = 0.596048590133388 N m; drag kd w² = 0.01759 N m.
  const double t = 0.596048590133388, d = 0.01759;
  // Rotor i, body axes FLU: 1 front-left CCW, 2 back-left CW, 3 back-right CCW, 4 front-right CW.
  // r × (0,0,F) = (r_y F, -r_x F, 0); drag about z is -s_i kd w².
  const Eigen::Vector3d want[4] = {{t, -t, -d}, {t, t, d}, {-t, t, -d}, {-t, -t, d}};
  const RotorSet rotors = Rotors(a);
  ASSERT_EQ(rotors.count, 4);
  for (int i = 0; i < rotors.count; ++i) {
    PlantInput in = test::NoLoads();
    in.w_radps[i] = 1000.0;
    const BodyLoads l = TotalLoads(rotors, in, Eigen::Matrix3d::Identity());
    SCOPED_TRACE(i + 1);
    ExpectNear(l.f_W, Eigen::Vector3d(0.0, 0.0, 3.122), kTol);
    ExpectNear(l.tau_B, want[i], kTol);
  }
}

TEST(RotorWrench, WorldDisturbanceTorqueIsPCrossRtF) {
  const Airframe a;
  const RotorSet rotors = Rotors(a);
  PlantInput in = test::NoLoads();
  // 0.2 N world-down at (0, 0.19, 0).
  in.loads.AddForce({Eigen::Vector3d(0.0, 0.0, -0.2), ForceFrame::kWorld, Eigen::Vector3d(0.0, 0.190, 0.0)});

  // Level: p × F = (0, 0.19, 0) × (0, 0, -0.2) = (-0.038, 0, 0).
  ExpectNear(TotalLoads(rotors, in, Eigen::Matrix3d::Identity()).tau_B, {-0.038, 0.0, 0.0}, kTol);

  // Roll 90°: body +y points world-up, so world-down is body -y, parallel to p: no torque.
  const BodyLoads roll = TotalLoads(rotors, in, Rx(M_PI / 2));
  ExpectNear(roll.tau_B, Eigen::Vector3d::Zero(), kTol);
  ExpectNear(roll.f_W, {0.0, 0.0, -0.2}, kTol);

  // Pitch 90°: body +x points world-down, so F_B = (0.2, 0, 0) and p × F_B = (0, 0, -0.19 · 0.2).
  ExpectNear(TotalLoads(rotors, in, Ry(M_PI / 2)).tau_B, {0.0, 0.0, -0.038}, kTol);
}

TEST(RotorWrench, BodyDisturbanceIgnoresAttitude) {
  const Airframe a;
  const RotorSet rotors = Rotors(a);
  PlantInput in = test::NoLoads();
  // 0.2 N along body -z at (0, 0.19, 0).
  in.loads.AddForce({Eigen::Vector3d(0.0, 0.0, -0.2), ForceFrame::kBody, Eigen::Vector3d(0.0, 0.190, 0.0)});
  for (const Eigen::Matrix3d& R_WB : {Eigen::Matrix3d(Eigen::Matrix3d::Identity()), Rx(M_PI / 2), Ry(0.7)}) {
    ExpectNear(TotalLoads(rotors, in, R_WB).tau_B, {-0.038, 0.0, 0.0}, kTol);
  }
  // Its world force does turn with the body: at roll 90°, body -z is world +y.
  ExpectNear(TotalLoads(rotors, in, Rx(M_PI / 2)).f_W, {0.0, 0.2, 0.0}, kTol);
}

// The sum written out for thrust along z is the full sum of p × F_B over the rotors, bit for bit: hubs off the
// rotor plane (p_z ≠ 0), on an axis (p_x or p_y = 0, where a product is ±0), stopped rotors and both spins.
TEST(RotorWrench, SumMatchesTheFullCrossProductBitForBit) {
  RotorSet rotors;
  const double p[][3] = {{0.19, 0.19, 0.02}, {-0.2, 0.0, -0.03},  {0.0, -0.25, 0.0},
                         {-0.0, 0.21, 0.01}, {-0.17, -0.23, 0.0}, {0.3, -0.0, -0.05}};
  rotors.count = 6;
  for (int i = 0; i < rotors.count; ++i) {
    Rotor& r = rotors.rotor[static_cast<size_t>(i)];
    r.p_BR_B = Eigen::Vector3d(p[i][0], p[i][1], p[i][2]);
    r.spin = i % 2 == 0 ? 1.0 : -1.0;
    r.kt_Ns2 = 3.1e-6 * (1.0 + 0.1 * i);
    r.kd_Nms2 = 7.5e-8 * (1.0 + 0.05 * i);
  }
  for (const double w_scale : {0.0, 1.0, 731.3}) {
    RotorSpeeds w(rotors.count, 0.0);
    for (int i = 0; i < rotors.count; ++i) w[i] = i == 2 ? 0.0 : w_scale * (1.0 + 0.37 * i);
    RotorLoads want;
    for (int i = 0; i < rotors.count; ++i) {
      const Eigen::Vector3d F_B(0.0, 0.0, RotorThrustN(rotors[i], w[i]));
      want.f_B += F_B;
      want.tau_B += rotors[i].p_BR_B.cross(F_B);
      want.tau_B.z() += RotorDragTorqueNm(rotors[i], w[i]);
    }
    const RotorLoads got = SumRotorLoads(rotors, w);
    for (int k = 0; k < 3; ++k) {
      EXPECT_TRUE(test::SameBits(got.f_B[k], want.f_B[k])) << "f_B " << k << " at scale " << w_scale;
      EXPECT_TRUE(test::SameBits(got.tau_B[k], want.tau_B[k])) << "tau_B " << k << " at scale " << w_scale;
    }
  }
}

}  // namespace
}  // namespace xquad
