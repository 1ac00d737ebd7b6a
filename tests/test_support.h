#pragma once
// Small helpers shared by the tests: scenarios from the repository, a sink that keeps rows, test airframes.

#include <gtest/gtest.h>
#include <unistd.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <complex>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <sstream>
#include <string>
#include <vector>

#include "config/input_error.h"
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

/// The message of the InputError that loading `path` (empty: the embedded default) with `sets` throws, or
/// "no error".
inline std::string LoadError(const std::string& path, const std::vector<Override>& sets = {}) {
  try {
    LoadScenario(path, sets);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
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

/// Whether two doubles are the same bits (so +0 and -0 differ, and a NaN equals itself).
inline bool SameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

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

/// A damped oscillation y ≈ A e^{−σ t} cos(ω_d t + φ): its decay rate σ [1/s] and damped frequency ω_d [rad/s].
struct DampedMode {
  double sigma_per_s = 0.0;
  double omega_d_radps = 0.0;
};

/// The dominant mode of samples y(t) over [t_from, t_to]: ω_d from the mean spacing of the zero crossings
/// (linear interpolation between samples), σ from the ratio of the first and last extrema of |y| between them.
inline DampedMode MeasureDampedMode(const std::vector<double>& t, const std::vector<double>& y, double t_from,
                                    double t_to) {
  std::vector<double> crossings;
  std::vector<std::pair<double, double>> extrema;  // (t, |y|)
  for (size_t k = 1; k + 1 < y.size(); ++k) {
    if (t[k] < t_from || t[k + 1] > t_to) continue;
    if ((y[k] < 0.0) != (y[k + 1] < 0.0)) crossings.push_back(t[k] + (t[k + 1] - t[k]) * y[k] / (y[k] - y[k + 1]));
    if (std::abs(y[k]) >= std::abs(y[k - 1]) && std::abs(y[k]) > std::abs(y[k + 1])) {
      extrema.emplace_back(t[k], std::abs(y[k]));
    }
  }
  DampedMode m;
  EXPECT_GE(crossings.size(), 3u) << "too few zero crossings to measure a frequency";
  EXPECT_GE(extrema.size(), 2u) << "too few extrema to measure a decay";
  if (crossings.size() < 2 || extrema.size() < 2) return m;
  m.omega_d_radps = M_PI * static_cast<double>(crossings.size() - 1) / (crossings.back() - crossings.front());
  m.sigma_per_s =
      std::log(extrema.front().second / extrema.back().second) / (extrema.back().first - extrema.front().first);
  return m;
}

/// The roots of the polynomial c[0] + c[1] s + ... + c[n] s^n, from its companion matrix.
inline std::vector<std::complex<double>> PolynomialRoots(const std::vector<double>& c) {
  const int n = static_cast<int>(c.size()) - 1;
  Eigen::MatrixXd companion = Eigen::MatrixXd::Zero(n, n);
  for (int i = 1; i < n; ++i) companion(i, i - 1) = 1.0;
  for (int i = 0; i < n; ++i) companion(i, n - 1) = -c[static_cast<size_t>(i)] / c[static_cast<size_t>(n)];
  Eigen::EigenSolver<Eigen::MatrixXd> es(companion);
  std::vector<std::complex<double>> r;
  for (int i = 0; i < n; ++i) r.push_back(es.eigenvalues()[i]);
  return r;
}

/// The product of two polynomials given by ascending coefficients.
inline std::vector<double> PolyMul(const std::vector<double>& a, const std::vector<double>& b) {
  std::vector<double> r(a.size() + b.size() - 1, 0.0);
  for (size_t i = 0; i < a.size(); ++i)
    for (size_t j = 0; j < b.size(); ++j) r[i + j] += a[i] * b[j];
  return r;
}

/// The sum of two polynomials given by ascending coefficients.
inline std::vector<double> PolyAdd(std::vector<double> a, const std::vector<double>& b) {
  if (a.size() < b.size()) a.resize(b.size(), 0.0);
  for (size_t i = 0; i < b.size(); ++i) a[i] += b[i];
  return a;
}

/// The root with a positive imaginary part closest to the origin: the dominant oscillatory pole.
inline std::complex<double> DominantComplexRoot(const std::vector<std::complex<double>>& roots) {
  std::complex<double> best(0.0, 0.0);
  for (const auto& r : roots) {
    if (r.imag() > 1e-9 && (best == std::complex<double>(0.0, 0.0) || std::abs(r) < std::abs(best))) best = r;
  }
  return best;
}

}  // namespace xquad::test
