#include "control/pd.h"

#include <algorithm>
#include <cmath>

namespace xquad {

Eigen::Vector3d PdTorque(const PdGains& g, const Measurement& m, const Reference& r) {
  const double e_roll = r.attitude.roll_rad - m.attitude.roll_rad;
  const double e_pitch = r.attitude.pitch_rad - m.attitude.pitch_rad;
  const double e_yaw = WrapAngle(r.attitude.yaw_rad - m.attitude.yaw_rad);
  return {g.roll.kp * e_roll - g.roll.kd * m.w_WB_B.x(), g.pitch.kp * e_pitch - g.pitch.kd * m.w_WB_B.y(),
          g.yaw.kp * e_yaw - g.yaw.kd * m.w_WB_B.z()};
}

Wrench PdWrench(const PdGains& g, const Airframe& a, bool altitude_hold, const Measurement& m, const Reference& r) {
  Wrench w;
  w.tau_B = PdTorque(g, m, r);
  w.u1_N = CollectiveThrustN(g, a.mass_kg, a.gravity_mps2, altitude_hold, m, r);
  return w;
}

double CollectiveThrustN(const PdGains& g, double mass_kg, double gravity_mps2, bool altitude_hold,
                         const Measurement& m, const Reference& r) {
  if (r.thrust_N > 0.0) return r.thrust_N;  // an outer loop's command (the position controller)
  const double weight_N = mass_kg * gravity_mps2;
  if (!altitude_hold) return weight_N;
  const double f = weight_N + g.altitude.kp * (r.p_W.z() - m.p_WB_W.z()) - g.altitude.kd * m.v_WB_W.z();
  // Tilt compensation 1/(cos roll cos pitch), at most 1/kMinTiltCos: near 90° of tilt it would grow without
  // bound, and turn negative upside down.
  const double tilt_cos = std::cos(m.attitude.roll_rad) * std::cos(m.attitude.pitch_rad);
  return f / std::max(tilt_cos, kMinTiltCos);
}

}  // namespace xquad
