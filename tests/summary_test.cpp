#include "io/summary.h"

#include <gtest/gtest.h>

#include <string>

namespace xquad {
namespace {

RunResult SomeResult() {
  RunResult r;
  r.steps = 1500;
  r.wall_time_s = 0.25;
  r.roll.max_abs_error_rad = 0.5;
  r.roll.rms_error_rad = 0.125;
  r.roll.settling_time_s = 2.0;
  r.roll.settling_to_final_s = 3.5;
  r.roll.steady_state_error_rad = -0.0625;
  return r;
}

TEST(Summary, HasTheSpecKeys) {
  const nlohmann::ordered_json j = SummaryJson(Scenario{}, SomeResult());
  for (const char* key : {"status", "metrics", "steps", "wall_time_s", "version", "scenario"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  for (const char* axis : {"roll", "pitch", "yaw"}) {
    ASSERT_TRUE(j["metrics"].contains(axis)) << axis;
    for (const char* key :
         {"max_abs_error_rad", "rms_error_rad", "settling_time_s", "settling_to_final_s", "steady_state_error_rad"}) {
      EXPECT_TRUE(j["metrics"][axis].contains(key)) << axis << "." << key;
    }
  }
  EXPECT_TRUE(j["version"].is_string());
  EXPECT_FALSE(j["version"].get<std::string>().empty());
  EXPECT_TRUE(j["scenario"].is_object());
}

TEST(Summary, CarriesTheRunsNumbers) {
  Scenario s;
  s.name = "summary_case";
  const nlohmann::ordered_json j = SummaryJson(s, SomeResult());
  // The values are dyadic fractions: exact in binary, so exact equality holds.
  EXPECT_EQ(j["steps"], 1500);
  EXPECT_EQ(j["wall_time_s"], 0.25);
  EXPECT_EQ(j["metrics"]["roll"]["max_abs_error_rad"], 0.5);
  EXPECT_EQ(j["metrics"]["roll"]["rms_error_rad"], 0.125);
  EXPECT_EQ(j["metrics"]["roll"]["settling_time_s"], 2.0);
  EXPECT_EQ(j["metrics"]["roll"]["settling_to_final_s"], 3.5);
  EXPECT_EQ(j["metrics"]["roll"]["steady_state_error_rad"], -0.0625);
  EXPECT_EQ(j["scenario"]["name"], "summary_case");
}

TEST(Summary, EmptyOptionalsAreNull) {
  const nlohmann::ordered_json j = SummaryJson(Scenario{}, SomeResult());
  // pitch was left at its defaults: every optional empty.
  EXPECT_TRUE(j["metrics"]["pitch"]["settling_time_s"].is_null());
  EXPECT_TRUE(j["metrics"]["pitch"]["settling_to_final_s"].is_null());
  EXPECT_TRUE(j["metrics"]["pitch"]["steady_state_error_rad"].is_null());
  EXPECT_FALSE(j["metrics"]["roll"]["settling_time_s"].is_null());
  EXPECT_EQ(j["metrics"]["pitch"].dump(), R"({"max_abs_error_rad":0.0,"rms_error_rad":0.0,"settling_time_s":null,)"
                                          R"("settling_to_final_s":null,"steady_state_error_rad":null,)"
                                          R"("iae_rad_s":0.0,"itae_rad_s2":0.0})");
}

TEST(Summary, StatusNamesAreOkDivergedInterrupted) {
  RunResult r = SomeResult();
  r.status = RunStatus::kOk;
  EXPECT_EQ(SummaryJson(Scenario{}, r)["status"], "ok");
  r.status = RunStatus::kDiverged;
  r.message = "diverged at t = 1 s";
  EXPECT_EQ(SummaryJson(Scenario{}, r)["status"], "diverged");
  r.status = RunStatus::kInterrupted;
  r.message = "interrupted";
  EXPECT_EQ(SummaryJson(Scenario{}, r)["status"], "interrupted");
}

}  // namespace
}  // namespace xquad
