#pragma once
// The loads that disturbances put on the airframe for one step: forces at body points and torques, in a
// fixed-capacity list that every plant reads (no allocation per step).

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <utility>

namespace xquad {

/// Frame in which a force or torque is fixed.
enum class ForceFrame { kWorld, kBody };
inline constexpr std::pair<ForceFrame, const char*> kForceFrameNames[] = {{ForceFrame::kWorld, "world"},
                                                                          {ForceFrame::kBody, "body"}};
constexpr const auto& EnumNames(ForceFrame) { return kForceFrameNames; }

/// A force F, in `frame`, acting at the body point p_B.
struct PointForce {
  Eigen::Vector3d f{0.0, 0.0, 0.0};  ///< [N], in `frame`
  ForceFrame frame = ForceFrame::kWorld;
  Eigen::Vector3d p_B{0.0, 0.0, 0.0};  ///< point of application, body frame, from the centre of mass [m]
};

/// A pure torque, in `frame`.
struct BodyTorque {
  Eigen::Vector3d tau{0.0, 0.0, 0.0};  ///< [N m], in `frame`
  ForceFrame frame = ForceFrame::kBody;
};

/// The most forces, and the most torques, one step may carry.
inline constexpr int kMaxLoads = 32;

/// Loads of one step, in the order they were added (the Bullet plant applies them in that order).
struct Loads {
  std::array<PointForce, kMaxLoads> force{};
  std::array<BodyTorque, kMaxLoads> torque{};
  int force_count = 0;
  int torque_count = 0;

  void Clear() { force_count = torque_count = 0; }
  /// Appends a force; aborts with a message past kMaxLoads (the loader bounds what a scenario may add).
  void AddForce(const PointForce& f);
  /// Appends a torque; aborts past kMaxLoads.
  void AddTorque(const BodyTorque& t);
};

/// A force's world-frame vector at attitude R_WB [N].
inline Eigen::Vector3d Force_W(const PointForce& f, const Eigen::Matrix3d& R_WB) {
  return f.frame == ForceFrame::kWorld ? f.f : Eigen::Vector3d(R_WB * f.f);
}

/// A torque's body-frame vector at attitude R_WB [N m].
inline Eigen::Vector3d Torque_B(const BodyTorque& t, const Eigen::Matrix3d& R_WB) {
  return t.frame == ForceFrame::kBody ? t.tau : Eigen::Vector3d(R_WB.transpose() * t.tau);
}

/// The torque about the centre of mass of all the loads, body axes: Σ p_B × (R_WBᵀ F_W) + Σ τ_B [N m].
Eigen::Vector3d LoadTorque_B(const Loads& loads, const Eigen::Matrix3d& R_WB);

}  // namespace xquad
