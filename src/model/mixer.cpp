#include "model/mixer.h"

#include <Eigen/LU>
#include <cmath>
#include <limits>

namespace xquad {

Eigen::Matrix4d AllocationMatrix(const Airframe& a) {
  Eigen::Matrix4d m;
  for (int i = 0; i < kRotorCount; ++i) {
    const double b = RotorAzimuthRad(i);
    m(0, i) = a.kt_Ns2;                           // u1 = kt Σ w²
    m(1, i) = a.kt_Ns2 * a.arm_m * std::sin(b);   // τx = kt L Σ sin b_i w²
    m(2, i) = -a.kt_Ns2 * a.arm_m * std::cos(b);  // τy = -kt L Σ cos b_i w²
    m(3, i) = -RotorSpinSign(i) * a.kd_Nms2;      // τz = Σ -s_i kd w²
  }
  return m;
}

Wrench Allocate(const Eigen::Matrix4d& allocation, const RotorSpeeds& w_radps) {
  Eigen::Vector4d w2;
  for (int i = 0; i < kRotorCount; ++i) w2[i] = w_radps[i] * w_radps[i];
  const Eigen::Vector4d v = allocation * w2;
  return {v[0], v.tail<3>()};
}

Mixer::Mixer(const Airframe& a)
    : allocation_(AllocationMatrix(a)),
      inverse_(allocation_.inverse()),
      w_max_sq_(a.w_max_radps > 0.0 ? a.w_max_radps * a.w_max_radps : std::numeric_limits<double>::infinity()) {}

MixResult Mixer::Mix(const Wrench& cmd) const {
  const Eigen::Vector4d w2 = inverse_ * Eigen::Vector4d(cmd.u1_N, cmd.tau_B.x(), cmd.tau_B.y(), cmd.tau_B.z());
  MixResult out;
  for (int i = 0; i < kRotorCount; ++i) {
    double v = w2[i];
    if (v < 0.0) {
      v = 0.0;
      out.saturated = true;
    }
    if (v > w_max_sq_) {
      v = w_max_sq_;
      out.saturated = true;
    }
    out.w_radps[i] = std::sqrt(v);
  }
  return out;
}

}  // namespace xquad
