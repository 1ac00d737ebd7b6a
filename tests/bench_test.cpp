// `xquad bench` without timing anything: the bare Bullet loop does the plant's work, and the report has the
// documented keys with consistent values. No assertion on speed.

#include "bench/bench.h"

#include <gtest/gtest.h>

#include <cmath>

#include "config/input_error.h"
#include "model/attitude.h"
#include "plant/bullet_bare.h"
#include "plant/bullet_plant.h"
#include "test_support.h"

namespace xquad {
namespace {

constexpr double kDt = 0.001;

// Unequal rotors and an offset disturbance: the body rolls, pitches and yaws while it climbs.
PlantInput ForcedMotion(ForceFrame frame) {
  const Airframe a;
  const double w = HoverSpeedRadps(a);
  PlantInput in;
  in.w_radps = test::Speeds({w + 20.0, w - 10.0, w + 5.0, w - 30.0});
  in.loads.AddForce({Eigen::Vector3d(0.05, 0.0, -0.2), frame, Eigen::Vector3d(0.03, 0.19, 0.0)});
  return in;
}

void ExpectSameMotion(ForceFrame frame) {
  const Airframe a;
  const PlantInput in = ForcedMotion(frame);
  constexpr long long kSteps = 2000;
  BulletPlant plant(a, Translation::kFree);
  for (long long k = 0; k < kSteps; ++k) plant.Step(in, kDt);
  const RigidState want = plant.state();
  const RigidState got = RunBareBulletSteps(a, in, kDt, kSteps);

  // The motion is large (not a rounding-sized test): the body turns by a visible angle.
  ASSERT_GT(want.w_WB_B.norm(), 0.5);
  // Same operations in the same order, so equal to rounding; 1e-12 relative covers a compiler's freedom to
  // contract multiply-adds differently in the two files over 2000 steps, and is far below any real difference.
  EXPECT_LT((got.w_WB_B - want.w_WB_B).norm(), 1e-12 * want.w_WB_B.norm());
  EXPECT_LT(got.q_WB.angularDistance(want.q_WB), 1e-12);
  EXPECT_LT((got.p_WB_W - want.p_WB_W).norm(), 1e-12 * (1.0 + want.p_WB_W.norm()));
  EXPECT_LT((got.v_WB_W - want.v_WB_W).norm(), 1e-12 * (1.0 + want.v_WB_W.norm()));
}

TEST(BareBullet, MatchesBulletPlantUnderTheSameForcedMotion) { ExpectSameMotion(ForceFrame::kWorld); }

TEST(BareBullet, MatchesBulletPlantWithABodyFrameDisturbance) { ExpectSameMotion(ForceFrame::kBody); }

TEST(BareBullet, ZeroStepsLeavesTheBodyAtRest) {
  const RigidState s = RunBareBulletSteps(Airframe{}, ForcedMotion(ForceFrame::kWorld), kDt, 0);
  EXPECT_EQ(s.p_WB_W, Eigen::Vector3d::Zero());
  EXPECT_EQ(s.w_WB_B, Eigen::Vector3d::Zero());
  EXPECT_EQ(s.q_WB.coeffs(), Eigen::Quaterniond::Identity().coeffs());
}

// The smallest measuring there is: one repetition, each benchmark's first iteration suffices.
BenchOptions Tiny() {
  BenchOptions o;
  o.min_time_s = 1e-3;
  o.repetitions = 1;
  return o;
}

TEST(Bench, ReportHasEverySpecKeyAsAPositiveFiniteRate) {
  const nlohmann::ordered_json r = MeasureBench(Tiny());
  for (const char* key : {"bullet_steps_per_s", "rigid_steps_per_s", "paper_steps_per_s", "bullet_logged_steps_per_s",
                          "bare_bullet_steps_per_s", "bullet_vs_bare_ratio", "rigid_plant_only_steps_per_s",
                          "bullet_plant_only_steps_per_s", "rigid_vs_bare_ratio", "rigid_plant_only_vs_bare_ratio",
                          "logging_ns_per_number", "to_chars_ns_per_number", "sweep_case_overhead_s", "render_fps"}) {
    ASSERT_TRUE(r.contains(key)) << key;
    ASSERT_TRUE(r[key].is_number()) << key << ": " << r[key];
    const double v = r[key].get<double>();
    EXPECT_TRUE(std::isfinite(v) && v > 0.0) << key << " = " << v;
  }
  // The ratio is the quotient of the two medians it names; 1e-15 is rounding of one division.
  const double q = r["bullet_steps_per_s"].get<double>() / r["bare_bullet_steps_per_s"].get<double>();
  EXPECT_NEAR(r["bullet_vs_bare_ratio"].get<double>(), q, 1e-15 * q);
  EXPECT_EQ(r["statistic"], "median");
  EXPECT_EQ(r["repetitions"], 1);
  EXPECT_EQ(r["steps_per_run"], 15000);  // 15 s at 1 ms: the paper's run
  EXPECT_GE(r["cpu_count"].get<int>(), 1);
  EXPECT_FALSE(r["xquad_version"].get<std::string>().empty());
  EXPECT_FALSE(r["build_type"].get<std::string>().empty());
}

TEST(Bench, EachRateIsTheMedianOfItsRepetitions) {
  BenchOptions o = Tiny();
  o.repetitions = 3;
  const nlohmann::ordered_json r = MeasureBench(o);
  for (const char* name : {"bullet", "rigid", "paper", "bullet_logged", "bare_bullet", "rigid_plant_only"}) {
    std::vector<double> v = r["benchmarks"][name]["per_s_samples"].get<std::vector<double>>();
    ASSERT_EQ(v.size(), 3u) << name;
    std::sort(v.begin(), v.end());
    EXPECT_EQ(r[std::string(name) + "_steps_per_s"].get<double>(), v[1]) << name;
  }
}

TEST(Bench, RunBenchPrintsTheReportAsJson) {
  BenchOptions o = Tiny();
  o.json = true;
  testing::internal::CaptureStdout();
  const int code = RunBench(o);
  const std::string out = testing::internal::GetCapturedStdout();
  EXPECT_EQ(code, 0);
  const nlohmann::json r = nlohmann::json::parse(out);  // stdout is the JSON object alone
  EXPECT_TRUE(r.contains("bare_bullet_steps_per_s"));
}

TEST(Bench, ACaseRunAloneCountsItsItems) {
  EXPECT_EQ(RunBenchCase("rigid_plant_only", 2), 30000);  // two runs of the sine case's 15000 steps
  EXPECT_EQ(RunBenchCase("sweep_case", 1), 1000);         // the one-step sweep's cases
  EXPECT_EQ(RunBenchCase("sweep_fixed", 1), 1);           // and the same sweep of one case
  EXPECT_EQ(RunBenchCase("bullet", 0), 0);
  EXPECT_THROW(RunBenchCase("no_such_case", 1), InputError);
}

TEST(Bench, RejectsANonPositiveMinTime) {
  BenchOptions o;
  o.min_time_s = 0.0;
  EXPECT_THROW(MeasureBench(o), InputError);
  o.min_time_s = NAN;
  EXPECT_THROW(MeasureBench(o), InputError);
}

TEST(Bench, AStopRequestEndsTheMeasuringAndIsReported) {
  const std::atomic<int> stop{2};  // SIGINT already caught
  const nlohmann::ordered_json r = MeasureBench(Tiny(), &stop);
  EXPECT_EQ(r["interrupted"], true);
  EXPECT_EQ(RunBench(Tiny(), &stop), kBenchInterrupted);  // the command turns it into 130
}

}  // namespace
}  // namespace xquad
