#pragma once
// Allocation (rotor speeds² -> thrust and body torques, SPEC §2 / paper eq. 9) and its inverse, the mixer.

#include <Eigen/Core>
#include <array>

#include "model/airframe.h"

namespace xquad {

/// Collective thrust and body torques, body frame FLU.
struct Wrench {
  double u1_N = 0.0;                     ///< total thrust along body +z [N]
  Eigen::Vector3d tau_B{0.0, 0.0, 0.0};  ///< torque about body x, y, z [N m]
};

/// Rotor speeds of the four rotors, 1..4 in SPEC §1 order [rad/s].
using RotorSpeeds = std::array<double, kRotorCount>;

/// The 4x4 map from w_i² to (u1, τx, τy, τz): rows thrust, roll, pitch, yaw.
Eigen::Matrix4d AllocationMatrix(const Airframe& a);

/// Thrust and torques that rotor speeds w produce (the allocation applied to w²).
Wrench Allocate(const Eigen::Matrix4d& allocation, const RotorSpeeds& w_radps);

/// Result of mixing one wrench command.
struct MixResult {
  RotorSpeeds w_radps{};   ///< rotor speeds after clamping [rad/s]
  bool saturated = false;  ///< a w² was clamped at 0 or at w_max²
};

/// Inverse allocation with clamping at 0 and (when set) at w_max.
class Mixer {
 public:
  explicit Mixer(const Airframe& a);
  /// Rotor speeds that produce `cmd`, clamped to the feasible range.
  MixResult Mix(const Wrench& cmd) const;
  const Eigen::Matrix4d& allocation() const { return allocation_; }

 private:
  Eigen::Matrix4d allocation_;
  Eigen::Matrix4d inverse_;
  double w_max_sq_;  // +inf when there is no limit
};

}  // namespace xquad
