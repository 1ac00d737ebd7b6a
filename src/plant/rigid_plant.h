#pragma once
// The rigid plant: the exact rigid-body equations of the airframe, integrated by classic RK4: the analytic reference.

#include "plant/plant.h"

namespace xquad {

/// The analytic reference. State p_WB_W, v_WB_W, q_WB, w_WB_B; derivatives
///   ṗ = v,  v̇ = F_W / m + g,  q̇ = ½ q ⊗ (0, w_B),  I ẇ_B = τ_B − w_B × I w_B  (Newton-Euler),
/// with F_W and τ_B from TotalLoads at each RK4 stage's attitude and the input held over the step.
/// The quaternion is normalised after every step. Locked translation keeps p and v at their reset values.
class RigidPlant final : public Plant {
 public:
  RigidPlant(const Airframe& a, Translation translation);

  void Reset(const RigidState& s) override;
  void Step(const PlantInput& in, double dt_s) override;
  const RigidState& state() const override { return state_; }
  void SetMassProperties(const MassProperties& m) override;

 private:
  Airframe airframe_;  // mass and inertia change with SetMassProperties
  RotorSet rotors_;
  Translation translation_;
  RigidState state_;
};

}  // namespace xquad
