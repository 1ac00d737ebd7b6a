#include "io/csv.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "sim/simulation.h"

namespace xquad {
namespace {

TEST(Csv, NumbersAreShortestRoundTrip) {
  EXPECT_EQ(FormatShortest(0.1), "0.1");
  EXPECT_EQ(FormatShortest(0.001 * 3), "0.003");
  EXPECT_EQ(FormatShortest(-0.3658), "-0.3658");
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-1e3, 1e3);
  for (int i = 0; i < 1000; ++i) {
    const double v = u(rng);
    EXPECT_EQ(std::strtod(FormatShortest(v).c_str(), nullptr), v);  // exact: the round-trip guarantee
  }
}

TEST(Csv, HeaderCarriesTheContractColumns) {
  const std::vector<std::string> c = LogColumns(LoadScenario("", {}));
  const char* required[] = {"t_s", "roll_rad", "pitch_rad", "yaw_rad",  "p_radps",  "q_radps",  "r_radps", "x_m",
                            "y_m", "z_m",      "w1_radps",  "w2_radps", "w3_radps", "w4_radps", "dist_N"};
  for (const char* name : required) EXPECT_NE(std::find(c.begin(), c.end(), name), c.end()) << name;
}

TEST(Csv, WritesOneLinePerRowWithEveryColumn) {
  const std::string path =
      (std::filesystem::temp_directory_path() / ("xquad_csv_test_" + std::to_string(::getpid()) + ".csv")).string();
  {
    CsvWriter w(path);
    w.Begin({"t_s", "roll_rad", "saturated"});
    const double values[] = {0.25, -0.5, 1.0};
    LogRow row;
    row.values = values;
    row.count = 3;
    w.Write(row);
    w.Write(row);
    w.Close();
  }
  std::ifstream in(path);
  std::string header, line;
  std::getline(in, header);
  int lines = 0;
  while (std::getline(in, line)) {
    ++lines;
    EXPECT_EQ(std::count(line.begin(), line.end(), ','), std::count(header.begin(), header.end(), ','));
    EXPECT_EQ(line, "0.25,-0.5,1");
  }
  EXPECT_EQ(lines, 2);
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace xquad
