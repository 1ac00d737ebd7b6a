#include "sim/sense.h"

namespace xquad {

Sensors::Sensors(const SensorsConfig& c, std::uint64_t seed)
    : noise_radps_(c.gyro_noise_radps),
      bias_radps_(c.gyro_bias_radps[0], c.gyro_bias_radps[1], c.gyro_bias_radps[2]),
      rng_(seed) {}

void Sensors::Measure(const RigidState& x, const Euler& att, Measurement* m) {
  m->attitude = att;
  m->w_WB_B = x.w_WB_B + bias_radps_;
  if (noise_radps_ > 0.0) {
    for (int i = 0; i < 3; ++i) m->w_WB_B[i] += noise_radps_ * unit_normal_(rng_);
  }
  m->p_WB_W = x.p_WB_W;
  m->v_WB_W = x.v_WB_W;
}

}  // namespace xquad
