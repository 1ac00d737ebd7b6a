#pragma once
// Rotor and disturbance loads, shared by every plant so that all of them receive the same forces.

#include <Eigen/Core>

#include "model/airframe.h"
#include "plant/plant.h"

namespace xquad {

/// Thrust of one rotor along body +z, kt w² [N].
double RotorThrustN(const Airframe& a, double w_radps);

/// Reaction (drag) torque of rotor i about body +z, -s_i kd w² [N m].
double RotorDragTorqueNm(const Airframe& a, int i, double w_radps);

/// The disturbance force expressed in world axes, given the attitude R_WB [N].
Eigen::Vector3d DisturbanceForce_W(const PlantInput& in, const Eigen::Matrix3d& R_WB);

/// Sum of rotor and disturbance loads (gravity excluded) at the centre of mass.
struct BodyLoads {
  Eigen::Vector3d f_W{0.0, 0.0, 0.0};    ///< total force, world axes [N]
  Eigen::Vector3d tau_B{0.0, 0.0, 0.0};  ///< total torque about the centre of mass, body axes [N m]
};

/// Loads of rotors (thrust at r_i, drag about z) and of the offset disturbance force.
/// For plants that integrate the equations themselves; the Bullet plant applies each force at its point.
BodyLoads TotalLoads(const Airframe& a, const PlantInput& in, const Eigen::Matrix3d& R_WB);

}  // namespace xquad
