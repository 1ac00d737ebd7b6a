#pragma once
// The HUD's text of a frame, as strings: what it says for one logged row, apart from where and how it is drawn.

#include <string>
#include <vector>

#include "io/run_log.h"

namespace xquad {

/// The lines the HUD writes over the 3-D view.
struct HudText {
  std::vector<std::string> left;   ///< top-left: time, roll, pitch, yaw, then the disturbance, wind, payload, slung
  std::vector<std::string> right;  ///< top-right: the controller, the plant, the position, the ghost
  std::string bottom;              ///< the arrow scales; empty when nothing is drawn to scale
};

/// The HUD's text for row `row` (< log.poses.size()) of `log`, with `ghost` (null: none) named at the top-right.
/// Angles in rad and degrees, values rounded to what is shown without a negative zero.
HudText HudTextOf(const RunLog& log, size_t row, const RunLog* ghost);

}  // namespace xquad
