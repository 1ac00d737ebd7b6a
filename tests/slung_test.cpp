// The slung load: a sphere on a rod as a second Bullet body on a point-to-point constraint, checked against the
// physical pendulum, and the checks that keep it to the plant and translation that can run it.

#include "disturbance/slung.h"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "model/attitude.h"
#include "plant/bullet_plant.h"
#include "test_support.h"

namespace xquad {
namespace {

constexpr double kDt = 0.001;  // [s]

// The rod's angle from the downward vertical in the world y-z plane (the swing is about world x) [rad].
double SwingAngle(const ExtraBodyState& b) {
  const Eigen::Vector3d rod = b.p_WS_W - b.p_WA_W;
  return std::atan2(rod.y(), -rod.z());
}

// A pinned airframe (a static body: test only) with a sphere hung from its centre, released at angle0_rad.
struct Pendulum {
  Pendulum(const SlungConfig& c) : plant(Airframe{}, Translation::kFree) {
    plant.Reset(RigidState{});
    plant.Pin();
    index = plant.AddBody(SlungBody(c));
  }
  BulletPlant plant;
  int index = -1;
};

SlungConfig Config(double angle0_rad) {
  SlungConfig c;
  c.mass_kg = 0.1;
  c.radius_m = 0.05;
  c.rod_m = 0.5;
  c.initial_angle_rad = angle0_rad;
  return c;
}

TEST(Slung, PeriodIsThePhysicalPendulums) {
  const SlungConfig c = Config(0.05);
  Pendulum p(c);
  ASSERT_GE(p.index, 0);
  // Upward zero crossings of the swing angle, interpolated within the step.
  std::vector<double> crossings;
  double previous = SwingAngle(p.plant.body_state(p.index));
  for (int k = 1; k <= 10000; ++k) {
    p.plant.Step(test::NoLoads(), kDt);
    const double angle = SwingAngle(p.plant.body_state(p.index));
    if (previous < 0.0 && angle >= 0.0) crossings.push_back(kDt * (k - 1 + previous / (previous - angle)));
    previous = angle;
  }
  ASSERT_GE(crossings.size(), 5u);
  const double measured = (crossings.back() - crossings.front()) / static_cast<double>(crossings.size() - 1);
  // A solid sphere on a rod: I about the pivot m(ℓ² + 0.4 r²), restoring torque m g ℓ θ. The amplitude's own
  // correction (1 + θ0²/16) is 1.6e-4, and the pivot stays fixed, so 0.5 % is the engine's and the constraint's.
  const double l = c.rod_m, r = c.radius_m, g = Airframe{}.gravity_mps2;
  const double want = 2.0 * M_PI * std::sqrt((l * l + 0.4 * r * r) / (g * l));
  RecordProperty("period_measured_s", fmt::format("{:.7g}", measured));
  RecordProperty("period_closed_form_s", fmt::format("{:.7g}", want));
  EXPECT_NEAR(measured, want, 0.005 * want) << "measured " << measured << " s, closed form " << want << " s";
  // The pinned airframe did not move.
  EXPECT_EQ(p.plant.state().p_WB_W, Eigen::Vector3d::Zero());
}

TEST(Slung, TensionAtRestIsTheWeight) {
  const SlungConfig c = Config(0.0);
  Pendulum p(c);
  for (int k = 0; k < 100; ++k) p.plant.Step(test::NoLoads(), kDt);
  const ExtraBodyState b = p.plant.body_state(p.index);
  // Hanging still, the rod carries m g; the constraint solver converges to it within its iterations: 1e-6 relative.
  const double weight_N = c.mass_kg * Airframe{}.gravity_mps2;
  const Eigen::Vector3d u = (b.p_WS_W - b.p_WA_W).normalized();
  RecordProperty("tension_N", fmt::format("{:.9g}", b.f_A_W.dot(u)));
  EXPECT_NEAR(b.f_A_W.dot(u), weight_N, 1e-6 * weight_N);
  EXPECT_NEAR((b.p_WS_W - b.p_WA_W).norm(), c.rod_m, 1e-9);  // the joint holds: drift below a nanometre
}

// A tilted rod, sphere r = 2 cm as shipped: the joint's effective mass is 1/m along the rod and
// 1/m + ℓ²/(0.4 m r²) across it (ratio 1 + ℓ²/(0.4 r²) = 1563), the case an iterative solver converges slowest on.
TEST(Slung, TensionAlongTheSwingIsThePendulums) {
  SlungConfig c = Config(0.3);
  c.radius_m = 0.02;
  Pendulum p(c);
  const double m = c.mass_kg, l = c.rod_m, r = c.radius_m, g = Airframe{}.gravity_mps2;
  const double theta0 = c.initial_angle_rad;
  // Released at rest: no centripetal term, so the rod carries the weight's radial part. The first step's impulse
  // is exactly that (no drift yet) once the joint's rows are solved together; what remains is the force projected on
  // the rod as it turns within the step (θ̈ dt² = 6e-6 rad against a cross force of 2e-5 N) and rounding: 1e-6.
  p.plant.Step(test::NoLoads(), kDt);
  auto tension = [&](const ExtraBodyState& b) { return b.f_A_W.dot((b.p_WS_W - b.p_WA_W).normalized()); };
  const double first = tension(p.plant.body_state(p.index)), first_want = m * g * std::cos(theta0);
  RecordProperty("first_step_tension_N", fmt::format("{:.12g} (closed form {:.12g})", first, first_want));
  EXPECT_NEAR(first, first_want, 1e-6 * first_want);
  // Along the swing, T = m g cosθ + m ℓ θ̇², θ̇² from energy: θ̇² = 2 g ℓ (cosθ − cosθ0) / (ℓ² + 0.4 r²). The force
  // is the step's mean and θ the step's end: a half step's lag of the weight term, m g sinθ0 θ̇max dt/2, and of
  // the centripetal; semi-implicit Euler's energy oscillates by ω dt of the centripetal peak 2 m g (1 − cosθ0).
  // Twice their sum: 1.3e-3 N (with 10 solver iterations the error is 0.79 N, with 200 0.03 N).
  const double rate_max = std::sqrt(2.0 * g * l * (1.0 - std::cos(theta0)) / (l * l + 0.4 * r * r));
  const double omega = std::sqrt(g * l / (l * l + 0.4 * r * r));
  const double centripetal_max = 2.0 * m * g * (1.0 - std::cos(theta0)) * l * l / (l * l + 0.4 * r * r);
  const double bound = 2.0 * (m * g * std::sin(theta0) * rate_max * kDt / 2.0 + centripetal_max * rate_max * kDt / 2.0 +
                              centripetal_max * omega * kDt);
  double worst = 0.0;
  for (int k = 2; k <= 2200; ++k) {
    p.plant.Step(test::NoLoads(), kDt);
    const ExtraBodyState b = p.plant.body_state(p.index);
    const double theta = SwingAngle(b);
    const double rate2 = 2.0 * g * l * (std::cos(theta) - std::cos(theta0)) / (l * l + 0.4 * r * r);
    const double want = m * g * std::cos(theta) + m * l * std::max(rate2, 0.0);
    worst = std::max(worst, std::abs(tension(b) - want));
  }
  RecordProperty("swing_tension_worst_error_N",
                 fmt::format("{:.3g} (bound {:.3g}, m g = {:.6g})", worst, bound, m * g));
  EXPECT_LT(worst, bound);
}

TEST(Slung, LogsAngleAndTension) {
  test::RecordingSink sink;
  const Scenario s = LoadScenario(test::kSourceDir + "/scenarios/payload/slung.yaml", {{"duration_s", "0.5", "test"}});
  ASSERT_EQ(Simulate(s, &sink).status, RunStatus::kOk);
  EXPECT_NEAR(sink.At(0, "slung_angle_rad"), 0.3, 1e-12);  // as released, to rounding of the placement
  EXPECT_EQ(sink.At(0, "slung_tension_N"), 0.0);           // no step yet
  EXPECT_GT(sink.At(100, "slung_tension_N"), 0.0);         // a rod in tension
}

TEST(Slung, LogsWhereTheSphereIsFromTheAirframe) {
  test::RecordingSink sink;
  const Scenario s = LoadScenario(test::kSourceDir + "/scenarios/payload/slung.yaml", {{"duration_s", "2", "test"}});
  ASSERT_EQ(Simulate(s, &sink).status, RunStatus::kOk);
  const SlungConfig c = Config(0.3);  // the shipped scenario's rod and release angle, for the closed form below
  const Eigen::Vector3d p_BA_B(0.0, 0.0, -0.05);  // the scenario's attach_m
  const auto p_BS_W = [&](size_t k) {
    return Eigen::Vector3d(sink.At(k, "slung_dx_m"), sink.At(k, "slung_dy_m"), sink.At(k, "slung_dz_m"));
  };
  // At release the airframe is level: the joint is attach_m below B, the sphere ℓ from it swung by θ0 about x.
  const double l = c.rod_m, theta0 = c.initial_angle_rad;
  const Eigen::Vector3d want0 = p_BA_B + Eigen::Vector3d(0.0, l * std::sin(theta0), -l * std::cos(theta0));
  EXPECT_LT((p_BS_W(0) - want0).norm(), 1e-12) << p_BS_W(0).transpose();  // the placement's rounding
  // Along the swing: the sphere stays ℓ from the joint at B + R_WB·attach_m (the rod is rigid; the joint drifts by
  // micrometres, 2.0e-6 m at worst over these 2 s: 1e-5 m catches a sphere placed from another point, attach_m being
  // 5e-2 m), and the rod's direction is the logged angle's: 1e-7, as the logged
  // acos is ill-conditioned at the vertical the swing crosses (an error of √(2·eps) ≈ 2e-8 rad there).
  double worst_length = 0.0, worst_angle = 0.0;
  for (size_t k = 0; k < sink.rows.size(); ++k) {
    const Eigen::Matrix3d R_WB = QuaternionFromEuler(sink.rows[k].attitude).toRotationMatrix();
    const Eigen::Vector3d rod_W = p_BS_W(k) - R_WB * p_BA_B;
    worst_length = std::max(worst_length, std::abs(rod_W.norm() - l));
    const double angle = std::atan2(rod_W.head<2>().norm(), -rod_W.z());
    worst_angle = std::max(worst_angle, std::abs(angle - sink.At(k, "slung_angle_rad")));
  }
  RecordProperty("rod_length_worst_error_m", fmt::format("{:.3g}", worst_length));
  RecordProperty("angle_worst_error_rad", fmt::format("{:.3g}", worst_angle));
  EXPECT_LT(worst_length, 1e-5);
  EXPECT_LT(worst_angle, 1e-7);
}

TEST(Slung, NeedsTheBulletPlantAndFreeTranslation) {
  const std::string path = test::kSourceDir + "/scenarios/payload/slung.yaml";
  for (const char* plant : {"rigid", "paper"}) {
    const std::string e = test::LoadError(path, {{"physics.plant", plant, "--plant"}});
    EXPECT_NE(e.find("error: --plant: physics.plant: disturbances.0 (slung) joins a second body"), std::string::npos)
        << e;
  }
  const std::string e = test::LoadError(path, {{"physics.translation", "locked"}});
  EXPECT_NE(e.find("physics.translation: disturbances.0 (slung) needs physics.translation: free"), std::string::npos)
      << e;
  EXPECT_NE(e.find("split the joint's impulse"), std::string::npos) << e;
}

TEST(Slung, BadKeysNameTheKey) {
  const std::string path = test::kSourceDir + "/scenarios/payload/slung.yaml";
  for (const char* key : {"mass_kg", "radius_m", "rod_m"}) {
    const std::string e = test::LoadError(path, {{std::string("disturbances.0.") + key, "0"}});
    EXPECT_NE(e.find(std::string("disturbances.0.") + key + ": must be > 0"), std::string::npos) << e;
  }
  EXPECT_NE(test::LoadError(path, {{"disturbances.0.radius_m", "0.6"}}).find("radius_m: must be less than rod_m"),
            std::string::npos);
  EXPECT_NE(test::LoadError(path, {{"disturbances.0.initial_angle_rad", "4"}}).find("initial_angle_rad: must lie in"),
            std::string::npos);
  EXPECT_NE(test::LoadError(path, {{"disturbances.0.rod_len", "1"}}).find("disturbances.0.rod_len: unknown key"),
            std::string::npos);
}

}  // namespace
}  // namespace xquad
