#pragma once
// `controller.type: pd_afc` with `afc.form: paper` — PD plus Tamami et al.'s AFC (eqs. 19-23 read literally):
// a rotor-speed increment ±w_afc added to the mixer's speeds. x4 airframes only (eq. 21 is written for four).

#include "control/afc.h"
#include "control/controller.h"
#include "control/controller_registry.h"
#include "control/pd.h"
#include "model/mixer.h"

namespace xquad {

class PaperAfcController final : public Controller {
 public:
  PaperAfcController(const ControllerContext& c, const PdGains& gains, const AfcConfig& afc);
  void Reset() override;
  const ControlOutput& Update(const ControlInput& in) override;
  std::vector<std::string> signal_names() const override { return AfcSignalNames(); }
  bool estimates_disturbance_torque() const override { return true; }

 private:
  ControllerContext context_;
  PdGains gains_;
  AfcConfig afc_config_;
  Mixer mixer_;
  PaperAfc afc_;
  ControlOutput out_;
};

}  // namespace xquad
