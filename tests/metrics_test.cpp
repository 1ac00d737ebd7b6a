#include "metrics/metrics.h"

#include <gtest/gtest.h>

#include <cmath>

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
