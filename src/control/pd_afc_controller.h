#pragma once
// The registry row of `controller.type: pd_afc`: its decoder reads controller.afc.form and builds the paper
// form (paper_afc_controller.h) or the torque form (torque_afc_controller.h).

#include "control/controller_registry.h"

namespace xquad {

/// The registry row of `pd_afc`.
ControllerRow PdAfcControllerRow();

}  // namespace xquad
