#include "control/torque_afc_controller.h"

namespace xquad {

TorqueAfcController::TorqueAfcController(const ControllerContext& c, const PdGains& gains, const AfcConfig& afc)
    : context_(c), gains_(gains), afc_config_(afc), mixer_(c.airframe), afc_(c.airframe, afc) {}

void TorqueAfcController::Reset() {
  afc_ = TorqueAfc(context_.airframe, afc_config_);
  out_ = ControlOutput{};
}

const ControlOutput& TorqueAfcController::Update(const ControlInput& in) {
  out_.cmd = PdWrench(gains_, context_.airframe, context_.altitude_hold, in.measured, in.reference);
  // The roll and pitch torque the rotors applied over the previous step: the allocation of the applied w².
  const Eigen::Vector2d tau_applied_B = Allocate(mixer_.allocation(), in.w_applied_prev_radps).tau_B.head<2>();
  out_.tau_est_B = afc_.Update(in.measured.w_WB_B, in.dt_s, tau_applied_B);
  out_.cmd.tau_B.head<2>() -= afc_.gain() * out_.tau_est_B;
  const MixResult mix = mixer_.Mix(out_.cmd);
  out_.w_radps = mix.w_radps;
  out_.saturated = mix.saturated;
  out_.signal[2] = out_.tau_est_B.x();
  out_.signal[3] = out_.tau_est_B.y();
  return out_;
}

}  // namespace xquad
