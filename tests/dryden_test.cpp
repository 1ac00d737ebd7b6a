// Dryden turbulence against MIL-F-8785C: the low-altitude scales, each component's standard deviation, its
// power spectral density (Welch) against the standard's spectra, independence of dt, and the seeded stream.

#include "disturbance/dryden.h"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdio>
#include <vector>

namespace xquad {
namespace {

constexpr double kFt = 0.3048;           // m per ft
constexpr double kKt = 1852.0 / 3600.0;  // m/s per kt

// The three components of `scales` at air speed V, n samples at dt.
std::vector<Eigen::Vector3d> Sample(const DrydenScales& scales, double V, double dt, size_t n, std::uint64_t seed) {
  DrydenTurbulence t(scales, V, dt, seed);
  std::vector<Eigen::Vector3d> y(n);
  for (auto& s : y) s = t.Step();
  return y;
}

// Root mean square of component c (the process has zero mean: no mean is estimated).
double Rms(const std::vector<Eigen::Vector3d>& y, int c) {
  double s = 0.0;
  for (const auto& v : y) s += v[c] * v[c];
  return std::sqrt(s / static_cast<double>(y.size()));
}

// Relative standard deviation of the RMS over a record of length T_total, for a Gaussian process of correlation
// time T = L/V: var(s²)/σ⁴ ≈ (2/T_total)∫ρ(τ)² dτ over all τ. For u, ρ = e^{−|τ|/T} gives ∫ρ² = T; for v and w,
// ρ = (1 − |τ|/(2T)) e^{−|τ|/T} gives 0.625 T. So sd(s)/σ ≤ ½ √(2T/T_total) = √(T/(2 T_total)).
double RmsRelativeSd(double T, double T_total) { return std::sqrt(T / (2.0 * T_total)); }

// The standard's spectra, one-sided per rad/s, written out here from MIL-F-8785C (not from the code under test).
double PhiU(double sigma, double L, double V, double w) {
  const double x = L * w / V;
  return sigma * sigma * 2.0 * L / (M_PI * V) / (1.0 + x * x);
}
double PhiVW(double sigma, double L, double V, double w) {
  const double x = L * w / V;
  return sigma * sigma * L / (M_PI * V) * (1.0 + 3.0 * x * x) / ((1.0 + x * x) * (1.0 + x * x));
}

void Fft(std::vector<std::complex<double>>* a) {  // iterative radix-2, size a power of two
  const size_t n = a->size();
  for (size_t i = 1, j = 0; i < n; ++i) {
    size_t bit = n >> 1;
    for (; j & bit; bit >>= 1) j ^= bit;
    j ^= bit;
    if (i < j) std::swap((*a)[i], (*a)[j]);
  }
  for (size_t len = 2; len <= n; len <<= 1) {
    const std::complex<double> wl = std::polar(1.0, -2.0 * M_PI / static_cast<double>(len));
    for (size_t i = 0; i < n; i += len) {
      std::complex<double> w = 1.0;
      for (size_t k = 0; k < len / 2; ++k) {
        const std::complex<double> u = (*a)[i + k], v = (*a)[i + k + len / 2] * w;
        (*a)[i + k] = u + v;
        (*a)[i + k + len / 2] = u - v;
        w *= wl;
      }
    }
  }
}

// Welch's estimate, Hann window, 50% overlap: one-sided PSD per rad/s at ω_k = 2π k / (m dt), k = 0..m/2.
std::vector<double> Welch(const std::vector<Eigen::Vector3d>& y, int c, size_t m, double dt) {
  std::vector<double> win(m), psd(m / 2 + 1, 0.0);
  double w2 = 0.0;
  for (size_t i = 0; i < m; ++i) {
    win[i] = 0.5 - 0.5 * std::cos(2.0 * M_PI * static_cast<double>(i) / static_cast<double>(m));
    w2 += win[i] * win[i];
  }
  int segments = 0;
  for (size_t start = 0; start + m <= y.size(); start += m / 2, ++segments) {
    std::vector<std::complex<double>> a(m);
    for (size_t i = 0; i < m; ++i) a[i] = win[i] * y[start + i][c];
    Fft(&a);
    for (size_t k = 0; k <= m / 2; ++k) psd[k] += std::norm(a[k]);
  }
  // Per Hz one-sided: 2 dt |X|² / Σw²; per rad/s: divided by 2π.
  for (double& p : psd) p *= 2.0 * dt / (w2 * segments) / (2.0 * M_PI);
  return psd;
}

TEST(Dryden, ScalesAreTheLowAltitudeFormulas) {
  const double h_ft = 100.0, w20_kt = 30.0;
  const DrydenScales s = LowAltitudeScales(h_ft * kFt, w20_kt * kKt);
  const double base = 0.177 + 0.000823 * h_ft;  // 0.2593
  const double L_uv_ft = h_ft / std::pow(base, 1.2);
  const double sigma_w = 0.1 * w20_kt * kKt;
  // Identical formulas, different order of unit conversion: rounding only (1e-12).
  EXPECT_NEAR(s.length_m[0], L_uv_ft * kFt, 1e-12 * L_uv_ft);
  EXPECT_NEAR(s.length_m[1], L_uv_ft * kFt, 1e-12 * L_uv_ft);
  EXPECT_NEAR(s.length_m[2], h_ft * kFt, 1e-12 * h_ft);
  EXPECT_NEAR(s.sigma_mps[2], sigma_w, 1e-12);
  EXPECT_NEAR(s.sigma_mps[0], sigma_w / std::pow(base, 0.4), 1e-12);
  // A hand check of the numbers: L_u = 505 ft = 154 m; σ_u = 1.716 σ_w (to the 3 digits written here).
  EXPECT_NEAR(s.length_m[0], 154.0, 0.5);
  EXPECT_NEAR(s.sigma_mps[0] / s.sigma_mps[2], 1.716, 0.001);
  // Light, moderate, severe: W20 = 15, 30, 45 kt.
  EXPECT_NEAR(SeverityW20Mps(1), 15.0 * kKt, 1e-12);
  EXPECT_NEAR(SeverityW20Mps(2), 30.0 * kKt, 1e-12);
  EXPECT_NEAR(SeverityW20Mps(3), 45.0 * kKt, 1e-12);
}

// A record long against the correlation times: σ = (1, 2, 0.5) m/s, L = (2, 3, 1) m, V = 10 m/s, so
// T = L/V = 0.2, 0.3, 0.1 s; 2^20 samples at dt = 0.01 s, T_total = 10486 s.
const DrydenScales kScales{{1.0, 2.0, 0.5}, {2.0, 3.0, 1.0}};
constexpr double kV = 10.0, kDt = 0.01;
constexpr size_t kN = size_t{1} << 20;

TEST(Dryden, EachComponentHasItsSigma) {
  const std::vector<Eigen::Vector3d> y = Sample(kScales, kV, kDt, kN, 42);
  for (int c = 0; c < 3; ++c) {
    const double T = kScales.length_m[c] / kV;
    const double tol = 5.0 * RmsRelativeSd(T, kN * kDt);  // 5 standard deviations: 1.1% to 1.9%
    const double rms = Rms(y, c);
    std::printf("component %d: sigma %.4f, measured %.4f (ratio %.4f, tolerance %.4f)\n", c, kScales.sigma_mps[c], rms,
                rms / kScales.sigma_mps[c], tol);
    EXPECT_NEAR(rms / kScales.sigma_mps[c], 1.0, tol) << "component " << c;
  }
}

TEST(Dryden, WelchPsdMatchesTheStandardsSpectra) {
  const std::vector<Eigen::Vector3d> y = Sample(kScales, kV, kDt, kN, 7);
  const size_t m = 1024;  // 10.24 s segments: bins 0.614 rad/s apart, 2047 segments
  const double dw = 2.0 * M_PI / (m * kDt), ws = 2.0 * M_PI / kDt;
  // Bands [rad/s] around the corners V/L = 3.3 to 10 rad/s, from a decade below Nyquist's 314 rad/s down.
  const double bands[][2] = {{2.0, 6.0}, {6.0, 20.0}, {20.0, 60.0}, {60.0, 150.0}};
  for (int c = 0; c < 3; ++c) {
    const std::vector<double> psd = Welch(y, c, m, kDt);
    for (const auto& b : bands) {
      double est = 0.0, want = 0.0;
      int bins = 0;
      for (size_t k = 1; k < psd.size(); ++k) {
        const double w = static_cast<double>(k) * dw;
        if (w < b[0] || w >= b[1]) continue;
        // Sampling a continuous process folds its spectrum about multiples of the sampling rate ω_s: the
        // discrete sequence's spectrum is Σ_j Φ(|ω + j ω_s|), summed here until the terms are below 1e-6 of it.
        double phi = 0.0;
        for (int j = -200; j <= 200; ++j) {
          const double wj = std::abs(w + j * ws);
          phi += c == 0 ? PhiU(kScales.sigma_mps[c], kScales.length_m[c], kV, wj)
                        : PhiVW(kScales.sigma_mps[c], kScales.length_m[c], kV, wj);
        }
        est += psd[k];
        want += phi;
        ++bins;
      }
      // Each bin's estimate has a relative sd of about 1/√1024 = 3.1% (2047 half-overlapping Hann segments are
      // worth at least the 1024 disjoint ones); a band of n ≥ 6 bins: ≤ 1.3%; 5% is 4 sd, with room for the
      // Hann window's smoothing over ±1 bin (< 1% where the spectrum bends most, near the corner).
      std::printf("component %d, band [%g, %g) rad/s, %d bins: Welch / Dryden = %.4f\n", c, b[0], b[1], bins,
                  est / want);
      EXPECT_NEAR(est / want, 1.0, 0.05) << "component " << c << " band " << b[0];
    }
  }
}

TEST(Dryden, SigmaDoesNotDependOnDt) {
  // T = 0.05 s for every component (L = 0.5 m, V = 10 m/s), 1000 s records: 5 sd = 2.5%.
  const DrydenScales s{{1.0, 1.0, 1.0}, {0.5, 0.5, 0.5}};
  const double T_total = 1000.0, tol = 5.0 * RmsRelativeSd(0.05, T_total);
  for (double dt : {1e-3, 2.5e-4}) {
    const std::vector<Eigen::Vector3d> y = Sample(s, 10.0, dt, static_cast<size_t>(T_total / dt), 3);
    for (int c = 0; c < 3; ++c) {
      std::printf("dt %g s, component %d: rms %.4f (sigma 1, tolerance %.4f)\n", dt, c, Rms(y, c), tol);
      EXPECT_NEAR(Rms(y, c), 1.0, tol) << "dt " << dt << " component " << c;
    }
  }
}

TEST(Dryden, SigmaHoldsWhenDtExceedsTheCorrelationTime) {
  // L/V = 5 ms against dt = 10 ms (the other branch of the noise covariance's closed form): 2^16 samples,
  // 655 s, 5 sd = 1.0%.
  const DrydenScales s{{1.0, 1.0, 1.0}, {0.05, 0.05, 0.05}};
  const size_t n = size_t{1} << 16;
  const double tol = 5.0 * RmsRelativeSd(0.005, n * 0.01);
  const std::vector<Eigen::Vector3d> y = Sample(s, 10.0, 0.01, n, 9);
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(Rms(y, c), 1.0, tol) << "component " << c;
}

TEST(Dryden, LongCorrelationTimesAtSmallDtStayFinite) {
  // Hover's floor (V = 1 m/s) at 300 m: T_u = 1200 s against dt = 0.25 ms, dt/T ~ 2e-7: the noise covariance's
  // dt³ entry must not cancel to zero or below.
  const DrydenScales s = LowAltitudeScales(300.0, 45.0 * kKt);
  const std::vector<Eigen::Vector3d> y = Sample(s, 1.0, 2.5e-4, 1000, 5);
  for (const auto& v : y) EXPECT_TRUE(v.allFinite());
}

TEST(Dryden, SameSeedSameBytesOtherSeedDiffers) {
  const std::vector<Eigen::Vector3d> a = Sample(kScales, kV, kDt, 1000, 11), b = Sample(kScales, kV, kDt, 1000, 11),
                                     c = Sample(kScales, kV, kDt, 1000, 12);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
}

}  // namespace
}  // namespace xquad
