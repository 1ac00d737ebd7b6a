#pragma once
// Error metrics of a run (SPEC §6), per axis, over every physics step including t = 0.

#include <optional>
#include <vector>

namespace xquad {

/// Metrics of one axis's error e = reference - true state [rad]. Empty optionals are JSON null.
struct AxisMetrics {
  double max_abs_error_rad = 0.0;
  double rms_error_rad = 0.0;
  std::optional<double> settling_time_s;         ///< first t after which |e| <= band for the rest of the run
  std::optional<double> settling_to_final_s;     ///< likewise for |e - e_final| <= 2% of max |e|
  std::optional<double> steady_state_error_rad;  ///< signed mean of e over the last second (last 10% if shorter)
};

/// Metrics of the error samples e[k] at t = k dt_s.
AxisMetrics ComputeAxisMetrics(const std::vector<double>& e_rad, double dt_s, double band_rad);

}  // namespace xquad
