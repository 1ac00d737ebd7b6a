#include "model/airframe.h"

#include <cmath>

namespace xquad {
namespace {

// A layout's rotor i at azimuth b from +x toward +y on an arm of length L.
Rotor LayoutRotor(const Airframe& a, double b_rad, double spin) {
  Rotor r;
  r.p_BR_B = Eigen::Vector3d(a.arm_m * std::cos(b_rad), a.arm_m * std::sin(b_rad), 0.0);
  r.spin = spin;
  r.kt_Ns2 = a.kt_Ns2;
  r.kd_Nms2 = a.kd_Nms2;
  r.tau_xy_per_w2 = Eigen::Vector2d(a.kt_Ns2 * a.arm_m * std::sin(b_rad), -a.kt_Ns2 * a.arm_m * std::cos(b_rad));
  return r;
}

}  // namespace

RotorSet Rotors(const Airframe& a) {
  RotorSet set;
  auto add = [&](const Rotor& r) {
    if (set.count < kMaxRotors) set.rotor[static_cast<size_t>(set.count++)] = r;
  };
  if (!a.rotors.empty()) {
    for (const RotorConfig& c : a.rotors) {
      Rotor r;
      r.p_BR_B = Eigen::Vector3d(c.position_m[0], c.position_m[1], c.position_m[2]);
      r.spin = c.spin == Spin::kCcw ? 1.0 : -1.0;
      r.kt_Ns2 = c.kt_Ns2 > 0.0 ? c.kt_Ns2 : a.kt_Ns2;
      r.kd_Nms2 = c.kd_Nms2 > 0.0 ? c.kd_Nms2 : a.kd_Nms2;
      r.tau_xy_per_w2 = r.kt_Ns2 * Eigen::Vector2d(r.p_BR_B.y(), -r.p_BR_B.x());
      add(r);
    }
    return set;
  }
  switch (a.layout) {
    case Layout::kX4:
    case Layout::kCustom:  // custom without rotors is refused by the loader
      for (int i = 0; i < 4; ++i) add(LayoutRotor(a, (2.0 * i + 1.0) * M_PI / 4.0, i % 2 == 0 ? 1.0 : -1.0));
      break;
    case Layout::kPlus4:
      for (int i = 0; i < 4; ++i) add(LayoutRotor(a, i * M_PI / 2.0, i % 2 == 0 ? 1.0 : -1.0));
      break;
    case Layout::kHex6:
      for (int i = 0; i < 6; ++i) add(LayoutRotor(a, (2.0 * i + 1.0) * M_PI / 6.0, i % 2 == 0 ? 1.0 : -1.0));
      break;
  }
  return set;
}

int RotorCount(const Airframe& a) { return Rotors(a).count; }

Eigen::Matrix3d InertiaMatrix(const Airframe& a) {
  return Eigen::Vector3d(a.inertia_kgm2[0], a.inertia_kgm2[1], a.inertia_kgm2[2]).asDiagonal();
}

double HoverSpeedRadps(const Airframe& a) {
  const RotorSet rotors = Rotors(a);
  // Identical rotors: N·kt, as the x4 formula sqrt(m g / (4 kt)) always read; otherwise the sum.
  bool identical = true;
  double kt_sum = 0.0;
  for (const Rotor& r : rotors) {
    kt_sum += r.kt_Ns2;
    identical = identical && r.kt_Ns2 == rotors[0].kt_Ns2;
  }
  if (identical) kt_sum = rotors.count * rotors[0].kt_Ns2;
  return std::sqrt(a.mass_kg * a.gravity_mps2 / kt_sum);
}

}  // namespace xquad
