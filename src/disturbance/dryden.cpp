#include "disturbance/dryden.h"

#include <Eigen/Cholesky>
#include <cmath>

#include "config/demand.h"

namespace xquad {
namespace {

constexpr double kFtPerM = 1.0 / 0.3048;
constexpr double kMpsPerKt = 1852.0 / 3600.0;

// ∫₀^h τⁿ e^{−aτ} dτ = n!/a^{n+1} · P(n+1, ah), P the regularised lower incomplete gamma function. For small ah
// the tail series e^{−x} Σ_{k>n} x^k/k! avoids the cancellation of 1 − e^{−x} Σ_{k≤n} x^k/k! (which for n = 2
// would lose every digit of Q_d's dt³ entry at dt ≪ L/V).
double ExpMoment(int n, double a, double h) {
  const double x = a * h;
  double p = 0.0;
  if (x < 1.0) {
    double term = 1.0;
    for (int k = 1; k <= n + 1; ++k) term *= x / k;
    for (int k = n + 1; k < n + 40 && term > 0.0; ++k) {  // x < 1: terms fall faster than 1/k!
      p += term;
      term *= x / (k + 1);
    }
    p *= std::exp(-x);
  } else {
    double head = 0.0, term = 1.0;
    for (int k = 0; k <= n; ++k) {
      head += term;
      term *= x / (k + 1);
    }
    p = 1.0 - std::exp(-x) * head;
  }
  double factorial = 1.0;
  for (int k = 2; k <= n; ++k) factorial *= k;
  return factorial / std::pow(a, n + 1) * p;
}

Eigen::Matrix2d LowerCholesky(const Eigen::Matrix2d& m, int n) {
  if (n == 1) {
    Eigen::Matrix2d l = Eigen::Matrix2d::Zero();
    l(0, 0) = std::sqrt(m(0, 0));
    return l;
  }
  const Eigen::LLT<Eigen::Matrix2d> llt(m);
  XQ_DEMAND(llt.info() == Eigen::Success, "Dryden covariance not positive definite");
  return llt.matrixL();
}

}  // namespace

DrydenScales LowAltitudeScales(double altitude_m, double w20_mps) {
  const double h_ft = altitude_m * kFtPerM;
  const double base = 0.177 + 0.000823 * h_ft;
  DrydenScales s;
  const double L_uv_m = h_ft / std::pow(base, 1.2) / kFtPerM;
  s.length_m = {L_uv_m, L_uv_m, altitude_m};
  const double sigma_w = 0.1 * w20_mps;
  const double sigma_uv = sigma_w / std::pow(base, 0.4);
  s.sigma_mps = {sigma_uv, sigma_uv, sigma_w};
  return s;
}

double SeverityW20Mps(int severity_level) { return 15.0 * severity_level * kMpsPerKt; }

DrydenFilter::DrydenFilter(DrydenShape shape, double sigma_mps, double length_m, double airspeed_mps, double dt_s) {
  XQ_DEMAND(sigma_mps >= 0.0 && length_m > 0.0 && airspeed_mps > 0.0 && dt_s > 0.0, "Dryden filter parameters");
  const double T = length_m / airspeed_mps;  // correlation time L/V [s]
  const double e = std::exp(-dt_s / T);
  phi_.setZero();
  q_chol_.setZero();
  p_chol_.setZero();
  c_.setZero();
  if (shape == DrydenShape::kFirstOrder) {
    // ẋ = −x/T + n, y = (K/T) x, K = σ √(2T/π): P = πT/2; Q_d = P (1 − e^{−2dt/T}).
    n_ = 1;
    const double P = M_PI * T / 2.0;
    phi_(0, 0) = e;
    q_chol_(0, 0) = std::sqrt(-P * std::expm1(-2.0 * dt_s / T));
    p_chol_(0, 0) = std::sqrt(P);
    c_(0) = sigma_mps * std::sqrt(2.0 * T / M_PI) / T;
    return;
  }
  // Companion form of (1 + √3 T s)/(1 + T s)²: ẋ1 = x2, ẋ2 = −x1/T² − 2 x2/T + n, y = K (x1/T² + √3 x2/T),
  // K = σ √(T/π). A has the double eigenvalue −1/T, so e^{At} = e^{−t/T} (I + (A + I/T) t), and
  // e^{Aτ} B = e^{−τ/T} (τ, 1 − τ/T). The stationary covariance is diag(π T³/4, π T/4).
  n_ = 2;
  Eigen::Matrix2d A;
  A << 0.0, 1.0, -1.0 / (T * T), -2.0 / T;
  phi_ = e * (Eigen::Matrix2d::Identity() + (A + Eigen::Matrix2d::Identity() / T) * dt_s);
  const double a = 2.0 / T;
  const double I0 = ExpMoment(0, a, dt_s), I1 = ExpMoment(1, a, dt_s), I2 = ExpMoment(2, a, dt_s);
  Eigen::Matrix2d Q;
  Q(0, 0) = I2;
  Q(0, 1) = Q(1, 0) = I1 - I2 / T;
  Q(1, 1) = I0 - 2.0 * I1 / T + I2 / (T * T);
  q_chol_ = LowerCholesky(M_PI * Q, 2);
  Eigen::Matrix2d P = Eigen::Matrix2d::Zero();
  P(0, 0) = M_PI * T * T * T / 4.0;
  P(1, 1) = M_PI * T / 4.0;
  p_chol_ = LowerCholesky(P, 2);
  const double K = sigma_mps * std::sqrt(T / M_PI);
  c_ << K / (T * T), K * std::sqrt(3.0) / T;
}

double DrydenFilter::Draw(std::mt19937_64* rng) { return normal_(*rng); }

void DrydenFilter::Start(std::mt19937_64* rng) {
  Eigen::Vector2d z(Draw(rng), 0.0);
  if (n_ == 2) z(1) = Draw(rng);
  x_ = p_chol_ * z;
}

double DrydenFilter::Step(std::mt19937_64* rng) {
  const double y = c_ * x_;
  Eigen::Vector2d z(Draw(rng), 0.0);
  if (n_ == 2) z(1) = Draw(rng);
  x_ = phi_ * x_ + q_chol_ * z;
  return y;
}

DrydenTurbulence::DrydenTurbulence(const DrydenScales& s, double airspeed_mps, double dt_s, std::uint64_t seed)
    : rng_(seed),
      filter_{DrydenFilter(DrydenShape::kFirstOrder, s.sigma_mps[0], s.length_m[0], airspeed_mps, dt_s),
              DrydenFilter(DrydenShape::kSecondOrder, s.sigma_mps[1], s.length_m[1], airspeed_mps, dt_s),
              DrydenFilter(DrydenShape::kSecondOrder, s.sigma_mps[2], s.length_m[2], airspeed_mps, dt_s)} {
  for (DrydenFilter& f : filter_) f.Start(&rng_);
}

Eigen::Vector3d DrydenTurbulence::Step() {
  return {filter_[0].Step(&rng_), filter_[1].Step(&rng_), filter_[2].Step(&rng_)};
}

}  // namespace xquad
