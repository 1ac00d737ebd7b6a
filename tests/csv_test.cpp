#include "io/csv.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <utility>

#include "config/input_error.h"
#include "sim/simulation.h"
#include "test_support.h"

namespace xquad {
namespace {

std::string TempCsv(const std::string& tag) {
  return (std::filesystem::temp_directory_path() /
          ("xquad_csv_test_" + tag + "_" + std::to_string(::getpid()) + ".csv"))
      .string();
}

std::string ReadAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// `n` values of all kinds: signs, magnitudes from 1e-300 to 1e300, integers, 0, -0, inf, nan.
std::vector<double> MixedValues(size_t n) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> mantissa(-1.0, 1.0);
  std::uniform_int_distribution<int> exponent(-300, 300), kind(0, 9);
  std::vector<double> v(n);
  for (double& x : v) {
    switch (kind(rng)) {
      case 0:
        x = std::round(1e4 * mantissa(rng));
        break;
      case 1:
        x = (mantissa(rng) < 0.0 ? -1.0 : 1.0) * (mantissa(rng) < 0.0 ? 0.0 : HUGE_VAL);
        break;
      case 2:
        x = mantissa(rng) < 0.0 ? -NAN : NAN;
        break;
      default:
        x = mantissa(rng) * std::pow(10.0, exponent(rng));
    }
  }
  return v;
}

// The file's bytes written independently: the header, then each row's values in shortest form, ',' between.
std::string ExpectedCsv(const std::vector<std::string>& header, const std::vector<double>& v, size_t columns) {
  std::string out;
  for (size_t j = 0; j < header.size(); ++j) out += (j > 0 ? "," : "") + header[j];
  out += "\n";
  for (size_t i = 0; i < v.size(); i += columns) {
    for (size_t j = 0; j < columns; ++j) out += (j > 0 ? "," : "") + FormatShortest(v[i + j]);
    out += "\n";
  }
  return out;
}

// Forwards rows to a CsvWriter and raises the stop flag after `stop_after` of them, as SIGINT's handler does.
class StopAfter final : public LogSink {
 public:
  StopAfter(LogSink* next, long long stop_after, std::atomic<int>* stop)
      : next_(next), stop_after_(stop_after), stop_(stop) {}
  void Begin(const std::vector<std::string>& columns) override { next_->Begin(columns); }
  void Write(const LogRow& row) override {
    next_->Write(row);
    if (++rows_ == stop_after_) stop_->store(1);
  }

 private:
  LogSink* next_;
  long long stop_after_, rows_ = 0;
  std::atomic<int>* stop_;
};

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

// 3001 rows of 27 values: not a multiple of any block below, and ~1.5 MB of text, several 256 KiB chunks, so rows
// are formatted in several blocks and written in several pieces, some in the middle of a block.
TEST(Csv, BytesAreTheFormattedValuesWhateverTheBlockSize) {
  constexpr size_t kColumns = 27, kRows = 3001;
  const std::vector<double> v = MixedValues(kColumns * kRows);
  std::vector<std::string> header;
  for (size_t j = 0; j < kColumns; ++j) header.push_back("c" + std::to_string(j));
  const std::string want = ExpectedCsv(header, v, kColumns);
  const std::string path = TempCsv("blocks");
  // One value (a row at a time), 7 rows, 1000 values (37 rows and a part), the default, more than all rows.
  for (size_t block : {size_t{1}, 7 * kColumns, size_t{1000}, kCsvBlockValues, 2 * kColumns * kRows}) {
    SCOPED_TRACE(block);
    CsvWriter w(path, block);
    w.Begin(header);
    LogRow row;
    row.count = static_cast<int>(kColumns);
    for (size_t i = 0; i < kRows; ++i) {
      row.values = v.data() + i * kColumns;
      w.Write(row);
    }
    w.Close();
    EXPECT_EQ(ReadAll(path), want);
  }
  std::filesystem::remove(path);
}

TEST(Csv, RowsOfDifferentWidthsKeepTheirOrder) {
  const std::string path = TempCsv("widths");
  {
    CsvWriter w(path, 8);
    w.Begin({"a", "b", "c"});
    const double three[] = {1, 2, 3}, one[] = {4};
    LogRow row;
    for (const auto& [values, count] : {std::pair{three, 3}, {one, 1}, {one, 1}, {three, 3}, {three, 3}, {one, 1}}) {
      row.values = values;
      row.count = count;
      w.Write(row);
    }
    w.Close();
  }
  EXPECT_EQ(ReadAll(path), "a,b,c\n1,2,3\n4\n4\n1,2,3\n1,2,3\n4\n");
  std::filesystem::remove(path);
}

// A full disk stops the writing run at the first write, not at Close: 50000 rows of 12 bytes are 600 kB, more than
// the 256 KiB chunk of text and the block of 8192 values (2731 rows) held back.
TEST(Csv, WriteErrorIsThrownByWriteOnceTheBuffersAreFull) {
  CsvWriter w("/dev/full");
  w.Begin({"t_s", "roll_rad", "saturated"});
  const double values[] = {0.25, -0.5, 1.0};
  LogRow row;
  row.values = values;
  row.count = 3;
  EXPECT_THROW(
      {
        for (int i = 0; i < 50000; ++i) w.Write(row);
      },
      EnvironmentError);
}

// Rows still in the block at Close are written then, and an error writing them is reported, not lost (no header:
// the row is the only thing to write).
TEST(Csv, WriteErrorOfTheLastBlockIsThrownByClose) {
  CsvWriter w("/dev/full");
  const double value = 0.5;
  LogRow row;
  row.values = &value;
  row.count = 1;
  w.Write(row);
  EXPECT_THROW(w.Close(), EnvironmentError);
}

// A run stopped as SIGINT stops it (the flag seen at a step boundary) keeps every row it logged: the first lines
// of the uninterrupted run's file, one per step 0 .. k, byte for byte.
TEST(Csv, InterruptedRunKeepsEveryRowItLogged) {
  const Scenario s = test::PaperScenario("sine", {{"duration_s", "2"}, {"output.log_every", "1"}});
  const std::string full_path = TempCsv("full"), cut_path = TempCsv("cut");
  {
    CsvWriter full(full_path);
    ASSERT_EQ(Simulate(s, &full).status, RunStatus::kOk);
    full.Close();
  }
  std::atomic<int> stop{0};
  CsvWriter cut(cut_path);
  StopAfter sink(&cut, 1234, &stop);  // not a multiple of the block's 303 rows
  const RunResult r = Simulate(s, &sink, &stop);
  cut.Close();
  ASSERT_EQ(r.status, RunStatus::kInterrupted);
  const std::string got = ReadAll(cut_path), full = ReadAll(full_path);
  EXPECT_EQ(std::count(got.begin(), got.end(), '\n'), 1 + 1234);  // the header and rows 0 .. 1233
  EXPECT_EQ(r.steps, 1233);
  EXPECT_EQ(full.compare(0, got.size(), got), 0);
  EXPECT_GT(full.size(), got.size());
  std::filesystem::remove(full_path);
  std::filesystem::remove(cut_path);
}

// A diverged run's file holds every step up to the divergence, the diverged step last. It diverges at step 224:
// blocks of 100 rows leave 25 rows in the last one.
TEST(Csv, DivergedRunKeepsEveryRowUpToTheDivergence) {
  const Scenario s = test::PaperScenario("sine", {{"controller.roll.kd", "-1"}, {"output.log_every", "1"}});
  const std::string path = TempCsv("diverged");
  CsvWriter w(path, 100 * LogColumns(s).size());
  const RunResult r = Simulate(s, &w);
  w.Close();
  ASSERT_EQ(r.status, RunStatus::kDiverged);
  EXPECT_GT(r.steps, 100);  // more than one block
  const std::string got = ReadAll(path);
  EXPECT_EQ(std::count(got.begin(), got.end(), '\n'), 1 + r.steps + 1);  // the header and rows 0 .. steps
  const size_t last = got.rfind('\n', got.size() - 2) + 1;
  EXPECT_EQ(std::strtod(got.c_str() + last, nullptr), static_cast<double>(r.steps) * s.physics.dt_s);  // t_s
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace xquad
