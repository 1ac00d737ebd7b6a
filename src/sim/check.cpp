#include "sim/check.h"

#include <fmt/format.h>

#include <cmath>

namespace xquad {
namespace {

// Bullet caps a step's rotation at π/4 (ANGULAR_MOTION_THRESHOLD); no plant's step means much beyond it.
constexpr double kMaxRotationPerStepRad = M_PI / 4.0;

bool Finite(const RigidState& s) {
  return s.p_WB_W.allFinite() && s.v_WB_W.allFinite() && s.q_WB.coeffs().allFinite() && s.w_WB_B.allFinite();
}

}  // namespace

std::optional<std::string> CheckDivergence(const RigidState& x, const Euler& att, double t, double dt) {
  const bool too_fast = x.w_WB_B.cwiseAbs().maxCoeff() > kDivergedRateRadps;
  const bool too_coarse = x.w_WB_B.norm() * dt >= kMaxRotationPerStepRad;
  if (Finite(x) && !too_fast && !too_coarse) return std::nullopt;
  return fmt::format("diverged at t = {} s: roll {} rad, pitch {} rad, yaw {} rad, body rates ({}, {}, {}) rad/s{}", t,
                     att.roll_rad, att.pitch_rad, att.yaw_rad, x.w_WB_B.x(), x.w_WB_B.y(), x.w_WB_B.z(),
                     too_coarse && !too_fast ? " (|w|·dt_s >= pi/4: the step is too coarse for this rate)" : "");
}

}  // namespace xquad
