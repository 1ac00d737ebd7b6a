#include "sweep/sweep.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <stdexcept>

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include "io/csv.h"
#include "io/gnuplot.h"
#include "io/output_dir.h"
#include "scenario/input_error.h"
#include "sim/parallel_for.h"

namespace xquad {
namespace {

namespace fs = std::filesystem;

const char* const kAxes[] = {"roll", "pitch", "yaw"};
const char* const kAxisMetrics[] = {"max_abs_error_rad", "rms_error_rad", "settling_time_s", "settling_to_final_s",
                                    "steady_state_error_rad"};

std::vector<std::string> MetricColumns() {
  std::vector<std::string> c;
  for (const char* a : kAxes) {
    for (const char* m : kAxisMetrics) c.push_back(fmt::format("{}_{}", a, m));
  }
  for (const char* m : {"rotor_rms_deviation_radps", "saturated_steps", "tau_est_rms_error_x_Nm",
                        "tau_est_rms_error_y_Nm", "steps"}) {
    c.emplace_back(m);
  }
  return c;
}

class SweepDecoder {
 public:
  explicit SweepDecoder(std::string file) : file_(std::move(file)) {}

  [[noreturn]] void Fail(const YAML::Node& n, const std::string& path, const std::string& what) const {
    const YAML::Mark m = n.Mark();
    throw InputError(fmt::format("error: {}:{}:{}: {}: {}", file_, m.line + 1, m.column + 1, path, what));
  }

  // A YAML value as the text `--set` would take: scalars as written, lists and maps in flow style.
  static std::string Text(const YAML::Node& n) {
    if (n.IsScalar()) return n.Scalar();
    YAML::Emitter e;
    e.SetSeqFormat(YAML::Flow);
    e.SetMapFormat(YAML::Flow);
    e << n;
    return e.c_str();
  }

  double Number(const YAML::Node& n, const std::string& path) const {
    if (!n || !n.IsScalar()) Fail(n, path, "expected a number");
    try {
      const double v = n.as<double>();
      if (std::isfinite(v)) return v;
    } catch (const YAML::Exception&) {
    }
    Fail(n, path, fmt::format("expected a finite number, got '{}'", n.Scalar()));
  }

  void CheckKeys(const YAML::Node& n, const std::string& path, const std::vector<std::string>& known) const {
    for (const auto& kv : n) {
      const std::string key = kv.first.as<std::string>();
      if (std::find(known.begin(), known.end(), key) == known.end()) {
        Fail(kv.first, path.empty() ? key : path + "." + key,
             fmt::format("unknown key (known here: {})", fmt::join(known, ", ")));
      }
    }
  }

 private:
  std::string file_;
};

bool IsGridKey(const Sweep& s, const std::string& key) {
  return std::any_of(s.grid.begin(), s.grid.end(), [&](const GridAxis& g) { return g.key_path == key; });
}

std::string CsvField(const std::string& v) {
  if (v.find_first_of(",\"\n") == std::string::npos) return v;
  std::string q = "\"";
  for (char c : v) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

std::string Num(const std::optional<double>& v) { return v ? FormatShortest(*v) : std::string(); }

void WriteText(const std::string& path, const std::string& text) {
  std::ofstream f(path, std::ios::binary);
  f << text;
  if (!f.flush()) throw std::runtime_error("cannot write " + path);
}

// sweep_plot.csv (one block per series value, gnuplot `index`) and sweep_plot.gp.
void WritePlot(const Sweep& s, const std::vector<std::string>& rows, const std::string& dir, bool draw) {
  const std::vector<std::string> columns = ResultsColumns(s);
  auto col = [&](const std::string& name) {
    return static_cast<size_t>(std::find(columns.begin(), columns.end(), name) - columns.begin());
  };
  const size_t x_col = col(s.plot.x);
  const size_t series_col = s.plot.series.empty() ? columns.size() : col(s.plot.series);
  // Split rows back into fields (our own rows: a field has a comma only when quoted, which grid
  // values used for x or series are not, being numbers or names).
  std::vector<std::vector<std::string>> table;
  for (const std::string& r : rows) {
    std::vector<std::string> f;
    size_t start = 0;
    for (size_t i = 0; i <= r.size(); ++i) {
      if (i == r.size() || r[i] == ',') { f.push_back(r.substr(start, i - start)); start = i + 1; }
    }
    table.push_back(f);
  }
  std::vector<std::string> series;
  for (const auto& f : table) {
    const std::string v = series_col < columns.size() ? f[series_col] : std::string("all");
    if (std::find(series.begin(), series.end(), v) == series.end()) series.push_back(v);
  }
  std::string data = fmt::format("# {},{}\n", s.plot.x, fmt::join(s.plot.y, ","));
  for (size_t k = 0; k < series.size(); ++k) {
    data += fmt::format("{}# {} = {}\n", k == 0 ? "" : "\n\n", s.plot.series.empty() ? "all" : s.plot.series,
                        series[k]);
    for (const auto& f : table) {
      if (series_col < columns.size() && f[series_col] != series[k]) continue;
      data += f[x_col];
      for (const std::string& y : s.plot.y) data += "," + (f[col(y)].empty() ? std::string("NaN") : f[col(y)]);
      data += "\n";
    }
  }
  WriteText((fs::path(dir) / "sweep_plot.csv").string(), data);

  std::string gp = fmt::format(
      "# Made by `xquad sweep`. Restyle: edit this file, then run `gnuplot sweep_plot.gp` in this folder.\n"
      "set terminal pngcairo size 960,{} noenhanced font 'Sans,11'\nset output 'sweep_plot.png'\n"
      "set datafile separator ','\nset grid\nset key top left\n"
      "set multiplot layout {},1 title {}\nset xlabel {}\n",
      300 * s.plot.y.size() + 60, s.plot.y.size(), GnuplotQuote(fmt::format("sweep {}", s.name)),
      GnuplotQuote(s.plot.x));
  for (size_t j = 0; j < s.plot.y.size(); ++j) {
    gp += fmt::format("set ylabel {}\nplot ", GnuplotQuote(s.plot.y[j]));
    for (size_t k = 0; k < series.size(); ++k) {
      gp += fmt::format("{}'sweep_plot.csv' index {} using 1:{} with linespoints pt 7 ps 0.6 title {}",
                        k == 0 ? "" : ", \\\n     ", k, j + 2, GnuplotQuote(series[k]));
    }
    gp += "\n";
  }
  gp += "unset multiplot\n";
  WriteText((fs::path(dir) / "sweep_plot.gp").string(), gp);
  if (draw) RunGnuplot(dir, "sweep_plot.gp");
}

}  // namespace

std::vector<std::string> RangeValues(double from, double to, double step) {
  std::vector<std::string> out;
  for (long long i = 0;; ++i) {
    const double v = from + static_cast<double>(i) * step;
    if (v > to + 1e-9 * step) break;
    const double rounded = std::strtod(fmt::format("{:.12g}", v).c_str(), nullptr);
    out.push_back(FormatShortest(rounded == 0.0 ? 0.0 : rounded));  // no "-0"
  }
  return out;
}

Sweep LoadSweep(const std::string& path) {
  const SweepDecoder d(path);
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw InputError(fmt::format("error: {}: cannot read the sweep file", path));
  } catch (const YAML::Exception& e) {
    throw InputError(fmt::format("error: {}:{}:{}: {}", path, e.mark.line + 1, e.mark.column + 1, e.msg));
  }
  if (!root.IsMap()) d.Fail(root, "", "a sweep file is a map with base, set, grid (and name, plot)");
  d.CheckKeys(root, "", {"name", "base", "set", "grid", "plot"});

  Sweep s;
  s.name = root["name"] ? root["name"].as<std::string>() : fs::path(path).stem().string();
  if (s.name.empty() || s.name.find('/') != std::string::npos) d.Fail(root["name"], "name", "must be a folder name");
  const YAML::Node base = root["base"];
  if (!base || !base.IsScalar()) d.Fail(root, "base", "required: the base scenario file");
  const fs::path base_path = fs::path(path).parent_path() / base.Scalar();
  if (!fs::is_regular_file(base_path)) d.Fail(base, "base", fmt::format("no file '{}'", base_path.string()));
  s.base_path = base_path.lexically_normal().string();

  if (const YAML::Node set = root["set"]; set && !set.IsNull()) {
    if (!set.IsMap()) d.Fail(set, "set", "expected a map of key.path: value");
    for (const auto& kv : set) s.set.push_back({kv.first.as<std::string>(), SweepDecoder::Text(kv.second)});
  }

  const YAML::Node grid = root["grid"];
  if (grid && !grid.IsNull()) {
    if (!grid.IsMap()) d.Fail(grid, "grid", "expected a map of key.path: list or {from, to, step}");
    for (const auto& kv : grid) {
      GridAxis axis{kv.first.as<std::string>(), {}};
      const std::string where = "grid." + axis.key_path;
      const YAML::Node& v = kv.second;
      if (v.IsSequence()) {
        for (const auto& e : v) axis.values.push_back(SweepDecoder::Text(e));
      } else if (v.IsMap()) {
        d.CheckKeys(v, where, {"from", "to", "step"});
        const double from = d.Number(v["from"], where + ".from");
        const double to = d.Number(v["to"], where + ".to");
        const double step = d.Number(v["step"], where + ".step");
        if (!(step > 0.0)) d.Fail(v["step"], where + ".step", "must be > 0");
        if (to < from) d.Fail(v["to"], where + ".to", "must be >= from");
        if ((to - from) / step > 1e6) d.Fail(v, where, "more than a million values");
        axis.values = RangeValues(from, to, step);
      } else {
        d.Fail(v, where, "expected a list of values or {from, to, step}");
      }
      if (axis.values.empty()) d.Fail(v, where, "no values");
      if (IsGridKey(s, axis.key_path)) d.Fail(kv.first, where, "listed twice");
      s.grid.push_back(axis);
    }
  }

  if (const YAML::Node plot = root["plot"]; plot && !plot.IsNull()) {
    if (!plot.IsMap()) d.Fail(plot, "plot", "expected {x, series, y}");
    d.CheckKeys(plot, "plot", {"x", "series", "y"});
    if (!plot["x"] || !IsGridKey(s, plot["x"].as<std::string>())) d.Fail(plot, "plot.x", "must name a grid key");
    s.plot.x = plot["x"].as<std::string>();
    for (const GridAxis& g : s.grid) {
      if (g.key_path != s.plot.x) continue;
      for (const std::string& v : g.values) {
        char* end = nullptr;
        std::strtod(v.c_str(), &end);
        if (v.empty() || *end != '\0') d.Fail(plot["x"], "plot.x", fmt::format("grid values must be numbers ('{}')", v));
      }
    }
    if (plot["series"]) {
      s.plot.series = plot["series"].as<std::string>();
      if (!IsGridKey(s, s.plot.series)) d.Fail(plot["series"], "plot.series", "must name a grid key");
    }
    const YAML::Node y = plot["y"];
    if (!y || !y.IsSequence() || y.size() == 0) d.Fail(plot, "plot.y", "expected a list of metric columns");
    const std::vector<std::string> metrics = MetricColumns();
    for (const auto& e : y) {
      const std::string m = e.as<std::string>();
      if (std::find(metrics.begin(), metrics.end(), m) == metrics.end()) {
        d.Fail(e, "plot.y", fmt::format("unknown metric '{}' (known: {})", m, fmt::join(metrics, ", ")));
      }
      s.plot.y.push_back(m);
    }
  }
  return s;
}

long long CaseCount(const Sweep& s) {
  long long n = 1;
  for (const GridAxis& g : s.grid) n *= static_cast<long long>(g.values.size());
  return n;
}

std::vector<std::string> CaseValues(const Sweep& s, long long index) {
  std::vector<std::string> v(s.grid.size());
  // The last key varies fastest: peel indices off from the end.
  for (size_t j = s.grid.size(); j-- > 0;) {
    const long long n = static_cast<long long>(s.grid[j].values.size());
    v[j] = s.grid[j].values[static_cast<size_t>(index % n)];
    index /= n;
  }
  return v;
}

std::vector<Override> CaseOverrides(const Sweep& s, long long index) {
  std::vector<Override> o = s.set;
  const std::vector<std::string> values = CaseValues(s, index);
  for (size_t j = 0; j < s.grid.size(); ++j) o.push_back({s.grid[j].key_path, values[j]});
  return o;
}

std::vector<std::string> ResultsColumns(const Sweep& s) {
  std::vector<std::string> c = {"case"};
  for (const GridAxis& g : s.grid) c.push_back(g.key_path);
  c.emplace_back("status");
  for (const std::string& m : MetricColumns()) c.push_back(m);
  return c;
}

std::string ResultsRow(const Sweep& s, long long index, const RunResult& r) {
  std::string row = std::to_string(index);
  for (const std::string& v : CaseValues(s, index)) row += "," + CsvField(v);
  row += fmt::format(",{}", RunStatusName(r.status));
  for (const AxisMetrics* m : {&r.roll, &r.pitch, &r.yaw}) {
    row += fmt::format(",{},{},{},{},{}", FormatShortest(m->max_abs_error_rad), FormatShortest(m->rms_error_rad),
                       Num(m->settling_time_s), Num(m->settling_to_final_s), Num(m->steady_state_error_rad));
  }
  row += fmt::format(",{},{},{},{},{}", FormatShortest(r.rotor_rms_deviation_radps), r.saturated_steps,
                     Num(r.tau_est_rms_error_x_Nm), Num(r.tau_est_rms_error_y_Nm), r.steps);
  return row;
}

SweepSummary RunSweep(const Sweep& sweep, const SweepOptions& opt, const std::atomic<int>* stop) {
  const long long n = CaseCount(sweep);
  if (n > 1000000) throw InputError(fmt::format("error: sweep {}: {} cases, more than a million", sweep.name, n));
  std::vector<Scenario> scenarios;
  scenarios.reserve(static_cast<size_t>(n));
  for (long long i = 0; i < n; ++i) {
    try {
      scenarios.push_back(LoadScenario(sweep.base_path, CaseOverrides(sweep, i)));
    } catch (const InputError& e) {
      throw InputError(fmt::format("{} (sweep case {})", e.what(), i));
    }
  }

  std::vector<RunResult> results(static_cast<size_t>(n));
  std::mutex progress_mutex;
  long long done = 0;
  ParallelFor(static_cast<int>(n), opt.jobs, [&](int i) {
    results[i] = Simulate(scenarios[i], nullptr, stop);
    if (opt.progress) {
      const std::lock_guard<std::mutex> lock(progress_mutex);
      ++done;
      if (done != n && done % std::max<long long>(1, n / 20) != 0) return;  // about 20 updates
      std::fprintf(stderr, "\rsweep %s: %lld/%lld cases done%s", sweep.name.c_str(), done, n, done == n ? "\n" : "");
      std::fflush(stderr);
    }
  });

  SweepSummary summary;
  summary.cases = n;
  summary.out_dir = opt.out_dir.empty() ? (fs::path("results") / sweep.name).string() : opt.out_dir;
  for (const RunResult& r : results) {
    if (r.status == RunStatus::kDiverged) ++summary.diverged;
    if (r.status == RunStatus::kInterrupted) summary.interrupted = true;
  }
  if (summary.interrupted) return summary;

  std::vector<std::string> rows;
  rows.reserve(results.size());
  for (long long i = 0; i < n; ++i) rows.push_back(ResultsRow(sweep, i, results[static_cast<size_t>(i)]));
  std::string csv = fmt::format("{}\n", fmt::join(ResultsColumns(sweep), ","));
  for (const std::string& r : rows) csv += r + "\n";

  OutputDir out(summary.out_dir);
  WriteText(out.Staged("results.csv"), csv);
  if (!sweep.plot.x.empty()) WritePlot(sweep, rows, fs::path(out.Staged("results.csv")).parent_path().string(), opt.figures);
  out.Commit();
  return summary;
}

}  // namespace xquad
