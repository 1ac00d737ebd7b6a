#include "control/pd.h"

#include <gtest/gtest.h>

#include <cmath>

namespace xquad {
namespace {

TEST(Pd, TorqueIsKpTimesErrorMinusKdTimesBodyRate) {
  const PdGains g;  // Table 2
  Measurement m;
  m.attitude = {0.1, -0.2, 0.05};
  m.w_WB_B = Eigen::Vector3d(0.5, -1.0, 2.0);
  const Eigen::Vector3d tau = PdTorque(g, m, Reference{});
  // Worked by hand: 0.097·(-0.1) - 0.036·0.5 = -0.0277; 0.097·0.2 - 0.036·(-1) = 0.0554;
  // 1.368e-4·(-0.05) - 6.84e-5·2 = -1.4364e-4.
  EXPECT_NEAR(tau.x(), -0.0277, 1e-15);
  EXPECT_NEAR(tau.y(), 0.0554, 1e-15);
  EXPECT_NEAR(tau.z(), -1.4364e-4, 1e-18);
}

TEST(Pd, YawErrorTakesTheShortWayRound) {
  const PdGains g;
  Measurement m;
  m.attitude.yaw_rad = 3.0;
  Reference r;
  r.attitude.yaw_rad = -3.0;  // 2π - 6 = 0.283 rad ahead, not 6 rad behind
  EXPECT_NEAR(PdTorque(g, m, r).z(), g.yaw.kp * (2.0 * M_PI - 6.0), 1e-18);
}

TEST(Pd, LockedThrustIsTheWeight) {
  Measurement m;
  m.p_WB_W.z() = -5.0;  // ignored when translation is locked
  EXPECT_DOUBLE_EQ(CollectiveThrustN(PdGains{}, 1.05, 9.81, false, m, Reference{}), 1.05 * 9.81);
}

TEST(Pd, AltitudeHoldDividesByTheTilt) {
  const PdGains g;
  Measurement m;
  m.attitude = {0.3, 0.2, 0.0};
  m.p_WB_W.z() = -0.1;
  m.v_WB_W.z() = 0.05;
  const double want = (1.05 * 9.81 + g.altitude.kp * 0.1 - g.altitude.kd * 0.05) / (std::cos(0.3) * std::cos(0.2));
  EXPECT_NEAR(CollectiveThrustN(g, 1.05, 9.81, true, m, Reference{}), want, 1e-13);
}

TEST(Pd, TiltCompensationStopsAtSixtyDegrees) {
  const PdGains g;
  Measurement m;
  m.attitude = {1.4, 0.0, 0.0};  // 80°: 1/cos would be 5.8
  EXPECT_DOUBLE_EQ(CollectiveThrustN(g, 1.05, 9.81, true, m, Reference{}), 2.0 * 1.05 * 9.81);
  m.attitude = {3.0, 0.0, 0.0};  // upside down: still positive, still bounded
  EXPECT_DOUBLE_EQ(CollectiveThrustN(g, 1.05, 9.81, true, m, Reference{}), 2.0 * 1.05 * 9.81);
}

}  // namespace
}  // namespace xquad
