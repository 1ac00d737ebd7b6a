#pragma once
// Pipeline stage between control and actuate: a transport delay of whole physics steps on the rotor commands
// (`controller.delay_s`). A ring buffer sized once at set-up; nothing allocates per step.

#include <vector>

#include "model/rotor_speeds.h"

namespace xquad {

class CommandDelay {
 public:
  /// `steps`: the delay in physics steps (0: none); the buffer starts full of `initial` (what the rotors were
  /// commanded before the run: hover).
  CommandDelay(long long steps, const RotorSpeeds& initial);
  /// Takes this step's command and returns the one given `steps` steps ago (this one when steps = 0).
  const RotorSpeeds& Push(const RotorSpeeds& w_cmd_radps);
  long long steps() const { return static_cast<long long>(ring_.size()); }

 private:
  std::vector<RotorSpeeds> ring_;  // the last `steps` commands, oldest at next_
  size_t next_ = 0;
  RotorSpeeds out_;
};

}  // namespace xquad
