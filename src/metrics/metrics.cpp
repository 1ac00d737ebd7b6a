#include "metrics/metrics.h"

#include <algorithm>
#include <cmath>

namespace xquad {
namespace {

// First time after which |e[k] - centre| <= band holds to the end; null if the last sample is outside.
std::optional<double> SettlingTime(const std::vector<double>& e, double centre, double band, double dt_s) {
  for (size_t k = e.size(); k-- > 0;) {
    if (std::abs(e[k] - centre) > band) {
      if (k + 1 == e.size()) return std::nullopt;
      return static_cast<double>(k + 1) * dt_s;
    }
  }
  return 0.0;
}

}  // namespace

AxisMetrics ComputeAxisMetrics(const std::vector<double>& e, double dt_s, double band_rad) {
  AxisMetrics m;
  if (e.empty()) return m;
  double sum_sq = 0.0;
  for (double v : e) {
    m.max_abs_error_rad = std::max(m.max_abs_error_rad, std::abs(v));
    sum_sq += v * v;
  }
  m.rms_error_rad = std::sqrt(sum_sq / static_cast<double>(e.size()));
  m.settling_time_s = SettlingTime(e, 0.0, band_rad, dt_s);

  // The last second of samples, or the last 10% when the run is shorter than a second.
  const size_t last_index = e.size() - 1;
  const double span_s = static_cast<double>(last_index) * dt_s;
  const size_t tail_steps = span_s >= 1.0 ? static_cast<size_t>(std::llround(1.0 / dt_s))
                                          : static_cast<size_t>(std::llround(0.1 * static_cast<double>(last_index)));
  const size_t first = last_index - std::min(tail_steps, last_index);
  double sum = 0.0;
  for (size_t k = first; k <= last_index; ++k) sum += e[k];
  const double e_final = sum / static_cast<double>(last_index - first + 1);
  m.steady_state_error_rad = e_final;
  m.settling_to_final_s = SettlingTime(e, e_final, 0.02 * m.max_abs_error_rad, dt_s);
  return m;
}

}  // namespace xquad
