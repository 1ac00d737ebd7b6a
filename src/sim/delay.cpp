#include "sim/delay.h"

namespace xquad {

CommandDelay::CommandDelay(long long steps, const RotorSpeeds& initial)
    : ring_(static_cast<size_t>(steps > 0 ? steps : 0), initial), out_(initial) {}

const RotorSpeeds& CommandDelay::Push(const RotorSpeeds& w_cmd) {
  if (ring_.empty()) {
    out_ = w_cmd;
    return out_;
  }
  out_ = ring_[next_];
  ring_[next_] = w_cmd;
  next_ = next_ + 1 == ring_.size() ? 0 : next_ + 1;
  return out_;
}

}  // namespace xquad
