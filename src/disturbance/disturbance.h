#pragma once
// The disturbance load Dis(t) (paper section III.A, SPEC §3): a signed force magnitude along -z.

#include <array>
#include <utility>

#include "plant/plant.h"

namespace xquad {

enum class Waveform { kNone, kConstant, kSine, kSawtooth, kSquare, kPulse };
inline constexpr std::pair<Waveform, const char*> kWaveformNames[] = {
    {Waveform::kNone, "none"},         {Waveform::kConstant, "constant"}, {Waveform::kSine, "sine"},
    {Waveform::kSawtooth, "sawtooth"}, {Waveform::kSquare, "square"},     {Waveform::kPulse, "pulse"}};
constexpr const auto& EnumNames(Waveform) { return kWaveformNames; }

inline constexpr std::pair<ForceFrame, const char*> kForceFrameNames[] = {{ForceFrame::kWorld, "world"},
                                                                          {ForceFrame::kBody, "body"}};
constexpr const auto& EnumNames(ForceFrame) { return kForceFrameNames; }

/// The disturbance of a scenario (paper Table 1: 0.2 N at (Loxe, Loye) = (0, 190 mm)).
struct DisturbanceConfig {
  Waveform waveform = Waveform::kNone;
  double amplitude_N = 0.2;                    ///< A [N]
  double frequency_Hz = 0.4;                   ///< f of sine, sawtooth, square [Hz]
  std::array<double, 2> offset_m{0.0, 0.190};  ///< (Loxe, Loye), body frame [m]
  ForceFrame frame = ForceFrame::kWorld;       ///< the force is along -z of this frame
  double start_s = 0.0;                        ///< pulse start [s]
  double length_s = 1.0;                       ///< pulse length [s]

  template <class Self, class F>
  static void Fields(Self& s, F&& f) {
    f("waveform", s.waveform);
    f("amplitude_N", s.amplitude_N);
    f("frequency_Hz", s.frequency_Hz);
    f("offset_m", s.offset_m);
    f("frame", s.frame);
    f("start_s", s.start_s);
    f("length_s", s.length_s);
  }
};

/// Dis(t) [N], MATLAB's waveform conventions with ph = frac(f t).
double DisturbanceN(const DisturbanceConfig& d, double t_s);

/// Writes the disturbance at time t_s into the plant input: force (0, 0, -Dis(t)) in d.frame at the offset.
void SetDisturbance(const DisturbanceConfig& d, double t_s, PlantInput* in);

}  // namespace xquad
