#pragma once
// Pipeline stage 3, actuate: the rotors follow their commands through a first-order motor lag (none when
// tau_motor_s = 0). The result is the "applied" speeds the plant receives and the controller reads next.

#include "model/airframe.h"
#include "model/rotor_speeds.h"

namespace xquad {

class Actuators {
 public:
  Actuators(const Airframe& a, double dt_s);
  /// Moves the applied speeds toward the commands over one step: w += α (w_cmd − w), α = 1 − exp(−dt/τ).
  void Apply(const RotorSpeeds& w_cmd_radps, RotorSpeeds* w_applied_radps) const;

 private:
  double alpha_;  // [-]
};

}  // namespace xquad
