#include "control/paper_afc_controller.h"

namespace xquad {

PaperAfcController::PaperAfcController(const ControllerContext& c, const PdGains& gains, const AfcConfig& afc)
    : context_(c), gains_(gains), afc_config_(afc), mixer_(c.airframe), afc_(c.airframe, afc.csens) {}

void PaperAfcController::Reset() {
  afc_ = PaperAfc(context_.airframe, afc_config_.csens);
  out_ = ControlOutput{};
}

const ControlOutput& PaperAfcController::Update(const ControlInput& in) {
  out_.cmd = PdWrench(gains_, context_.airframe, context_.altitude_hold, in.measured, in.reference);
  const MixResult mix = mixer_.Mix(out_.cmd);
  out_.w_radps = mix.w_radps;
  out_.saturated = mix.saturated;
  // Add ±w_afc to the mixed speeds with the roll and pitch patterns, then clamp (eq. 23).
  const Eigen::Vector2d w_afc = afc_.Update(in.measured.w_WB_B, in.dt_s, in.w_applied_prev_radps);
  out_.tau_est_B = afc_.tau_est_B();
  if (AddAfcSpeeds(w_afc, context_.airframe.w_max_radps, &out_.w_radps)) out_.saturated = true;
  out_.signal[0] = w_afc.x();
  out_.signal[1] = w_afc.y();
  out_.signal[2] = out_.tau_est_B.x();
  out_.signal[3] = out_.tau_est_B.y();
  return out_;
}

}  // namespace xquad
