#pragma once
// The paper plant: Tamami et al. 2014's attitude model (eq. 10, eq. 16 without its coupling terms), RK4.

#include "plant/plant.h"

namespace xquad {

/// The paper's model, fed by our forces and torques (TotalLoads, in our FLU signs). Eq. 10 takes the Euler-angle
/// rates as body rates, so with (φ, θ, ψ) = roll, pitch, yaw and τ_B the body torques:
///   φ̈ = ((Iyy − Izz) θ̇ ψ̇ + τx) / Ixx,  θ̈ = ((Izz − Ixx) φ̇ ψ̇ + τy) / Iyy,  ψ̈ = ((Ixx − Iyy) φ̇ θ̇ + τz) / Izz;
/// translation (eq. 5) from the world force, v̇ = F_W / m + g. Exact for rotation about one body axis only.
/// state() reports q_WB from the Euler angles and w_WB_B = the Euler rates (the simplification itself).
class PaperPlant final : public Plant {
 public:
  PaperPlant(const Airframe& a, Translation translation);

  void Reset(const RigidState& s) override;
  void Step(const PlantInput& in, double dt_s) override;
  const RigidState& state() const override { return state_; }
  void SetMassProperties(const MassProperties& m) override;

  /// The integrated state (roll, pitch, yaw, their rates, position, velocity).
  struct EulerState {
    Eigen::Vector3d rpy_rad{0.0, 0.0, 0.0};        ///< roll, pitch, yaw; yaw not wrapped [rad]
    Eigen::Vector3d rpy_dot_radps{0.0, 0.0, 0.0};  ///< their rates [rad/s]
    Eigen::Vector3d p_WB_W{0.0, 0.0, 0.0};         ///< position [m]
    Eigen::Vector3d v_WB_W{0.0, 0.0, 0.0};         ///< velocity [m/s]
  };

 private:
  void Publish();

  Airframe airframe_;  // mass and inertia change with SetMassProperties
  RotorSet rotors_;
  Translation translation_;
  EulerState x_;
  RigidState state_;
};

}  // namespace xquad
