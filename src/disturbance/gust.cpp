#include "disturbance/gust.h"

#include <cmath>

namespace xquad {

double OneMinusCosineGust(double amplitude_mps, double length_m, double travel_speed_mps, double start_s, double t_s) {
  const double x_m = travel_speed_mps * (t_s - start_s);
  if (x_m < 0.0) return 0.0;
  if (x_m >= length_m) return amplitude_mps;
  return 0.5 * amplitude_mps * (1.0 - std::cos(M_PI * x_m / length_m));
}

}  // namespace xquad
