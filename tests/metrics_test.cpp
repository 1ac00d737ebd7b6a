#include "metrics/metrics.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <random>

namespace xquad {
namespace {

constexpr double kDt = 0.001;

std::vector<double> Sample(double duration_s, double (*f)(double)) {
  std::vector<double> e;
  const long long n = std::llround(duration_s / kDt);
  for (long long k = 0; k <= n; ++k) e.push_back(f(static_cast<double>(k) * kDt));
  return e;
}

TEST(Metrics, SineOverWholePeriodsHasRmsAOverRoot2) {
  const auto e = Sample(10.0, [](double t) { return 0.3 * std::sin(2.0 * M_PI * 0.5 * t); });
  const AxisMetrics m = ComputeAxisMetrics(e, kDt, 0.01);
  // 10001 samples of whole periods: mean of sin² is exactly 1/2 over the 10000 distinct samples; the
  // extra endpoint (sin = 0) scales it by 10000/10001.
  EXPECT_NEAR(m.rms_error_rad, 0.3 / std::sqrt(2.0) * std::sqrt(10000.0 / 10001.0), 1e-12);
  EXPECT_NEAR(m.max_abs_error_rad, 0.3, 1e-12);
  // The sine re-enters the band |e| <= 0.01 for good only near its final zero at t = 10 s, from
  // t = 10 - asin(0.01/0.3)/π on; the metric picks the first sample after that, within one step.
  ASSERT_TRUE(m.settling_time_s.has_value());
  EXPECT_NEAR(*m.settling_time_s, 10.0 - std::asin(0.01 / 0.3) / M_PI, kDt);
}

TEST(Metrics, ExponentialSettlesWhenItEntersTheBand) {
  const auto e = Sample(10.0, [](double t) { return -0.5 * std::exp(-t); });
  const AxisMetrics m = ComputeAxisMetrics(e, kDt, 0.01);
  // |e| = 0.5 e^-t <= 0.01 from t = ln 50 on; the first sample at or after it, within one step.
  ASSERT_TRUE(m.settling_time_s.has_value());
  EXPECT_NEAR(*m.settling_time_s, std::log(50.0), kDt);
  EXPECT_DOUBLE_EQ(m.max_abs_error_rad, 0.5);
  // Mean over the last second ≈ -0.5 ∫_9^10 e^-t dt = -0.5 (e^-9 - e^-10); the 1001 samples include both
  // ends, which biases the mean by ~dt/2 relative (5e-4): tolerance 1e-3 relative.
  const double integral = -0.5 * (std::exp(-9.0) - std::exp(-10.0));
  EXPECT_NEAR(*m.steady_state_error_rad, integral, 1e-3 * std::abs(integral));
  // Settling to final: |e - e_final| <= 2% of 0.5 = 0.01, same crossing up to the tiny e_final.
  ASSERT_TRUE(m.settling_to_final_s.has_value());
  EXPECT_NEAR(*m.settling_to_final_s, std::log(50.0), 0.01);
}

TEST(Metrics, SettlingIsNullWhenTheLastSampleIsOutsideTheBand) {
  std::vector<double> e(1000, 0.0);
  e.back() = 0.02;
  EXPECT_FALSE(ComputeAxisMetrics(e, kDt, 0.01).settling_time_s.has_value());
}

TEST(Metrics, SettlingIsZeroWhenNeverOutside) {
  std::vector<double> e(1000, 0.005);
  const AxisMetrics m = ComputeAxisMetrics(e, kDt, 0.01);
  EXPECT_EQ(*m.settling_time_s, 0.0);
  EXPECT_DOUBLE_EQ(*m.steady_state_error_rad, 0.005);  // a mean of equal numbers, up to summation rounding
}

TEST(Metrics, ShortRunsUseTheLastTenPercentForSteadyState) {
  // 0.5 s: 501 samples, the last 10% (50 steps) are 1.0, the rest 0.
  std::vector<double> e(501, 0.0);
  for (size_t k = 451; k < e.size(); ++k) e[k] = 1.0;
  EXPECT_NEAR(*ComputeAxisMetrics(e, kDt, 0.01).steady_state_error_rad, 50.0 / 51.0, 1e-15);
}

}  // namespace
}  // namespace xquad

namespace xquad {
namespace {

// The metrics as the definitions read, from the whole series at once (the reference the streaming must equal).
AxisMetrics WholeSeriesMetrics(const std::vector<double>& e, double dt_s, double band_rad) {
  AxisMetrics m;
  double sum_sq = 0.0;
  for (double v : e) {
    m.max_abs_error_rad = std::max(m.max_abs_error_rad, std::abs(v));
    sum_sq += v * v;
  }
  m.rms_error_rad = std::sqrt(sum_sq / static_cast<double>(e.size()));
  auto settling = [&](double centre, double band) -> std::optional<double> {
    for (size_t k = e.size(); k-- > 0;) {
      if (std::abs(e[k] - centre) > band) {
        if (k + 1 == e.size()) return std::nullopt;
        return static_cast<double>(k + 1) * dt_s;
      }
    }
    return 0.0;
  };
  m.settling_time_s = settling(0.0, band_rad);
  const size_t last = e.size() - 1;
  const size_t tail = static_cast<double>(last) * dt_s >= 1.0
                          ? static_cast<size_t>(std::llround(1.0 / dt_s))
                          : static_cast<size_t>(std::llround(0.1 * static_cast<double>(last)));
  double sum = 0.0;
  for (size_t k = last - std::min(tail, last); k <= last; ++k) sum += e[k];
  m.steady_state_error_rad = sum / static_cast<double>(std::min(tail, last) + 1);
  m.settling_to_final_s = settling(*m.steady_state_error_rad, 0.02 * m.max_abs_error_rad);
  return m;
}

void ExpectSame(const AxisMetrics& a, const AxisMetrics& b) {
  EXPECT_EQ(a.max_abs_error_rad, b.max_abs_error_rad);
  EXPECT_EQ(a.rms_error_rad, b.rms_error_rad);
  EXPECT_EQ(a.settling_time_s, b.settling_time_s);
  EXPECT_EQ(a.settling_to_final_s, b.settling_to_final_s);
  EXPECT_EQ(a.steady_state_error_rad, b.steady_state_error_rad);
}

// Streaming with a spill file every 7 samples gives the whole-series numbers exactly, for runs shorter and
// longer than a second (the tail rule changes there), decaying and noisy.
TEST(AxisMetricsAccumulator, SpillingToDiskGivesTheWholeSeriesNumbersExactly) {
  std::mt19937_64 rng(3);
  std::normal_distribution<double> noise(0.0, 1e-3);
  for (const size_t n : {1u, 2u, 50u, 999u, 1001u, 5000u}) {
    std::vector<double> e(n);
    for (size_t k = 0; k < n; ++k) e[k] = 0.3 * std::exp(-0.004 * static_cast<double>(k)) + noise(rng);
    AxisMetricsAccumulator acc(0.001, 0.01, 7);
    for (double v : e) acc.Add(v);
    ExpectSame(acc.Finish(), WholeSeriesMetrics(e, 0.001, 0.01));
  }
}

// e = c (constant) over samples k = 0..n: IAE = (n+1)·c·dt and ITAE = c·dt²·Σk = c·dt²·n(n+1)/2, exact sums.
// 1e-12 relative: the sums add n numbers of one sign, each rounding at most 1 ulp (n·1e-16 = 1e-12 at n = 1e4).
TEST(Metrics, IaeAndItaeOfAConstantAreTheRectangleSums) {
  const auto e = Sample(10.0, [](double) { return -0.2; });
  const AxisMetrics m = ComputeAxisMetrics(e, kDt, 0.01);
  const double n = 10000.0;
  EXPECT_NEAR(m.iae_rad_s, (n + 1.0) * 0.2 * kDt, 1e-12 * m.iae_rad_s);
  EXPECT_NEAR(m.itae_rad_s2, 0.2 * kDt * kDt * n * (n + 1.0) / 2.0, 1e-12 * m.itae_rad_s2);
}

}  // namespace
}  // namespace xquad
