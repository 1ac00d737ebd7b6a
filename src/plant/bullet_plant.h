#pragma once
// The Bullet plant: one btRigidBody in a btDiscreteDynamicsWorld, double precision. Bullet types stay in the .cpp.

#include <memory>

#include "plant/plant.h"

namespace xquad {

/// The airframe as a Bullet rigid body. Each step, every rotor's thrust is applied as a force at its arm
/// position, the drag torques about body z, and the disturbance as a force at its offset point; the
/// engine computes the torques (r × F) and integrates.
class BulletPlant final : public Plant {
 public:
  BulletPlant(const Airframe& a, Translation translation);
  ~BulletPlant() override;
  BulletPlant(const BulletPlant&) = delete;
  BulletPlant& operator=(const BulletPlant&) = delete;

  void Reset(const RigidState& s) override;
  void Step(const PlantInput& in, double dt_s) override;
  const RigidState& state() const override { return state_; }
  void SetMassProperties(const MassProperties& m) override;

 private:
  struct World;
  void ReadState();

  RotorSet rotors_;  // hub positions, body frame [m], and coefficients; constant
  Translation translation_;
  std::unique_ptr<World> world_;
  RigidState state_;
  Eigen::Vector3d p_locked_W_{0.0, 0.0, 0.0};
};

}  // namespace xquad
