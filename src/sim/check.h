#pragma once
// Pipeline stage 6, check: divergence — a non-finite state, a body rate above 1000 rad/s, or a step that
// would turn the body by π/4 or more (Bullet caps a step's rotation there, silently).

#include <optional>
#include <string>

#include "model/attitude.h"
#include "model/state.h"

namespace xquad {

/// A body rate above this is divergence [rad/s].
inline constexpr double kDivergedRateRadps = 1000.0;

/// Why the state at t_s has diverged, or nothing when it has not.
std::optional<std::string> CheckDivergence(const RigidState& x, const Euler& att, double t_s, double dt_s);

}  // namespace xquad
