#include "control/afc.h"

#include <cmath>

namespace xquad {
namespace {

double Sign(double v) { return v > 0.0 ? 1.0 : (v < 0.0 ? -1.0 : 0.0); }

// Rotor patterns of a positive roll and a positive pitch differential of an x4 airframe, rotors 1..4 (eq. 23's
// increment goes to every rotor whole, with the differential's sign).
constexpr int kX4 = 4;
constexpr double kRollPattern[kX4] = {+1.0, +1.0, -1.0, -1.0};
constexpr double kPitchPattern[kX4] = {-1.0, +1.0, +1.0, -1.0};

}  // namespace

std::vector<std::string> AfcSignalNames() {
  return {"w_afc_roll_radps", "w_afc_pitch_radps", "tau_est_x_Nm", "tau_est_y_Nm"};
}

const Eigen::Vector2d& LowPass::Update(const Eigen::Vector2d& x, double dt_s) {
  if (cutoff_hz_ <= 0.0) {
    y_ = x;
    return y_;
  }
  if (dt_s != last_dt_s_) {
    alpha_ = 1.0 - std::exp(-2.0 * M_PI * cutoff_hz_ * dt_s);
    last_dt_s_ = dt_s;
  }
  y_ += alpha_ * (x - y_);
  return y_;
}

Eigen::Vector2d SpeedDifferentials(const RotorSpeeds& w) {
  Eigen::Vector2d d{0.0, 0.0};
  for (int i = 0; i < kX4; ++i) {
    d.x() += kRollPattern[i] * w[i];
    d.y() += kPitchPattern[i] * w[i];
  }
  return d;
}

bool AddAfcSpeeds(const Eigen::Vector2d& w_afc_radps, double w_max_radps, RotorSpeeds* w_radps) {
  bool clamped = false;
  for (int i = 0; i < kX4; ++i) {
    double& w = (*w_radps)[i];
    w += kRollPattern[i] * w_afc_radps.x() + kPitchPattern[i] * w_afc_radps.y();
    if (w < 0.0) {
      w = 0.0;
      clamped = true;
    }
    if (w_max_radps > 0.0 && w > w_max_radps) {
      w = w_max_radps;
      clamped = true;
    }
  }
  return clamped;
}

PaperAfc::PaperAfc(const Airframe& a, double csens)
    : kt_L_(a.kt_Ns2 * a.arm_m), inertia_(a.inertia_kgm2[0], a.inertia_kgm2[1]), csens_(csens) {}

Eigen::Vector2d PaperAfc::Update(const Eigen::Vector3d& w_WB_B, double dt_s, const RotorSpeeds& w_applied_prev) {
  const Eigen::Vector2d pq(w_WB_B.x(), w_WB_B.y());
  Eigen::Vector2d w_afc{0.0, 0.0};
  if (first_) {
    // k = 0: no previous rate, no previous differential: γ = 0, W = 0, so γ_afc = 0.
    first_ = false;
    pq_prev_ = pq;
    gamma_afc_.setZero();
    return w_afc;
  }
  const Eigen::Vector2d gamma = (pq - pq_prev_) / dt_s;  // eq. 19
  pq_prev_ = pq;
  const Eigen::Vector2d W = SpeedDifferentials(w_applied_prev);  // eq. 20
  for (int a = 0; a < 2; ++a) {
    const double gamma_ref = kt_L_ * W[a] * std::abs(W[a]) / inertia_[a];  // eq. 21 as printed
    gamma_afc_[a] = gamma_ref - gamma[a];                                  // eq. 22
    w_afc[a] = csens_ * Sign(gamma_afc_[a]) * std::sqrt(std::abs(gamma_afc_[a]) * inertia_[a] / kt_L_);  // eq. 23
  }
  return w_afc;
}

TorqueAfc::TorqueAfc(const Airframe& a, const AfcConfig& c)
    : inertia_n_(c.inertia_scale * a.inertia_kgm2[0], c.inertia_scale * a.inertia_kgm2[1]),
      gain_(c.gain),
      alpha_lpf_(c.filter_hz),
      tau_lpf_(c.filter_hz) {}

Eigen::Vector2d TorqueAfc::Update(const Eigen::Vector3d& w_WB_B, double dt_s,
                                  const Eigen::Vector2d& tau_applied_prev_B) {
  const Eigen::Vector2d pq(w_WB_B.x(), w_WB_B.y());
  Eigen::Vector2d alpha{0.0, 0.0};  // measured angular acceleration over the previous step [rad/s²]
  if (!first_) alpha = (pq - pq_prev_) / dt_s;
  first_ = false;
  pq_prev_ = pq;
  // I α = τ_applied + τ_dist, so τ_dist = I α - τ_applied; both through the same filter keeps them in step.
  q_ = inertia_n_.cwiseProduct(alpha_lpf_.Update(alpha, dt_s)) - tau_lpf_.Update(tau_applied_prev_B, dt_s);
  return q_;
}

}  // namespace xquad
