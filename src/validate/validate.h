#pragma once
// Cross-validation: one scenario, one controller, three plants; how far apart they end up, and
// whether bullet approaches rigid at the first order of its integrator as dt shrinks.

#include <array>
#include <atomic>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "scenario/scenario.h"
#include "sim/simulation.h"

namespace xquad {

/// Largest absolute difference between two runs, over every physics step.
struct TrajectoryDiff {
  std::array<double, 3> angle_rad{0.0, 0.0, 0.0};   ///< roll, pitch, yaw, differences wrapped to (-π, π] [rad]
  std::array<double, 3> rate_radps{0.0, 0.0, 0.0};  ///< body rates p, q, r [rad/s]
};

/// One level of the convergence study: bullet vs rigid, both at dt_s.
struct ConvergenceLevel {
  double dt_s = 0.0;
  TrajectoryDiff bullet_vs_rigid;
};

/// The outcome of `xquad validate`.
struct ValidationResult {
  RunStatus status = RunStatus::kOk;  ///< kDiverged or kInterrupted when any of the runs was
  std::string message;                ///< why, when status is not ok

  TrajectoryDiff paper_vs_rigid;               ///< at the scenario's dt
  std::array<ConvergenceLevel, 3> levels;      ///< dt, dt/2, dt/4; levels[0] is bullet vs rigid at dt
  int axis = 0;                                ///< 0 roll, 1 pitch, 2 yaw: largest peak |angle| (rigid, dt)
  double axis_peak_rad = 0.0;                  ///< that peak [rad]
  std::array<std::optional<double>, 2> order;  ///< log2 of successive ratios on `axis`; empty below the floor

  double peak_rate_radps = 0.0;    ///< max |w_B| of the rigid run at dt [rad/s]
  double peak_accel_radps2 = 0.0;  ///< max |dw_B/dt| of the rigid run at dt, by differences [rad/s²]
  double angle_tol_rad = 0.0;      ///< bullet vs rigid limit on every angle at dt [rad]
  double rate_tol_radps = 0.0;     ///< bullet vs rigid limit on every body rate at dt [rad/s]

  bool agree_to_rounding = false;  ///< bullet vs rigid below the rounding floor: order undefined, not needed
  bool within_tolerance = false;
  bool first_order = false;
  bool passed = false;  ///< status ok, within tolerance and first order
};

/// Difference below which two runs agree to rounding and no order can be observed [rad, or rad/s for rates].
inline constexpr double kRoundingFloorRad = 1e-9;
/// Accepted distance of the observed order from 1.
inline constexpr double kOrderBand = 0.3;

/// Axis names in `axis` order.
const char* AxisName(int axis);

/// Max |Δ| between plant `a` and plant `b` running scenario `s` at its dt under the same controller.
TrajectoryDiff ComparePlants(const Scenario& s, PlantKind a, PlantKind b);

/// Runs `s` on rigid, bullet and paper at its dt, and bullet and rigid at dt/2 and dt/4, every run through
/// Simulate (same controller, same disturbance). `stop` as for Simulate.
ValidationResult Validate(const Scenario& s, const std::atomic<int>* stop = nullptr);

/// validation.json: the numbers, the checks and the resolved scenario; deterministic.
nlohmann::ordered_json ValidationJson(const Scenario& s, const ValidationResult& r);

/// report.md: the tables and the verdict, for a human.
std::string ValidationReport(const Scenario& s, const ValidationResult& r);

}  // namespace xquad
