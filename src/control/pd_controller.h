#pragma once
// `controller.type: pd` — PD per axis (paper section III, Table 2), mixed to rotor speeds.

#include "control/controller.h"
#include "control/controller_registry.h"
#include "control/pd.h"
#include "model/mixer.h"

namespace xquad {

/// PD on the attitude error, thrust from the weight (locked) or the altitude hold (free), through the mixer.
class PdController final : public Controller {
 public:
  PdController(const ControllerContext& c, const PdGains& gains);
  void Reset() override {}
  const ControlOutput& Update(const ControlInput& in) override;
  /// The PD+AFC columns, as zeros: PD and PD+AFC logs of the paper's table line up column for column.
  std::vector<std::string> signal_names() const override;

 private:
  ControllerContext context_;
  PdGains gains_;
  Mixer mixer_;
  ControlOutput out_;
};

/// The registry row of `pd`.
ControllerRow PdControllerRow();

}  // namespace xquad
