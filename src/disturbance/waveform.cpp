#include "disturbance/waveform.h"

#include <cmath>

namespace xquad {

double WaveformValue(Waveform w, double a, double frequency_Hz, double start_s, double length_s, double t_s) {
  const double cycles = frequency_Hz * t_s;
  const double ph = cycles - std::floor(cycles);
  switch (w) {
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
      return (t_s >= start_s && t_s < start_s + length_s) ? a : 0.0;
  }
  return 0.0;
}

}  // namespace xquad
