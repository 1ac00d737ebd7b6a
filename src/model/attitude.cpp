#include "model/attitude.h"

#include <algorithm>
#include <cmath>

namespace xquad {

Eigen::Quaterniond QuaternionFromEuler(const Euler& e) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(e.yaw_rad, Eigen::Vector3d::UnitZ()) *
                            Eigen::AngleAxisd(e.pitch_rad, Eigen::Vector3d::UnitY()) *
                            Eigen::AngleAxisd(e.roll_rad, Eigen::Vector3d::UnitX()));
}

Euler EulerFromRotation(const Eigen::Matrix3d& R) {
  Euler e;
  e.roll_rad = std::atan2(R(2, 1), R(2, 2));
  e.pitch_rad = std::asin(std::clamp(-R(2, 0), -1.0, 1.0));
  e.yaw_rad = WrapAngle(std::atan2(R(1, 0), R(0, 0)));
  return e;
}

double WrapAngleSlow(double a) {
  // remainder gives [-π, π]; move -π to +π for the half-open interval.
  double w = std::remainder(a, 2.0 * M_PI);
  if (w <= -M_PI) w += 2.0 * M_PI;
  return w;
}

}  // namespace xquad
