#include "sim/check.h"

#include <fmt/format.h>

#include <cmath>

namespace xquad {

std::string DivergenceMessage(const RigidState& x, const Euler& att, double t, double dt) {
  const bool too_fast = x.w_WB_B.cwiseAbs().maxCoeff() > kDivergedRateRadps;
  const bool too_coarse = x.w_WB_B.norm() * dt >= kMaxRotationPerStepRad;
  return fmt::format("diverged at t = {} s: roll {} rad, pitch {} rad, yaw {} rad, body rates ({}, {}, {}) rad/s{}", t,
                     att.roll_rad, att.pitch_rad, att.yaw_rad, x.w_WB_B.x(), x.w_WB_B.y(), x.w_WB_B.z(),
                     too_coarse && !too_fast ? " (|w|·dt_s >= pi/4: the step is too coarse for this rate)" : "");
}

}  // namespace xquad
