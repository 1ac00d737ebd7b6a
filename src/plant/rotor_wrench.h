#pragma once
// Rotor and disturbance loads, shared by every plant so that all of them receive the same forces.

#include <Eigen/Core>

#include "model/airframe.h"
#include "plant/plant.h"

namespace xquad {

/// Thrust of one rotor along body +z, kt w² [N].
inline double RotorThrustN(const Rotor& r, double w_radps) { return r.kt_Ns2 * w_radps * w_radps; }

/// Reaction (drag) torque of one rotor about body +z, -s kd w² [N m].
inline double RotorDragTorqueNm(const Rotor& r, double w_radps) { return -r.spin * r.kd_Nms2 * w_radps * w_radps; }

/// Sum of rotor and disturbance loads (gravity excluded) at the centre of mass.
struct BodyLoads {
  Eigen::Vector3d f_W{0.0, 0.0, 0.0};    ///< total force, world axes [N]
  Eigen::Vector3d tau_B{0.0, 0.0, 0.0};  ///< total torque about the centre of mass, body axes [N m]
};

/// The rotors' loads about the centre of mass in body axes: thrust at the hubs, drag about z. They depend on the
/// speeds alone, which a step holds, so an integrator computes them once per step rather than at every stage.
struct RotorLoads {
  Eigen::Vector3d f_B{0.0, 0.0, 0.0};    ///< total thrust, body axes [N]
  Eigen::Vector3d tau_B{0.0, 0.0, 0.0};  ///< hub-offset thrust torques plus drag torques, body axes [N m]
};

/// The loads of the rotors at speeds `w_radps`, summed in rotor order.
RotorLoads SumRotorLoads(const RotorSet& rotors, const RotorSpeeds& w_radps);

/// The torque of the rotor loads (from SumRotorLoads) and of the disturbance loads at attitude R_WB, about the
/// centre of mass, body axes: τ_rotors + Σ p_B × (R_WBᵀ F_W) + Σ τ_B [N m].
[[gnu::always_inline]] inline Eigen::Vector3d TotalTorque_B(const RotorLoads& rotor, const Loads& loads,
                                                            const Eigen::Matrix3d& R_WB) {
  Eigen::Vector3d tau_B = rotor.tau_B;
  for (int i = 0; i < loads.force_count; ++i) {
    const PointForce& f = loads.force[static_cast<size_t>(i)];
    tau_B += f.p_B.cross(R_WB.transpose() * Force_W(f, R_WB));
  }
  for (int i = 0; i < loads.torque_count; ++i) tau_B += Torque_B(loads.torque[static_cast<size_t>(i)], R_WB);
  return tau_B;
}

/// The force of the rotor loads and of the disturbance loads at attitude R_WB, world axes [N].
inline Eigen::Vector3d TotalForce_W(const RotorLoads& rotor, const Loads& loads, const Eigen::Matrix3d& R_WB) {
  Eigen::Vector3d f_W = R_WB * rotor.f_B;
  for (int i = 0; i < loads.force_count; ++i) f_W += Force_W(loads.force[static_cast<size_t>(i)], R_WB);
  return f_W;
}

/// Rotor loads (from SumRotorLoads) and the disturbance loads at attitude R_WB, summed.
inline BodyLoads TotalLoads(const RotorLoads& rotor, const Loads& loads, const Eigen::Matrix3d& R_WB) {
  return {TotalForce_W(rotor, loads, R_WB), TotalTorque_B(rotor, loads, R_WB)};
}

/// Loads of the rotors (thrust at their hubs, drag about z) and of the disturbance loads, summed.
/// For plants that integrate the equations themselves; the Bullet plant applies each force at its point.
BodyLoads TotalLoads(const RotorSet& rotors, const PlantInput& in, const Eigen::Matrix3d& R_WB);

}  // namespace xquad
