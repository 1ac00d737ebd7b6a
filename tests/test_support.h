#pragma once
// Small helpers shared by the tests: scenarios from the repository, a sink that keeps rows, test airframes.

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <initializer_list>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "plant/plant.h"
#include "scenario/scenario.h"
#include "sim/simulation.h"

namespace xquad::test {

/// The repository's root, for shipped scenarios and models.
inline const std::string kSourceDir = XQUAD_SOURCE_DIR;

/// scenarios/paper/<name>.yaml with overrides applied.
inline Scenario PaperScenario(const std::string& name, const std::vector<Override>& sets = {}) {
  return LoadScenario(kSourceDir + "/scenarios/paper/" + name + ".yaml", sets);
}

/// Keeps every logged row: the typed fields in `rows`, every column's value in `values` (row k's columns in
/// values[k]), the column names in `columns`.
class RecordingSink final : public LogSink {
 public:
  void Begin(const std::vector<std::string>& names) override { columns = names; }
  void Write(const LogRow& row) override {
    rows.push_back(row);
    rows.back().values = nullptr;  // valid during Write only
    values.emplace_back(row.values, row.values + row.count);
  }
  /// Column `name` of row k; fails the test when there is no such column.
  double At(size_t k, const std::string& name) const {
    const int c = ColumnIndex(columns, name);
    EXPECT_GE(c, 0) << "no column " << name;
    return c >= 0 ? values[k][static_cast<size_t>(c)] : 0.0;
  }
  std::vector<std::string> columns;
  std::vector<LogRow> rows;
  std::vector<std::vector<double>> values;
};

/// The resolved scenario as JSON: how a test reads the decoded config of a registry section.
inline nlohmann::ordered_json Resolved(const Scenario& s) { return ScenarioToJson(s); }

/// Rotor speeds from a list, w1 first [rad/s].
inline RotorSpeeds Speeds(std::initializer_list<double> w) {
  RotorSpeeds s(static_cast<int>(w.size()), 0.0);
  int i = 0;
  for (double v : w) s[i++] = v;
  return s;
}

/// The applied rotor speeds w1..w4 of a recorded row k.
inline RotorSpeeds RowSpeeds(const RecordingSink& sink, size_t k) {
  return Speeds({sink.At(k, "w1_radps"), sink.At(k, "w2_radps"), sink.At(k, "w3_radps"), sink.At(k, "w4_radps")});
}

/// An airframe with three distinct principal moments, Ixx < Iyy < Izz [kg m²].
inline Airframe AsymmetricAirframe() {
  Airframe a;
  a.inertia_kgm2 = {0.01, 0.02, 0.03};
  return a;
}

/// Rotors stopped, no disturbance: no load at all.
inline PlantInput NoLoads() {
  PlantInput in;
  in.w_radps = RotorSpeeds(4, 0.0);
  return in;
}

/// The fields of each line of a CSV text (no quoting: xquad's CSV files have none).
inline std::vector<std::vector<std::string>> ParseCsv(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  std::stringstream ss(text);
  std::string line;
  while (std::getline(ss, line)) {
    std::vector<std::string> f;
    size_t start = 0;
    for (size_t i = 0; i <= line.size(); ++i) {
      if (i == line.size() || line[i] == ',') {
        f.push_back(line.substr(start, i - start));
        start = i + 1;
      }
    }
    rows.push_back(f);
  }
  return rows;
}

/// A folder of the running test alone, removed afterwards: ctest runs each test in its own process, several
/// at once, so the name carries the test's name and the process id.
class TempDir {
 public:
  TempDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = std::filesystem::temp_directory_path() /
            ("xquad_" + std::string(info->test_suite_name()) + "_" + info->name() + "_" + std::to_string(::getpid()));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDir() { std::filesystem::remove_all(path_); }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  std::filesystem::path operator/(const std::string& name) const { return path_ / name; }
  const std::filesystem::path& path() const { return path_; }
  /// Writes `text` to the file `name` in the folder; returns its path.
  std::string Write(const std::string& name, const std::string& text) const {
    const std::string p = (path_ / name).string();
    std::ofstream(p, std::ios::binary) << text;
    return p;
  }

 private:
  std::filesystem::path path_;
};

}  // namespace xquad::test
