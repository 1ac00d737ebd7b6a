#pragma once
// `controller.type: indi` — Incremental Nonlinear Dynamic Inversion (Smeur, Chu and de Croon, "Adaptive
// Incremental Nonlinear Dynamic Inversion for Attitude Control of Micro Air Vehicles", JGCD 39(3), 2016).
// Per axis a virtual angular acceleration ν = (kp·e − kd·ω)/I (the PD gains of controller.roll/pitch/yaw);
// the torque commanded is the filtered actuator torque plus the increment I·(ν − LPF(α)):
//   τ = LPF(τ_model) + I·(ν − LPF(α)),
// α the measured angular acceleration (rate difference over the control period), τ_model the allocation of
// the rotor speeds of a first-order motor model driven by the commands, both through the same low-pass.
// Axes not listed in `indi.axes` are plain PD.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "control/afc.h"
#include "control/controller.h"
#include "control/controller_registry.h"
#include "control/pd.h"
#include "control/reference.h"
#include "model/mixer.h"

namespace xquad {

/// `controller.indi`.
struct IndiConfig {
  std::vector<Axis> axes{Axis::kRoll, Axis::kPitch, Axis::kYaw};  ///< the axes INDI closes; the rest are PD
  double filter_hz = 50.0;    ///< cut-off of the first-order low-pass on α and τ_model [Hz]; 0 = none
  double tau_motor_s = -1.0;  ///< time constant of the motor model [s]; decoded default: model.tau_motor_s

  template <class Self, class F>
  static void Fields(Self& s, F&& f) {
    f("axes", s.axes);
    f("filter_hz", s.filter_hz);
    f("tau_motor_s", s.tau_motor_s);
  }
};

class IndiController final : public Controller {
 public:
  IndiController(const ControllerContext& c, const PdGains& gains, const IndiConfig& indi);
  void Reset() override;
  const ControlOutput& Update(const ControlInput& in) override;
  /// nu_{x,y,z}_radps2 (virtual acceleration), tau_est_{x,y,z}_Nm (I·LPF(α) − LPF(τ_model)).
  std::vector<std::string> signal_names() const override;
  bool estimates_disturbance_torque() const override { return true; }

 private:
  ControllerContext context_;
  PdGains gains_;
  IndiConfig config_;
  Mixer mixer_;
  Eigen::Vector3d inertia_;  // Ixx, Iyy, Izz of the controller's model [kg m²]
  bool on_[3] = {false, false, false};
  double motor_alpha_ = 1.0;   // 1 − exp(−control period / τ_model) [-]
  RotorSpeeds w_model_radps_;  // the motor model's speeds: those applied over the previous control period
  // One LowPass filters two channels: roll and pitch in the first, yaw (and a zero) in the second.
  LowPass alpha_xy_, alpha_z_, tau_xy_, tau_z_;
  bool first_ = true;
  Eigen::Vector3d w_prev_B_{0.0, 0.0, 0.0};  // previous measured body rate [rad/s]
  ControlOutput out_;
};

/// The registry row of `indi`.
ControllerRow IndiControllerRow();

}  // namespace xquad
