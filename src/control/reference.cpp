#include "control/reference.h"

#include <cmath>

namespace xquad {
namespace {

double& AxisOf(Euler& e, Axis a) {
  switch (a) {
    case Axis::kRoll:
      return e.roll_rad;
    case Axis::kPitch:
      return e.pitch_rad;
    case Axis::kYaw:
      break;
  }
  return e.yaw_rad;
}

}  // namespace

Reference ReferenceAt(const ReferenceConfig& c, double t_s) {
  Reference r;
  r.attitude = {c.roll_rad, c.pitch_rad, c.yaw_rad};
  r.p_W = Eigen::Vector3d(c.position_m[0], c.position_m[1], c.position_m[2]);
  for (const AttitudeStep& s : c.steps) {
    if (t_s >= s.t_s) AxisOf(r.attitude, s.axis) = s.value_rad;
  }
  for (const AttitudeSine& s : c.sines) {
    AxisOf(r.attitude, s.axis) += s.amplitude_rad * std::sin(2.0 * M_PI * s.frequency_Hz * t_s + s.phase_rad);
  }
  return r;
}

}  // namespace xquad
