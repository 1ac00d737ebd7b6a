#pragma once
// Pipeline stage 6, check: divergence — a non-finite state, a body rate above 1000 rad/s, or a step that
// would turn the body by π/4 or more (Bullet caps a step's rotation there, silently).

#include <cmath>
#include <optional>
#include <string>

#include "model/attitude.h"
#include "model/state.h"

namespace xquad {

/// A body rate above this is divergence [rad/s].
inline constexpr double kDivergedRateRadps = 1000.0;

/// Bullet caps a step's rotation at π/4 (ANGULAR_MOTION_THRESHOLD); no plant's step means much beyond it [rad].
inline constexpr double kMaxRotationPerStepRad = M_PI / 4.0;

#if defined(__FAST_MATH__) || (defined(__FINITE_MATH_ONLY__) && __FINITE_MATH_ONLY__)
#error "xquad's divergence check needs IEEE semantics: no -ffast-math or -ffinite-math-only"
#endif

/// Whether all thirteen numbers of the state are finite. 0·x is ±0 for a finite x and NaN for ±inf or NaN, so a
/// sum of those products is 0 exactly when every x is finite: one test, not thirteen.
inline bool StateIsFinite(const RigidState& x) {
  return (0.0 * x.p_WB_W + 0.0 * x.v_WB_W + 0.0 * x.w_WB_B).sum() + (0.0 * x.q_WB.coeffs()).sum() == 0.0;
}

/// Whether the state is sound for a step of dt_s: finite, no rate above the limit, the step fine enough.
inline bool StateHolds(const RigidState& x, double dt_s) {
  return StateIsFinite(x) && x.w_WB_B.cwiseAbs().maxCoeff() <= kDivergedRateRadps &&
         x.w_WB_B.norm() * dt_s < kMaxRotationPerStepRad;
}

/// What is wrong with a state that does not hold, at t_s.
std::string DivergenceMessage(const RigidState& x, const Euler& att, double t_s, double dt_s);

/// Why the state at t_s has diverged, or nothing when it has not (inline: the test runs every step).
inline std::optional<std::string> CheckDivergence(const RigidState& x, const Euler& att, double t_s, double dt_s) {
  if (StateHolds(x, dt_s)) return std::nullopt;
  return DivergenceMessage(x, att, t_s, dt_s);
}

}  // namespace xquad
