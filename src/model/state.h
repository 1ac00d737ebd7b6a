#pragma once
// The state of the rigid airframe, and its mass properties.

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace xquad {

/// State of the rigid body B in the world W (z up).
struct RigidState {
  Eigen::Vector3d p_WB_W{0.0, 0.0, 0.0};                     ///< position of the centre of mass [m]
  Eigen::Vector3d v_WB_W{0.0, 0.0, 0.0};                     ///< linear velocity [m/s]
  Eigen::Quaterniond q_WB = Eigen::Quaterniond::Identity();  ///< attitude R_WB
  Eigen::Vector3d w_WB_B{0.0, 0.0, 0.0};                     ///< body rates p, q, r [rad/s]
};

/// Mass and principal inertia of the body the plant moves, about its centre of mass.
struct MassProperties {
  double mass_kg = 0.0;
  Eigen::Vector3d inertia_kgm2{0.0, 0.0, 0.0};  ///< principal moments, body axes [kg m²]
};

}  // namespace xquad
