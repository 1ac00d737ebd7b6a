#include "disturbance/disturbance.h"

#include <cmath>

namespace xquad {

double DisturbanceN(const DisturbanceConfig& d, double t_s) {
  const double a = d.amplitude_N;
  const double cycles = d.frequency_Hz * t_s;
  const double ph = cycles - std::floor(cycles);
  switch (d.waveform) {
    case Waveform::kNone:
      return 0.0;
    case Waveform::kConstant:
      return a;
    case Waveform::kSine:
      return a * std::sin(2.0 * M_PI * cycles);
    case Waveform::kSawtooth:
      return a * (2.0 * ph - 1.0);
    case Waveform::kSquare:
      return ph < 0.5 ? a : -a;
    case Waveform::kPulse:
      return (t_s >= d.start_s && t_s < d.start_s + d.length_s) ? a : 0.0;
  }
  return 0.0;
}

void SetDisturbance(const DisturbanceConfig& d, double t_s, PlantInput* in) {
  in->f_dist = Eigen::Vector3d(0.0, 0.0, -DisturbanceN(d, t_s));
  in->dist_frame = d.frame;
  in->p_dist_B = Eigen::Vector3d(d.offset_m[0], d.offset_m[1], 0.0);
}

}  // namespace xquad
