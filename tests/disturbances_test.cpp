// Disturbances as a list of typed load sources: the shorthand, addressing entries, the torque type, channels.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>

#include "config/input_error.h"
#include "disturbance/load_source.h"
#include "test_support.h"

namespace xquad {
namespace {

using test::PaperScenario;
using test::RecordingSink;
using ::testing::HasSubstr;

std::string ErrorOf(const std::string& path, const std::vector<Override>& sets) { return test::LoadError(path, sets); }

// A scenario file under the test's temp folder.
std::string WriteScenario(const std::string& name, const std::string& text) {
  const std::string path =
      (std::filesystem::temp_directory_path() / ("xquad_dist_" + std::to_string(::getpid()) + "_" + name + ".yaml"))
          .string();
  std::ofstream(path) << text;
  return path;
}

const char* const kListSine = R"(name: list_sine
model: )" XQUAD_SOURCE_DIR R"(/models/tamami2014.yaml
controller: {type: pd}
disturbances:
  - {type: point_force, waveform: sine, amplitude_N: 0.2, frequency_Hz: 0.4, offset_m: [0.0, 0.190], frame: world}
)";

TEST(Disturbances, ShorthandAndOneEntryListGiveTheSameRun) {
  RecordingSink a, b;
  Simulate(PaperScenario("sine"), &a);
  Simulate(LoadScenario(WriteScenario("list", kListSine), {}), &b);
  ASSERT_EQ(a.columns, b.columns);
  ASSERT_EQ(a.values, b.values);  // every column of every step, bit for bit
}

TEST(Disturbances, BothFormsAtOnceAreAnError) {
  EXPECT_THAT(ErrorOf(test::kSourceDir + "/scenarios/paper/sine.yaml", {{"disturbances", "[{type: torque}]"}}),
              HasSubstr("not both"));
}

TEST(Disturbances, EntriesAreAddressedByIndex) {
  const std::string path = WriteScenario("two", std::string(kListSine) + "  - {type: torque, amplitude_Nm: 0.01}\n");
  const Scenario s = LoadScenario(path, {{"disturbances.1.amplitude_Nm", "0.02"}});
  EXPECT_EQ(test::Resolved(s)["disturbances"][1]["amplitude_Nm"], 0.02);
  EXPECT_EQ(test::Resolved(s)["disturbances"][0]["amplitude_N"], 0.2);
  EXPECT_THAT(ErrorOf(path, {{"disturbances.2.amplitude_Nm", "0.02"}}), HasSubstr("index 2 is past the end"));
  EXPECT_THAT(ErrorOf(path, {{"disturbances.1.amplitude_N", "0.02"}}),
              HasSubstr("disturbances.1.amplitude_N: unknown key (did you mean 'amplitude_Nm'?)"));
  EXPECT_THAT(ErrorOf(path, {{"disturbances.0.type", "gust"}}), HasSubstr("unknown disturbance type 'gust'"));
}

TEST(Disturbances, EachEntryLogsItsOwnColumns) {
  const std::string path = WriteScenario(
      "cols", std::string(kListSine) + "  - {type: point_force, waveform: constant}\n  - {type: torque}\n");
  const std::vector<std::string> c = LogColumns(LoadScenario(path, {}));
  EXPECT_NE(ColumnIndex(c, "dist_N"), -1);
  EXPECT_NE(ColumnIndex(c, "dist1_N"), -1);  // the second point force, numbered by its index
  EXPECT_NE(ColumnIndex(c, "dist_torque_Nm"), -1);
  EXPECT_EQ(ColumnIndex(c, "dist_N") + 1, ColumnIndex(c, "dist1_N"));  // in list order
}

TEST(Disturbances, SeedsDifferPerEntryAndDependOnlyOnSeedAndIndex) {
  EXPECT_NE(DisturbanceSeed(7, 0), DisturbanceSeed(7, 1));
  EXPECT_NE(DisturbanceSeed(7, 0), DisturbanceSeed(8, 0));
  EXPECT_EQ(DisturbanceSeed(7, 1), DisturbanceSeed(7, 1));
}

// Two half loads at the same point act as one whole: the plants sum r × F over the list. Equal to rounding:
// the sum 0.1 + 0.1 is exact, but the torques are added after the cross products (1e-15 relative).
TEST(Disturbances, TwoHalfForcesAtOnePointActAsOne) {
  const std::string path = WriteScenario("halves", R"(name: halves
model: )" XQUAD_SOURCE_DIR R"(/models/tamami2014.yaml
duration_s: 5
disturbances:
  - {type: point_force, waveform: sine, amplitude_N: 0.1}
  - {type: point_force, waveform: sine, amplitude_N: 0.1}
)");
  const RunResult two = Simulate(LoadScenario(path, {}), nullptr);
  const RunResult one = Simulate(PaperScenario("sine", {{"duration_s", "5"}}), nullptr);
  EXPECT_NEAR(two.roll.max_abs_error_rad, one.roll.max_abs_error_rad, 1e-12);
  EXPECT_NEAR(two.roll.rms_error_rad, one.roll.rms_error_rad, 1e-12);
}

// A constant body-x torque τ under PD, roll only: the loop settles where kp·φ = τ, so e = -τ/kp exactly (the
// fixed point of any consistent integrator). By 15 s the transient, rate ζω_n = kd/(2 Ixx) = 1.5 /s, is down by
// e^-21; 1e-9 rad is far above that and above rounding.
TEST(TorqueDisturbance, ConstantTorqueSettlesAtTheClosedFormEquilibrium) {
  const std::string path = WriteScenario("torque", R"(name: torque
model: )" XQUAD_SOURCE_DIR R"(/models/tamami2014.yaml
controller: {type: pd}
disturbances:
  - {type: torque, waveform: constant, amplitude_Nm: 0.01, axis: [1, 0, 0], frame: body}
)");
  for (const char* plant : {"bullet", "rigid"}) {
    const RunResult r = Simulate(LoadScenario(path, {{"physics.plant", plant}}), nullptr);
    ASSERT_EQ(r.status, RunStatus::kOk);
    EXPECT_NEAR(*r.roll.steady_state_error_rad, -0.01 / 0.097, 1e-9) << plant;
    EXPECT_LT(r.pitch.max_abs_error_rad, 1e-12) << plant;
  }
}

TEST(TorqueDisturbance, AxisMustBeAUnitVector) {
  const std::string path = WriteScenario("axis", std::string(kListSine) + "  - {type: torque, axis: [1, 1, 0]}\n");
  EXPECT_THAT(ErrorOf(path, {}), HasSubstr("disturbances.1.axis: must be a unit vector"));
}

TEST(Disturbances, DistNIsAColumnEvenWithoutAPointForce) {
  const std::string path = WriteScenario("nopf", std::string(R"(name: nopf
disturbances:
  - {type: torque, waveform: constant, amplitude_Nm: 0.01}
)"));
  RecordingSink sink;
  Simulate(LoadScenario(path, {{"duration_s", "0.01"}}), &sink);
  EXPECT_EQ(sink.At(5, "dist_N"), 0.0);
  EXPECT_EQ(sink.At(5, "dist_torque_Nm"), 0.01);
}

}  // namespace
}  // namespace xquad
