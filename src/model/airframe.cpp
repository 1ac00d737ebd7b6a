#include "model/airframe.h"

#include <cmath>

namespace xquad {

double RotorAzimuthRad(int i) { return (2.0 * i + 1.0) * M_PI / 4.0; }

Eigen::Vector3d RotorPosition_B(const Airframe& a, int i) {
  const double b = RotorAzimuthRad(i);
  return {a.arm_m * std::cos(b), a.arm_m * std::sin(b), 0.0};
}

double RotorSpinSign(int i) { return (i % 2 == 0) ? 1.0 : -1.0; }

Eigen::Matrix3d InertiaMatrix(const Airframe& a) {
  return Eigen::Vector3d(a.inertia_kgm2[0], a.inertia_kgm2[1], a.inertia_kgm2[2]).asDiagonal();
}

double HoverSpeedRadps(const Airframe& a) { return std::sqrt(a.mass_kg * a.gravity_mps2 / (4.0 * a.kt_Ns2)); }

}  // namespace xquad
