#pragma once
// The airframe: constant physical parameters of the x-quad (SPEC §1-§2, paper Table 1).

#include <Eigen/Core>
#include <array>
#include <string>

namespace xquad {

inline constexpr int kRotorCount = 4;

/// Physical parameters of one x-configuration airframe. SI units throughout.
struct Airframe {
  double mass_kg = 1.05;                                    ///< total mass [kg]
  double arm_m = 0.270;                                     ///< hub-to-rotor distance L [m]
  double kt_Ns2 = 3.122e-6;                                 ///< thrust coefficient: F = kt w² [N s²]
  double kd_Nms2 = 1.759e-8;                                ///< drag coefficient: Q = kd w² [N m s²]
  std::array<double, 3> inertia_kgm2{0.012, 0.012, 0.048};  ///< principal inertia Ixx, Iyy, Izz [kg m²]
  double gravity_mps2 = 9.81;                               ///< g [m/s²], world gravity is (0, 0, -g)
  double w_max_radps = 0.0;                                 ///< rotor speed limit [rad/s]; 0 = none
  double tau_motor_s = 0.0;                                 ///< first-order motor lag [s]; 0 = ideal

  template <class Self, class F>
  static void Fields(Self& s, F&& f) {
    f("mass_kg", s.mass_kg);
    f("arm_m", s.arm_m);
    f("kt_Ns2", s.kt_Ns2);
    f("kd_Nms2", s.kd_Nms2);
    f("inertia_kgm2", s.inertia_kgm2);
    f("gravity_mps2", s.gravity_mps2);
    f("w_max_radps", s.w_max_radps);
    f("tau_motor_s", s.tau_motor_s);
  }
};

/// Azimuth b_i = (2i-1)·45° of rotor i (0-based index here) from +x toward +y [rad].
double RotorAzimuthRad(int i);

/// Position of rotor i in the body frame FLU, p_BRi_B = L (cos b_i, sin b_i, 0) [m].
Eigen::Vector3d RotorPosition_B(const Airframe& a, int i);

/// Spin sign s_i: +1 for the counter-clockwise rotors 1 and 3, -1 for 2 and 4 (seen from above).
double RotorSpinSign(int i);

/// Principal inertia as a diagonal matrix [kg m²].
Eigen::Matrix3d InertiaMatrix(const Airframe& a);

/// Rotor speed at which the four rotors together carry the weight, sqrt(m g / (4 kt)) [rad/s].
double HoverSpeedRadps(const Airframe& a);

}  // namespace xquad
