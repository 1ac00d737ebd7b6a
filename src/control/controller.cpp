#include "control/controller.h"

namespace xquad {
AttitudeController::AttitudeController(const Airframe& a, const ControllerConfig& c, bool altitude_hold,
                                       double control_dt_s)
    : airframe_(a),
      config_(c),
      altitude_hold_(altitude_hold),
      control_dt_s_(control_dt_s),
      afc_(c.type != ControllerType::kPdAfc ? Afc::kNone
           : c.afc.form == AfcForm::kPaper  ? Afc::kPaper
                                            : Afc::kTorque),
      mixer_(a),
      paper_afc_(a, c.afc.csens),
      torque_afc_(a, c.afc) {}

const ControlOutput& AttitudeController::Update(const Measurement& m, const Reference& r,
                                                const RotorSpeeds& w_applied_prev_radps) {
  out_.cmd.tau_B = PdTorque(config_.gains, m, r);
  out_.cmd.u1_N = CollectiveThrustN(config_.gains, airframe_.mass_kg, airframe_.gravity_mps2, altitude_hold_, m, r);
  // Torque form: subtract the estimated disturbance torque before mixing.
  if (afc_ == Afc::kTorque) {
    const Eigen::Vector2d tau_applied_B = Allocate(mixer_.allocation(), w_applied_prev_radps).tau_B.head<2>();
    out_.tau_est_B = torque_afc_.Update(m.w_WB_B, control_dt_s_, tau_applied_B);
    out_.cmd.tau_B.head<2>() -= torque_afc_.gain() * out_.tau_est_B;
  }
  const MixResult mix = mixer_.Mix(out_.cmd);
  out_.w_radps = mix.w_radps;
  out_.saturated = mix.saturated;
  // Paper form: add ±w_afc to the mixed speeds, then clamp (eq. 23, SPEC §4 patterns).
  if (afc_ == Afc::kPaper) {
    out_.w_afc_radps = paper_afc_.Update(m.w_WB_B, control_dt_s_, w_applied_prev_radps);
    out_.tau_est_B = paper_afc_.tau_est_B();
    if (AddAfcSpeeds(out_.w_afc_radps, airframe_.w_max_radps, &out_.w_radps)) out_.saturated = true;
  }
  return out_;
}

}  // namespace xquad
