#pragma once
// Classic fourth-order Runge-Kutta, shared by the analytic plants.

namespace xquad {

/// One RK4 step of dx/dt = f(x) with the input held over the step: x + h/6·(k1 + 2 k2 + 2 k3 + k4).
/// `advance(x, d, h)` returns x + h·d; being linear in d, the weighted sum is applied as four advances.
template <class State, class F, class Advance>
State Rk4Step(const State& x, double h, F&& f, Advance&& advance) {
  const auto k1 = f(x);
  const auto k2 = f(advance(x, k1, 0.5 * h));
  const auto k3 = f(advance(x, k2, 0.5 * h));
  const auto k4 = f(advance(x, k3, h));
  return advance(advance(advance(advance(x, k1, h / 6.0), k2, h / 3.0), k3, h / 3.0), k4, h / 6.0);
}

}  // namespace xquad
