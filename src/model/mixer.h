#pragma once
// Allocation (rotor speeds² -> thrust and body torques; paper eq. 9 for x4) and its inverse, the mixer.
// Built from the airframe's rotor rows, so any layout of up to kMaxRotors rotors.

#include <Eigen/Core>

#include "model/airframe.h"
#include "model/rotor_speeds.h"

namespace xquad {

/// Collective thrust and body torques, body frame FLU.
struct Wrench {
  double u1_N = 0.0;                     ///< total thrust along body +z [N]
  Eigen::Vector3d tau_B{0.0, 0.0, 0.0};  ///< torque about body x, y, z [N m]
};

/// The 4×N map from w_i² to (u1, τx, τy, τz): rows thrust, roll, pitch, yaw; column i is rotor i.
using AllocationMatrix = Eigen::Matrix<double, 4, Eigen::Dynamic, Eigen::ColMajor, 4, kMaxRotors>;

/// The allocation of airframe `a`: u1 = Σ kt_i w_i², (τx, τy) = Σ kt_i (p_y, -p_x) w_i², τz = Σ -s_i kd_i w_i².
AllocationMatrix Allocation(const Airframe& a);

/// Thrust and torques that rotor speeds w produce (the allocation applied to w²).
Wrench Allocate(const AllocationMatrix& allocation, const RotorSpeeds& w_radps);

/// Result of mixing one wrench command.
struct MixResult {
  RotorSpeeds w_radps;     ///< rotor speeds after clamping [rad/s]
  bool saturated = false;  ///< a w² was clamped at 0 or at w_max²
};

/// Inverse allocation with clamping at 0 and (when set) at w_max: the exact inverse for four rotors, the
/// minimum-norm least-squares solution Aᵀ(AAᵀ)⁻¹ for more.
class Mixer {
 public:
  explicit Mixer(const Airframe& a);
  /// Rotor speeds that produce `cmd`, clamped to the feasible range.
  MixResult Mix(const Wrench& cmd) const;
  const AllocationMatrix& allocation() const { return allocation_; }
  int rotor_count() const { return static_cast<int>(allocation_.cols()); }

 private:
  AllocationMatrix allocation_;
  Eigen::Matrix<double, Eigen::Dynamic, 4, Eigen::ColMajor, kMaxRotors, 4> inverse_;
  double w_max_sq_;  // +inf when there is no limit
};

}  // namespace xquad
