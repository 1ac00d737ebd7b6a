#include "model/mixer.h"

#include <Eigen/LU>
#include <cmath>
#include <limits>

namespace xquad {

AllocationMatrix Allocation(const Airframe& a) {
  const RotorSet rotors = Rotors(a);
  AllocationMatrix m(4, rotors.count);
  for (int i = 0; i < rotors.count; ++i) {
    const Rotor& r = rotors[i];
    m(0, i) = r.kt_Ns2;             // u1 = Σ kt w²
    m(1, i) = r.tau_xy_per_w2.x();  // τx = Σ kt p_y w²
    m(2, i) = r.tau_xy_per_w2.y();  // τy = -Σ kt p_x w²
    m(3, i) = -r.spin * r.kd_Nms2;  // τz = Σ -s_i kd w²
  }
  return m;
}

Wrench Allocate(const AllocationMatrix& allocation, const RotorSpeeds& w_radps) {
  // Summed in rotor order, row by row (the same bits as Eigen's fixed 4×4 product for four rotors).
  double w_sq[kMaxRotors];  // w_i² once, not once per row
  for (int i = 0; i < w_radps.count; ++i) w_sq[i] = w_radps[i] * w_radps[i];
  double v[4] = {0.0, 0.0, 0.0, 0.0};
  for (int i = 0; i < w_radps.count; ++i) {
    for (int row = 0; row < 4; ++row) v[row] += allocation(row, i) * w_sq[i];
  }
  return {v[0], Eigen::Vector3d(v[1], v[2], v[3])};
}

Mixer::Mixer(const Airframe& a)
    : allocation_(Allocation(a)),
      w_max_sq_(a.w_max_radps > 0.0 ? a.w_max_radps * a.w_max_radps : std::numeric_limits<double>::infinity()) {
  if (allocation_.cols() == 4) {
    inverse_ = Eigen::Matrix4d(allocation_).inverse();
  } else {
    const Eigen::Matrix4d aat = allocation_ * allocation_.transpose();
    inverse_ = allocation_.transpose() * aat.inverse();
  }
}

MixResult Mixer::Mix(const Wrench& cmd) const {
  const double c[4] = {cmd.u1_N, cmd.tau_B.x(), cmd.tau_B.y(), cmd.tau_B.z()};
  MixResult out;
  out.w_radps.count = rotor_count();
  for (int i = 0; i < rotor_count(); ++i) {
    double v = 0.0;  // w_i², summed in the order of Eigen's fixed 4×4 product
    for (int j = 0; j < 4; ++j) v += inverse_(i, j) * c[j];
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
