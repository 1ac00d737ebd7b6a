#pragma once
// `controller.type: pid` — the PD law of `pd` plus an integral of the attitude error per axis, with anti-windup
// by conditional integration (Åström and Hägglund, Advanced PID Control, ISA 2006, section 3.5): the integrator
// is frozen while a rotor saturates (ControlOutput.saturated of the previous update), and its torque is clamped
// to ±i_limit_Nm.

#include <Eigen/Core>
#include <array>
#include <string>
#include <utility>
#include <vector>

#include "control/controller.h"
#include "control/controller_registry.h"
#include "control/pd.h"
#include "model/mixer.h"

namespace xquad {

/// How the integrator is kept from winding up: frozen while a rotor saturates, or not at all (for comparison).
enum class AntiWindup { kFreeze, kNone };
inline constexpr std::pair<AntiWindup, const char*> kAntiWindupNames[] = {{AntiWindup::kFreeze, "freeze"},
                                                                          {AntiWindup::kNone, "none"}};
constexpr const auto& EnumNames(AntiWindup) { return kAntiWindupNames; }

/// `controller.pid`: the integral part. The PD part is controller.roll/pitch/yaw, as for `pd`.
struct PidIntegral {
  /// Integral gains roll, pitch, yaw [N m/(rad s)]. Roll and pitch: the integral zero ki/kp = 0.52 rad/s sits
  /// a seventh of the way to the PD crossover (3.7 rad/s); the Routh bound ki < kd kp / I is 0.29. Yaw: 0, its
  /// PD loop has a damping ratio of 0.013 and a Routh bound of 1.9e-7.
  std::array<double, 3> ki{0.05, 0.05, 0.0};
  double i_limit_Nm = 0.1;  ///< largest integral torque per axis [N m] (the paper's disturbances need 0.04)
  AntiWindup anti_windup = AntiWindup::kFreeze;

  template <class Self, class F>
  static void Fields(Self& s, F&& f) {
    f("ki", s.ki);
    f("i_limit_Nm", s.i_limit_Nm);
    f("anti_windup", s.anti_windup);
  }
};

/// PD + integral on the attitude error, through the mixer.
class PidController final : public Controller {
 public:
  PidController(const ControllerContext& c, const PdGains& gains, const PidIntegral& integral);
  void Reset() override;
  const ControlOutput& Update(const ControlInput& in) override;
  /// i_x_Nm, i_y_Nm, i_z_Nm: the integral torque of each axis.
  std::vector<std::string> signal_names() const override;
  /// The integral of the error, roll, pitch, yaw [rad s].
  const Eigen::Vector3d& integral_rad_s() const { return z_rad_s_; }

 private:
  ControllerContext context_;
  PdGains gains_;
  PidIntegral integral_;
  Mixer mixer_;
  Eigen::Vector3d z_rad_s_{0.0, 0.0, 0.0};
  ControlOutput out_;
};

/// The registry row of `pid`.
ControllerRow PidControllerRow();

}  // namespace xquad
