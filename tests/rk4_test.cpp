#include "plant/rk4.h"

#include <gtest/gtest.h>

#include <cmath>

namespace xquad {
namespace {

double Advance(double x, double d, double h) { return x + h * d; }

TEST(Rk4, OneStepOfExponentialIsTheQuarticTaylorPolynomial) {
  const double h = 0.1;
  const double x = Rk4Step(
      1.0, h, [](double v) { return v; }, Advance);
  // For x' = x, classic RK4 is exactly 1 + h + h²/2 + h³/6 + h⁴/24; rounding only.
  EXPECT_NEAR(x, 1.0 + h + h * h / 2 + h * h * h / 6 + h * h * h * h / 24, 1e-15);
}

TEST(Rk4, GlobalErrorIsFourthOrder) {
  // x' = -x², x(0) = 1: x(t) = 1/(1+t). Halving h divides the error at t = 1 by 2⁴.
  auto error = [](int n) {
    double x = 1.0;
    for (int i = 0; i < n; ++i)
      x = Rk4Step(
          x, 1.0 / n, [](double v) { return -v * v; }, Advance);
    return std::abs(x - 0.5);
  };
  const double order = std::log2(error(20) / error(40));
  EXPECT_NEAR(order, 4.0, 0.1);  // asymptotic regime at h = 0.05: within 0.1 of the theoretical order
}

}  // namespace
}  // namespace xquad
