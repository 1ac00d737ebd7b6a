#include "sim/check.h"

#include <gtest/gtest.h>

#include <limits>

namespace xquad {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// A state whose thirteen numbers are all `v`.
RigidState Filled(double v) {
  RigidState x;
  x.p_WB_W.setConstant(v);
  x.v_WB_W.setConstant(v);
  x.q_WB.coeffs().setConstant(v);
  x.w_WB_B.setConstant(v);
  return x;
}

// Number `i` (0..12) of the state: p, v, q (x, y, z, w), w.
double& Element(RigidState& x, int i) {
  if (i < 3) return x.p_WB_W[i];
  if (i < 6) return x.v_WB_W[i - 3];
  if (i < 10) return x.q_WB.coeffs()[i - 6];
  return x.w_WB_B[i - 10];
}

TEST(Check, AnyOneNonFiniteNumberMakesTheStateNonFinite) {
  for (int i = 0; i < 13; ++i) {
    for (const double bad : {kInf, -kInf, kNaN, -kNaN}) {
      RigidState x = Filled(0.5);
      Element(x, i) = bad;
      EXPECT_FALSE(StateIsFinite(x)) << "element " << i << " = " << bad;
    }
  }
}

TEST(Check, LargeAndSignedZeroFiniteNumbersAreFinite) {
  // Their sum overflows (13 · 1e308), which a test that summed the numbers themselves would take for infinity.
  EXPECT_TRUE(StateIsFinite(Filled(1e308)));
  EXPECT_TRUE(StateIsFinite(Filled(-std::numeric_limits<double>::max())));
  EXPECT_TRUE(StateIsFinite(Filled(-0.0)));
  EXPECT_TRUE(StateIsFinite(Filled(std::numeric_limits<double>::denorm_min())));
  RigidState mixed = Filled(-0.0);
  for (int i = 0; i < 13; i += 2) Element(mixed, i) = i % 4 == 0 ? 1e308 : -1e-300;
  EXPECT_TRUE(StateIsFinite(mixed));
}

TEST(Check, RateLimitAndStepSizeDecideAHoldingState) {
  RigidState x;
  x.w_WB_B = Eigen::Vector3d(0.0, 0.0, kDivergedRateRadps);
  EXPECT_TRUE(StateHolds(x, 1e-4));  // at the limit: holds (|w| dt = 0.1 < π/4)
  x.w_WB_B.z() = std::nextafter(kDivergedRateRadps, kInf);
  EXPECT_FALSE(StateHolds(x, 1e-4));
  // 10 rad/s: π/4 per step at dt = π/40 s.
  x.w_WB_B = Eigen::Vector3d(6.0, 8.0, 0.0);
  EXPECT_TRUE(StateHolds(x, 0.07));
  EXPECT_FALSE(StateHolds(x, 0.08));
  x.w_WB_B.x() = kNaN;
  EXPECT_FALSE(StateHolds(x, 1e-4));
}

}  // namespace
}  // namespace xquad
