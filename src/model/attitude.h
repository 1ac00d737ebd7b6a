#pragma once
// ZYX Euler angles (paper eq. 4): R_WB = Rz(yaw) Ry(pitch) Rx(roll).

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>

namespace xquad {

/// Roll, pitch, yaw [rad]; yaw wrapped to (-π, π].
struct Euler {
  double roll_rad = 0.0;
  double pitch_rad = 0.0;
  double yaw_rad = 0.0;
};

/// R_WB from ZYX Euler angles.
Eigen::Quaterniond QuaternionFromEuler(const Euler& e);

/// ZYX Euler angles of R_WB.
Euler EulerFromRotation(const Eigen::Matrix3d& R_WB);

/// WrapAngle for an angle outside (-π, π].
double WrapAngleSlow(double a_rad);

/// An angle wrapped to (-π, π] [rad]. Inline: called three times a step, nearly always on an angle already in
/// range, which remainder would return unchanged at the cost of a library call.
inline double WrapAngle(double a_rad) { return a_rad > -M_PI && a_rad <= M_PI ? a_rad : WrapAngleSlow(a_rad); }

}  // namespace xquad
