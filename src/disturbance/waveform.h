#pragma once
// The time course of a disturbance (paper section III.A), MATLAB's conventions with ph = frac(f t):
// constant A; sine A sin(2π f t); sawtooth A (2 ph − 1); square A if ph < 0.5 else −A; none 0;
// pulse A for start_s <= t < start_s + length_s.

#include <utility>

namespace xquad {

enum class Waveform { kNone, kConstant, kSine, kSawtooth, kSquare, kPulse };
inline constexpr std::pair<Waveform, const char*> kWaveformNames[] = {
    {Waveform::kNone, "none"},         {Waveform::kConstant, "constant"}, {Waveform::kSine, "sine"},
    {Waveform::kSawtooth, "sawtooth"}, {Waveform::kSquare, "square"},     {Waveform::kPulse, "pulse"}};
constexpr const auto& EnumNames(Waveform) { return kWaveformNames; }

/// The waveform's value at t_s for amplitude `a`; frequency_Hz for sine, sawtooth and square; start_s and
/// length_s for pulse.
double WaveformValue(Waveform w, double a, double frequency_Hz, double start_s, double length_s, double t_s);

}  // namespace xquad
