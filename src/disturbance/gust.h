#pragma once
// The discrete 1-cosine gust (MIL-F-8785C): v = (V_m/2)(1 − cos(π x/d_m)) for 0 ≤ x ≤ d_m, V_m beyond, 0 before,
// with x = U (t − start) the distance the air has carried the gust front past the vehicle.

#include <array>

namespace xquad {

/// A 1-cosine gust of a wind entry.
struct GustConfig {
  double amplitude_mps = 0.0;                ///< V_m, the speed it reaches [m/s]
  double length_m = 10.0;                    ///< d_m, the distance over which it builds up [m]
  double start_s = 0.0;                      ///< when its front reaches the vehicle [s]
  std::array<double, 3> direction{0, 0, 0};  ///< unit vector it blows along, world; 0 = the mean wind's u
  double speed_mps = 0.0;                    ///< U, the speed it travels at [m/s]; 0 = the mean wind speed

  template <class Self, class F>
  static void Fields(Self& s, F&& f) {
    f("amplitude_mps", s.amplitude_mps);
    f("length_m", s.length_m);
    f("start_s", s.start_s);
    f("direction", s.direction);
    f("speed_mps", s.speed_mps);
  }
};

/// The gust's speed at t_s [m/s]: V_m amplitude, d_m length, U > 0 the travel speed.
double OneMinusCosineGust(double amplitude_mps, double length_m, double travel_speed_mps, double start_s, double t_s);

}  // namespace xquad
