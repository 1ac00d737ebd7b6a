#pragma once
// Dryden turbulence (MIL-F-8785C, low altitude): the scale lengths and intensities from altitude and W20, and
// the three shaping filters, discretised exactly so that each component's stationary variance is σ² whatever dt.
//
// Noise convention: the PSD Φ(ω) = |H(jω)|² is one-sided per rad/s with ∫₀^∞ Φ dω = σ², so the filters are driven
// by white noise of one-sided PSD 1 per rad/s (two-sided intensity π):
//   H_u(s) = σ_u √(2 L_u / (π V)) / (1 + (L_u/V) s)
//   H_v(s) = σ_v √(L_v / (π V)) (1 + √3 (L_v/V) s) / (1 + (L_v/V) s)²,  H_w likewise with L_w, σ_w.
// MIL-HDBK-1797 halves L_v and L_w and writes 2 L_v, 2 L_w in the filters: the same filters below 1000 ft.

#include <Eigen/Core>
#include <array>
#include <random>

namespace xquad {

/// The low-altitude range of the scales [m]: 10 ft to 1000 ft.
inline constexpr double kDrydenMinAltitudeM = 3.048;
inline constexpr double kDrydenMaxAltitudeM = 304.8;

/// Intensities and scale lengths of the three components u, v, w.
struct DrydenScales {
  std::array<double, 3> sigma_mps{0.0, 0.0, 0.0};  ///< σ_u, σ_v, σ_w [m/s]
  std::array<double, 3> length_m{0.0, 0.0, 0.0};   ///< L_u, L_v, L_w [m]
};

/// MIL-F-8785C below 1000 ft, with h the altitude in ft: L_w = h, L_u = L_v = h / (0.177 + 0.000823 h)^1.2;
/// σ_w = 0.1 W20, σ_u = σ_v = σ_w / (0.177 + 0.000823 h)^0.4. `w20_mps` is the wind speed at 20 ft.
DrydenScales LowAltitudeScales(double altitude_m, double w20_mps);

/// W20 of the standard's light, moderate and severe turbulence: 15, 30, 45 kt [m/s].
double SeverityW20Mps(int severity_level);

/// Which shaping filter a component has.
enum class DrydenShape { kFirstOrder, kSecondOrder };

/// One component's shaping filter, exactly discretised: x_{k+1} = Φ x_k + w_k with w_k ~ N(0, Q_d),
/// Q_d = ∫₀^dt e^{Aτ} B π Bᵀ e^{Aᵀτ} dτ (so the stationary covariance P solves P = Φ P Φᵀ + Q_d, as the continuous
/// filter's does), output y = C x. Starts in its stationary distribution.
class DrydenFilter {
 public:
  /// σ [m/s], L [m], V the air speed [m/s], dt [s].
  DrydenFilter(DrydenShape shape, double sigma_mps, double length_m, double airspeed_mps, double dt_s);
  /// Draws the initial state from the stationary distribution.
  void Start(std::mt19937_64* rng);
  /// The output now [m/s], then one step on.
  double Step(std::mt19937_64* rng);

 private:
  double Draw(std::mt19937_64* rng);
  int n_ = 1;               // state size, 1 or 2
  Eigen::Matrix2d phi_;     // transition over dt
  Eigen::Matrix2d q_chol_;  // lower Cholesky factor of Q_d
  Eigen::Matrix2d p_chol_;  // lower Cholesky factor of the stationary covariance
  Eigen::RowVector2d c_;    // output row
  Eigen::Vector2d x_{0.0, 0.0};
  std::normal_distribution<double> normal_{0.0, 1.0};
};

/// The three components, each its own filter, on one seeded stream (drawn u, v, w in turn each step).
class DrydenTurbulence {
 public:
  DrydenTurbulence(const DrydenScales& scales, double airspeed_mps, double dt_s, std::uint64_t seed);
  /// (u, v, w) now [m/s], then one step on.
  Eigen::Vector3d Step();

 private:
  std::mt19937_64 rng_;
  std::array<DrydenFilter, 3> filter_;
};

}  // namespace xquad
