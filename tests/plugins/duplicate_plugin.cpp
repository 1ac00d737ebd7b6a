// A plug-in that registers a name that exists (the built-in pd): refused, and nothing of it registered.
#include "control/pd_controller.h"
#include "scenario/plugin.h"

XQUAD_PLUGIN(registrar) {
  xquad::ControllerRow row = xquad::PdControllerRow();
  row.type = "dup_fresh_name";  // new: would be fine alone
  registrar.AddController(row);
  registrar.AddController(xquad::PdControllerRow());  // "pd": taken
}
