// The 1-cosine discrete gust: its profile point by point against v = (V_m/2)(1 − cos(π x/d_m)), x = U (t − start),
// the time it reaches V_m, and the gust as a `wind` entry logs it.

#include "disturbance/gust.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "config/input_error.h"
#include "test_support.h"

namespace xquad {
namespace {

using ::testing::HasSubstr;

// The formula as MIL-F-8785C writes it, here in the test: 0 before the front, V_m past d_m.
double Formula(double Vm, double dm, double U, double start, double t) {
  const double x = U * (t - start);
  if (x < 0.0) return 0.0;
  if (x > dm) return Vm;
  return Vm / 2.0 * (1.0 - std::cos(M_PI * x / dm));
}

TEST(Gust, ProfileIsTheOneMinusCosineFormula) {
  const double Vm = 3.0, dm = 9.0, U = 3.0, start = 2.0;
  for (int k = 0; k <= 8000; ++k) {
    const double t = k * 1e-3;
    // The same expression evaluated once more: equal to the last bit.
    EXPECT_EQ(OneMinusCosineGust(Vm, dm, U, start, t), Formula(Vm, dm, U, start, t)) << "t = " << t;
  }
  // Half way (x = d_m/2): V_m/2; full at t = start + d_m/U = 5 s, and it stays there.
  EXPECT_NEAR(OneMinusCosineGust(Vm, dm, U, start, 3.5), 1.5, 1e-15);
  EXPECT_EQ(OneMinusCosineGust(Vm, dm, U, start, 5.0), Vm);
  EXPECT_EQ(OneMinusCosineGust(Vm, dm, U, start, 100.0), Vm);
  EXPECT_LT(OneMinusCosineGust(Vm, dm, U, start, 5.0 - 1e-3), Vm);
  EXPECT_EQ(OneMinusCosineGust(Vm, dm, U, start, 2.0), 0.0);
}

std::string GustScenario(const test::TempDir& dir, const std::string& wind) {
  return dir.Write("gust.yaml", R"(name: gust
duration_s: 4
model: )" XQUAD_SOURCE_DIR R"(/models/tamami2014.yaml
controller: {type: pd}
disturbances:
  - )" + wind + "\n");
}

TEST(Gust, WindEntryLogsTheProfileAlongItsDirection) {
  const test::TempDir dir;
  // Still mean air: the gust travels at its own speed U = 4 m/s and is full at 1 + 6/4 = 2.5 s.
  const Scenario s = LoadScenario(GustScenario(dir,
                                               "{type: wind, gust: {amplitude_mps: 2.0, length_m: 6.0, "
                                               "start_s: 1.0, direction: [0, 1, 0], speed_mps: 4.0}}"),
                                  {});
  test::RecordingSink sink;
  Simulate(s, &sink);
  for (size_t k = 0; k < sink.rows.size(); ++k) {
    const double t = sink.rows[k].t_s;
    EXPECT_EQ(sink.At(k, "wind_x_mps"), 0.0);
    EXPECT_EQ(sink.At(k, "wind_y_mps"), Formula(2.0, 6.0, 4.0, 1.0, t)) << "t = " << t;
    EXPECT_EQ(sink.At(k, "wind_z_mps"), 0.0);
  }
  EXPECT_EQ(sink.At(2500, "wind_y_mps"), 2.0);  // t = 2.5 s = start + d_m/U
}

TEST(Gust, TravelsAtTheMeanWindSpeedByDefault) {
  const test::TempDir dir;
  // Mean 3 m/s along +x, gust along it (direction 0): U = 3 m/s.
  const Scenario s = LoadScenario(
      GustScenario(dir, "{type: wind, mean_mps: [3, 0, 0], gust: {amplitude_mps: 1.5, length_m: 3.0, start_s: 0.5}}"),
      {});
  test::RecordingSink sink;
  Simulate(s, &sink);
  for (size_t k = 0; k < sink.rows.size(); k += 10)
    EXPECT_EQ(sink.At(k, "wind_x_mps"), 3.0 + Formula(1.5, 3.0, 3.0, 0.5, sink.rows[k].t_s));
}

TEST(Gust, StillAirWithoutItsOwnSpeedIsAnError) {
  const test::TempDir dir;
  try {
    LoadScenario(GustScenario(dir, "{type: wind, gust: {amplitude_mps: 1.0}}"), {});
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("disturbances.0.gust.speed_mps: the gust travels at the mean wind speed"));
  }
}

}  // namespace
}  // namespace xquad
