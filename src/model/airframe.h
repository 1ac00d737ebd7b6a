#pragma once
// The airframe: constant physical parameters and the rotor geometry, as data. A model names a `layout`
// built from arm_m (x4, the paper's; plus4; hex6) or lists its `rotors`.

#include <Eigen/Core>
#include <array>
#include <string>
#include <utility>
#include <vector>

namespace xquad {

/// The most rotors an airframe may have (fixed-capacity arrays on the step loop's path).
inline constexpr int kMaxRotors = 8;

/// Named rotor arrangements, each built from arm_m, kt_Ns2 and kd_Nms2.
enum class Layout { kX4, kPlus4, kHex6, kCustom };
inline constexpr std::pair<Layout, const char*> kLayoutNames[] = {
    {Layout::kX4, "x4"}, {Layout::kPlus4, "plus4"}, {Layout::kHex6, "hex6"}, {Layout::kCustom, "custom"}};
constexpr const auto& EnumNames(Layout) { return kLayoutNames; }

/// Spin direction seen from above.
enum class Spin { kCcw, kCw };
inline constexpr std::pair<Spin, const char*> kSpinNames[] = {{Spin::kCcw, "ccw"}, {Spin::kCw, "cw"}};
constexpr const auto& EnumNames(Spin) { return kSpinNames; }

/// One entry of a model's `rotors:` list.
struct RotorConfig {
  std::array<double, 3> position_m{0.0, 0.0, 0.0};  ///< hub position in body axes FLU [m]
  Spin spin = Spin::kCcw;
  double kt_Ns2 = 0.0;   ///< thrust coefficient [N s²]; 0 = the airframe's kt_Ns2
  double kd_Nms2 = 0.0;  ///< drag coefficient [N m s²]; 0 = the airframe's kd_Nms2

  template <class Self, class F>
  static void Fields(Self& s, F&& f) {
    f("position_m", s.position_m);
    f("spin", s.spin);
    f("kt_Ns2", s.kt_Ns2);
    f("kd_Nms2", s.kd_Nms2);
  }
};

/// Aerodynamics of the airframe in moving air. Every coefficient defaults to 0 (no aerodynamic load), which is
/// the paper's model: it gives none. The forces act only where a `wind` disturbance computes them.
struct AeroConfig {
  double air_density_kg_per_m3 = 1.225;  ///< rho, ISA sea level [kg/m³]
  /// k_D of the linear rotor drag at each hub, F = -k_D·w_i·(v_rel)_⊥ (Faessler et al. 2018) [kg/rad]
  double rotor_drag_kg_per_rad = 0.0;
  double body_drag_coefficient = 0.0;                   ///< C_d of F = -½ rho C_d A |v_rel| v_rel [-]
  double body_area_m2 = 0.0;                            ///< its reference area A [m²]
  std::array<double, 3> center_of_pressure_m{0, 0, 0};  ///< where the body drag acts, body frame [m]
  double hub_height_m = 0.0;  ///< rotor plane above the centre of mass, added to each hub's z [m]

  template <class Self, class F>
  static void Fields(Self& s, F&& f) {
    f("air_density_kg_per_m3", s.air_density_kg_per_m3);
    f("rotor_drag_kg_per_rad", s.rotor_drag_kg_per_rad);
    f("body_drag_coefficient", s.body_drag_coefficient);
    f("body_area_m2", s.body_area_m2);
    f("center_of_pressure_m", s.center_of_pressure_m);
    f("hub_height_m", s.hub_height_m);
  }
};

/// Physical parameters of one airframe. SI units throughout.
struct Airframe {
  double mass_kg = 1.05;                                    ///< total mass [kg]
  double arm_m = 0.270;                                     ///< hub-to-rotor distance L of a layout [m]
  double kt_Ns2 = 3.122e-6;                                 ///< thrust coefficient: F = kt w² [N s²]
  double kd_Nms2 = 1.759e-8;                                ///< drag coefficient: Q = kd w² [N m s²]
  std::array<double, 3> inertia_kgm2{0.012, 0.012, 0.048};  ///< principal inertia Ixx, Iyy, Izz [kg m²]
  double gravity_mps2 = 9.81;                               ///< g [m/s²], world gravity is (0, 0, -g)
  double w_max_radps = 0.0;                                 ///< rotor speed limit [rad/s]; 0 = none
  double tau_motor_s = 0.0;                                 ///< first-order motor lag [s]; 0 = ideal
  Layout layout = Layout::kX4;                              ///< custom when `rotors` is given
  std::vector<RotorConfig> rotors;                          ///< explicit rotors; empty = from `layout`
  AeroConfig aero;                                          ///< drag in moving air; all 0 = none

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
    f("layout", s.layout);
    f("rotors", s.rotors);
    f("aero", s.aero);
  }
};

/// One rotor as the plants and the allocation use it.
struct Rotor {
  Eigen::Vector3d p_BR_B{0.0, 0.0, 0.0};  ///< hub position, body frame [m]
  double spin = 1.0;                      ///< s_i: +1 counter-clockwise, -1 clockwise (seen from above)
  double kt_Ns2 = 0.0;                    ///< thrust F = kt w² along body +z [N s²]
  double kd_Nms2 = 0.0;                   ///< reaction torque Q = -s kd w² about body z [N m s²]
  /// Roll and pitch torque per w², kt·(p_y, -p_x) [N m s²]. For a layout it is computed in polar form,
  /// (kt·L)·(sin b, -cos b), as the paper's allocation (eq. 9) reads, so that x4 results keep their last bits.
  Eigen::Vector2d tau_xy_per_w2{0.0, 0.0};
};

/// The rotors of an airframe, in order (w1 ... wN).
struct RotorSet {
  std::array<Rotor, kMaxRotors> rotor{};
  int count = 0;

  const Rotor& operator[](int i) const { return rotor[static_cast<size_t>(i)]; }
  const Rotor* begin() const { return rotor.data(); }
  const Rotor* end() const { return rotor.data() + count; }
};

/// The rotors of `a`: its `rotors` list, or its layout built from arm_m at azimuths b_i from +x toward +y:
/// x4 b_i = (2i+1)·45° (1 front-left, 2 back-left, 3 back-right, 4 front-right; 1 and 3 counter-clockwise);
/// plus4 b_i = i·90° (front, left, back, right; front and back counter-clockwise);
/// hex6 b_i = (2i+1)·30°, alternately counter-clockwise and clockwise. i counts from 0.
RotorSet Rotors(const Airframe& a);

/// Number of rotors of `a`.
int RotorCount(const Airframe& a);

/// Principal inertia as a diagonal matrix [kg m²].
Eigen::Matrix3d InertiaMatrix(const Airframe& a);

/// Rotor speed at which the rotors, all at one speed, carry the weight: sqrt(m g / Σ kt_i) [rad/s].
double HoverSpeedRadps(const Airframe& a);

}  // namespace xquad
