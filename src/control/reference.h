#pragma once
// `reference:` — what the attitude (and position) should be at each instant: a constant, attitude steps at
// given times, and sines on any axis added on top. The error metrics use it too (e = reference − state).

#include <array>
#include <utility>
#include <vector>

#include "control/controller.h"

namespace xquad {

enum class Axis { kRoll, kPitch, kYaw };
inline constexpr std::pair<Axis, const char*> kAxisNames[] = {
    {Axis::kRoll, "roll"}, {Axis::kPitch, "pitch"}, {Axis::kYaw, "yaw"}};
constexpr const auto& EnumNames(Axis) { return kAxisNames; }

/// From t_s on, `axis`'s reference is value_rad (until a later step of that axis).
struct AttitudeStep {
  double t_s = 0.0;
  Axis axis = Axis::kRoll;
  double value_rad = 0.0;

  template <class Self, class F>
  static void Fields(Self& s, F&& f) {
    f("t_s", s.t_s);
    f("axis", s.axis);
    f("value_rad", s.value_rad);
  }
};

/// amplitude_rad·sin(2π f t + phase_rad) added to `axis`'s reference.
struct AttitudeSine {
  Axis axis = Axis::kRoll;
  double amplitude_rad = 0.0;
  double frequency_Hz = 0.0;
  double phase_rad = 0.0;

  template <class Self, class F>
  static void Fields(Self& s, F&& f) {
    f("axis", s.axis);
    f("amplitude_rad", s.amplitude_rad);
    f("frequency_Hz", s.frequency_Hz);
    f("phase_rad", s.phase_rad);
  }
};

struct ReferenceConfig {
  double roll_rad = 0.0, pitch_rad = 0.0, yaw_rad = 0.0;  ///< the constant part [rad]
  std::array<double, 3> position_m{0.0, 0.0, 0.0};        ///< [m]; only z is held (altitude, free translation)
  std::vector<AttitudeStep> steps;                        ///< in time order per axis
  std::vector<AttitudeSine> sines;

  template <class Self, class F>
  static void Fields(Self& s, F&& f) {
    f("roll_rad", s.roll_rad);
    f("pitch_rad", s.pitch_rad);
    f("yaw_rad", s.yaw_rad);
    f("position_m", s.position_m);
    f("steps", s.steps);
    f("sines", s.sines);
  }
};

/// The reference at time t_s (yaw as given; errors wrap it).
Reference ReferenceAt(const ReferenceConfig& c, double t_s);

}  // namespace xquad
