#include "sim/actuate.h"

#include <cmath>

namespace xquad {

Actuators::Actuators(const Airframe& a, double dt_s)
    : alpha_(a.tau_motor_s > 0.0 ? 1.0 - std::exp(-dt_s / a.tau_motor_s) : 1.0) {}

void Actuators::Apply(const RotorSpeeds& w_cmd, RotorSpeeds* w) const {
  for (int i = 0; i < w->count; ++i) (*w)[i] += alpha_ * (w_cmd[i] - (*w)[i]);
}

}  // namespace xquad
