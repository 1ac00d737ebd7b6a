#pragma once
// `controller.type: pd_afc` with `afc.form: torque` — PD plus the classic Hewit-Burdess AFC loop: the estimated
// disturbance torque Q = I_N·LPF(α) − LPF(τ_applied) is subtracted from the PD torque before mixing. With gain 1
// it is INDI's increment law (Smeur et al. 2016). Any rotor layout.

#include "control/afc.h"
#include "control/controller.h"
#include "control/controller_registry.h"
#include "control/pd.h"
#include "model/mixer.h"

namespace xquad {

class TorqueAfcController final : public Controller {
 public:
  TorqueAfcController(const ControllerContext& c, const PdGains& gains, const AfcConfig& afc);
  void Reset() override;
  const ControlOutput& Update(const ControlInput& in) override;
  std::vector<std::string> signal_names() const override { return AfcSignalNames(); }
  bool estimates_disturbance_torque() const override { return true; }

 private:
  ControllerContext context_;
  PdGains gains_;
  AfcConfig afc_config_;
  Mixer mixer_;
  TorqueAfc afc_;
  ControlOutput out_;
};

}  // namespace xquad
