#include "sweep/sweep.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <utility>

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include "io/csv.h"
#include "io/gnuplot.h"
#include "io/output_dir.h"
#include "io/progress.h"
#include "io/text_file.h"
#include "scenario/input_error.h"
#include "scenario/suggest.h"
#include "sim/parallel_for.h"

namespace xquad {
namespace {

namespace fs = std::filesystem;

constexpr long long kMaxCases = 1000000;  // a bound on a typo ({step: 1e-9}), far above any useful sweep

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

// One entry of a YAML map: its key (checked to be a plain name) and the nodes, for their marks.
struct Entry {
  std::string key;
  YAML::Node key_node, value;
};

const YAML::Node* Lookup(const std::vector<Entry>& entries, const std::string& key) {
  for (const Entry& e : entries) {
    if (e.key == key) return &e.value;
  }
  return nullptr;
}

// A YAML value as the text `--set` would take: scalars as written, lists and maps in flow style.
std::string Text(const YAML::Node& n) {
  if (n.IsScalar()) return n.Scalar();
  YAML::Emitter e;
  e.SetSeqFormat(YAML::Flow);
  e.SetMapFormat(YAML::Flow);
  e << n;
  return e.c_str();
}

// True when `a` equals `b` or is a dotted prefix of it ("a.b" of "a.b.c", not of "a.bc").
bool Covers(const std::string& a, const std::string& b) {
  return b.compare(0, a.size(), a) == 0 && (b.size() == a.size() || b[a.size()] == '.');
}

// Decodes a sweep file's nodes; every error names FILE:LINE:COL and the key path.
class SweepDecoder {
 public:
  explicit SweepDecoder(std::string file) : file_(std::move(file)) {}

  // Where `n` starts in the file: FILE:LINE:COL (yaml-cpp counts from 0), or FILE when yaml-cpp has no mark.
  std::string Where(const YAML::Node& n) const {
    const YAML::Mark m = n.Mark();
    return m.is_null() ? file_ : fmt::format("{}:{}:{}", file_, m.line + 1, m.column + 1);
  }

  [[noreturn]] void Fail(const YAML::Node& at, const std::string& path, const std::string& what) const {
    throw InputError(fmt::format("error: {}: {}: {}", Where(at), path, what));
  }

  // The entries of map `n` at `path`: keys plain names, none twice, and each in `known` unless it is empty.
  std::vector<Entry> Entries(const YAML::Node& n, const std::string& path,
                             const std::vector<std::string>& known) const {
    std::vector<Entry> out;
    for (const auto& kv : n) {
      const std::string shown = Text(kv.first);
      const std::string sub = path.empty() ? shown : path + "." + shown;
      if (!kv.first.IsScalar() || kv.first.Scalar().empty()) {
        Fail(kv.first, sub, "a key must be a plain name, not a list, map or empty");
      }
      const std::string key = kv.first.Scalar();
      if (!known.empty() && std::find(known.begin(), known.end(), key) == known.end()) {
        Fail(kv.first, sub, UnknownKeyMessage(key, known));
      }
      // yaml-cpp keeps both entries of a repeated key and a lookup finds the first: a silent pick.
      if (Lookup(out, key) != nullptr) Fail(kv.first, sub, "the key is given twice");
      out.push_back({key, kv.first, kv.second});
    }
    return out;
  }

  std::string Scalar(const YAML::Node& n, const std::string& path, const std::string& expected) const {
    if (!n.IsScalar()) Fail(n, path, "expected " + expected);
    return n.Scalar();
  }

  double Number(const YAML::Node& n, const std::string& path) const {
    const std::string text = Scalar(n, path, "a number");
    try {
      const double v = n.as<double>();
      if (std::isfinite(v)) return v;
    } catch (const YAML::Exception&) {
    }
    Fail(n, path, fmt::format("expected a finite number, got '{}'", text));
  }

  // The value of a required key of map `parent` (errors point at the map when the key is missing).
  const YAML::Node& Required(const YAML::Node& parent, const std::vector<Entry>& entries, const std::string& key,
                             const std::string& path, const std::string& what) const {
    const YAML::Node* v = Lookup(entries, key);
    if (v == nullptr) Fail(parent, path, "required: " + what);
    return *v;
  }

  Sweep Decode(const YAML::Node& root, const std::string& path) const {
    if (!root.IsMap()) {
      throw InputError(fmt::format("error: {}: a sweep file is a map of keys: base (required), set, grid, name, plot",
                                   Where(root)));
    }
    const std::vector<Entry> top = Entries(root, "", {"name", "base", "set", "grid", "plot"});
    Sweep s;
    s.name = DecodeName(top, path);
    s.base_path = DecodeBase(root, top, path);
    if (const YAML::Node* set = Lookup(top, "set"); set && !set->IsNull()) s.set = DecodeSet(*set);
    if (const YAML::Node* grid = Lookup(top, "grid"); grid && !grid->IsNull()) s.grid = DecodeGrid(*grid);
    CheckNoOverlap(top);
    if (const YAML::Node* plot = Lookup(top, "plot"); plot && !plot->IsNull()) s.plot = DecodePlot(*plot, s);
    return s;
  }

 private:
  std::string DecodeName(const std::vector<Entry>& top, const std::string& path) const {
    const YAML::Node* n = Lookup(top, "name");
    if (n == nullptr) return fs::path(path).stem().string();
    const std::string name = Scalar(*n, "name", "a folder name (the default result folder is results/<name>)");
    if (name.empty() || name == "." || name == ".." || name.find('/') != std::string::npos) {
      Fail(*n, "name", fmt::format("'{}' is not a folder name (no '/', not empty, '.' or '..')", name));
    }
    return name;
  }

  std::string DecodeBase(const YAML::Node& root, const std::vector<Entry>& top, const std::string& path) const {
    const YAML::Node& base = Required(root, top, "base", "base", "the base scenario file");
    const fs::path file = fs::path(path).parent_path() / Scalar(base, "base", "the path of a scenario file");
    if (!fs::is_regular_file(file)) {
      Fail(base, "base",
           fmt::format("no file '{}' (a relative path starts at the sweep file's folder)", file.string()));
    }
    return file.lexically_normal().string();
  }

  std::vector<Override> DecodeSet(const YAML::Node& set) const {
    if (!set.IsMap()) Fail(set, "set", "expected a map of key.path: value");
    std::vector<Override> out;
    for (const Entry& e : Entries(set, "set", {})) out.push_back({e.key, Text(e.value), Where(e.key_node)});
    return out;
  }

  std::vector<GridAxis> DecodeGrid(const YAML::Node& grid) const {
    if (!grid.IsMap()) Fail(grid, "grid", "expected a map of key.path: list or {from, to, step}");
    std::vector<GridAxis> out;
    long long cases = 1;
    for (const Entry& e : Entries(grid, "grid", {})) {
      out.push_back(DecodeAxis(e));
      cases *= static_cast<long long>(out.back().values.size());  // each axis has at most 1e6 + 1 values
      if (cases > kMaxCases) Fail(e.value, "grid." + e.key, fmt::format("more than {} cases in all", kMaxCases));
    }
    return out;
  }

  GridAxis DecodeAxis(const Entry& e) const {
    const std::string where = "grid." + e.key;
    GridAxis axis{e.key, {}, {}};
    if (e.value.IsSequence()) {
      for (const auto& v : e.value) {
        axis.values.push_back(Text(v));
        axis.sources.push_back(Where(v));
      }
    } else if (e.value.IsMap()) {
      axis.values = DecodeRange(e.value, where);
      axis.sources.assign(axis.values.size(), Where(e.value));
    } else {
      Fail(e.value, where, "expected a list of values or {from, to, step}");
    }
    if (axis.values.empty()) Fail(e.value, where, "no values");
    return axis;
  }

  std::vector<std::string> DecodeRange(const YAML::Node& v, const std::string& where) const {
    const std::vector<Entry> r = Entries(v, where, {"from", "to", "step"});
    const double from = Number(Required(v, r, "from", where + ".from", "the first value"), where + ".from");
    const double to = Number(Required(v, r, "to", where + ".to", "the last value"), where + ".to");
    const YAML::Node& step_node = Required(v, r, "step", where + ".step", "the step between values");
    const double step = Number(step_node, where + ".step");
    if (!(step > 0.0)) Fail(step_node, where + ".step", "must be > 0");
    if (to < from) Fail(*Lookup(r, "to"), where + ".to", fmt::format("must be >= from ({})", FormatShortest(from)));
    if ((to - from) / step > static_cast<double>(kMaxCases)) {
      Fail(v, where, fmt::format("more than {} values", kMaxCases));
    }
    return RangeValues(from, to, step);
  }

  // No key of set or grid may equal or be a dotted prefix of another: the later one would overwrite part of
  // the earlier, and results.csv would label cases with values they did not run. `model` before `model.X` is
  // fine: LoadScenario applies `model` first, whatever the order.
  void CheckNoOverlap(const std::vector<Entry>& top) const {
    std::vector<std::pair<std::string, YAML::Node>> keys;  // "set.K" / "grid.K", the key's node
    for (const char* section : {"set", "grid"}) {
      const YAML::Node* n = Lookup(top, section);
      if (n == nullptr || !n->IsMap()) continue;
      for (const auto& kv : *n) keys.emplace_back(fmt::format("{}.{}", section, kv.first.Scalar()), kv.first);
    }
    for (size_t j = 0; j < keys.size(); ++j) {
      const std::string b = keys[j].second.Scalar();
      for (size_t i = 0; i < j; ++i) {
        const std::string a = keys[i].second.Scalar();
        const std::string& shorter = a.size() <= b.size() ? a : b;
        if (!(Covers(a, b) || Covers(b, a)) || (shorter == "model" && a != b)) continue;
        Fail(keys[j].second, keys[j].first,
             fmt::format("overlaps {} at {}: {}; give each key once, and no key inside another",
                         keys[i].first, Where(keys[i].second),
                         a == b ? "the same key twice" : "one key holds the other, so one would overwrite the other"));
      }
    }
  }

  SweepPlot DecodePlot(const YAML::Node& plot, const Sweep& s) const {
    if (!plot.IsMap()) Fail(plot, "plot", "expected a map {x, series, y}");
    const std::vector<Entry> e = Entries(plot, "plot", {"x", "series", "y"});
    SweepPlot out;
    const YAML::Node& x = Required(plot, e, "x", "plot.x", "the grid key on the x axis");
    out.x = GridKey(x, "plot.x", s);
    for (const GridAxis& g : s.grid) {
      if (g.key_path != out.x) continue;
      for (const std::string& v : g.values) {
        char* end = nullptr;
        std::strtod(v.c_str(), &end);
        if (v.empty() || *end != '\0') Fail(x, "plot.x", fmt::format("the grid values must be numbers, not '{}'", v));
      }
    }
    if (const YAML::Node* series = Lookup(e, "series")) out.series = GridKey(*series, "plot.series", s);
    const YAML::Node& y = Required(plot, e, "y", "plot.y", "a list of results.csv metric columns");
    if (!y.IsSequence() || y.size() == 0) Fail(y, "plot.y", "expected a list of results.csv metric columns");
    const std::vector<std::string> metrics = MetricColumns();
    for (const auto& m : y) {
      const std::string name = Scalar(m, "plot.y", "a metric column name");
      if (std::find(metrics.begin(), metrics.end(), name) == metrics.end()) {
        Fail(m, "plot.y", fmt::format("unknown metric '{}' (known: {})", name, fmt::join(metrics, ", ")));
      }
      out.y.push_back(name);
    }
    return out;
  }

  std::string GridKey(const YAML::Node& n, const std::string& path, const Sweep& s) const {
    std::vector<std::string> keys;
    for (const GridAxis& g : s.grid) keys.push_back(g.key_path);
    const std::string key = Scalar(n, path, "a grid key");
    if (std::find(keys.begin(), keys.end(), key) == keys.end()) {
      Fail(n, path, fmt::format("'{}' is not a grid key (grid keys: {})", key, fmt::join(keys, ", ")));
    }
    return key;
  }

  std::string file_;
};

std::string CsvField(const std::string& v) {
  if (v.find_first_of(",\"\n") == std::string::npos) return v;
  std::string q = "\"";
  for (char c : v) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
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
  WriteTextFile((fs::path(dir) / "sweep_plot.csv").string(), data);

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
  WriteTextFile((fs::path(dir) / "sweep_plot.gp").string(), gp);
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
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw InputError(fmt::format("error: {}: cannot read the sweep file", path));
  } catch (const YAML::Exception& e) {
    throw InputError(fmt::format("error: {}:{}:{}: {}", path, e.mark.line + 1, e.mark.column + 1, e.msg));
  }
  return SweepDecoder(path).Decode(root, path);
}

long long CaseCount(const Sweep& s) {
  long long n = 1;
  for (const GridAxis& g : s.grid) n *= static_cast<long long>(g.values.size());
  return n;
}

namespace {

// The index into each axis's values of case `index`. The last key varies fastest: peel indices off from the end.
std::vector<size_t> CaseIndices(const Sweep& s, long long index) {
  std::vector<size_t> k(s.grid.size());
  for (size_t j = s.grid.size(); j-- > 0;) {
    const long long n = static_cast<long long>(s.grid[j].values.size());
    k[j] = static_cast<size_t>(index % n);
    index /= n;
  }
  return k;
}

}  // namespace

std::vector<std::string> CaseValues(const Sweep& s, long long index) {
  const std::vector<size_t> k = CaseIndices(s, index);
  std::vector<std::string> v(s.grid.size());
  for (size_t j = 0; j < s.grid.size(); ++j) v[j] = s.grid[j].values[k[j]];
  return v;
}

std::vector<Override> CaseOverrides(const Sweep& s, long long index) {
  std::vector<Override> o = s.set;
  const std::vector<size_t> k = CaseIndices(s, index);
  for (size_t j = 0; j < s.grid.size(); ++j) {
    const GridAxis& g = s.grid[j];
    // The value's own place in the file, so that an error about it points there.
    o.push_back({g.key_path, g.values[k[j]], k[j] < g.sources.size() ? g.sources[k[j]] : std::string("sweep grid")});
  }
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
                       ShortestOrEmpty(m->settling_time_s), ShortestOrEmpty(m->settling_to_final_s),
                       ShortestOrEmpty(m->steady_state_error_rad));
  }
  row += fmt::format(",{},{},{},{},{}", FormatShortest(r.rotor_rms_deviation_radps), r.saturated_steps,
                     ShortestOrEmpty(r.tau_est_rms_error_x_Nm), ShortestOrEmpty(r.tau_est_rms_error_y_Nm), r.steps);
  return row;
}

SweepSummary RunSweep(const Sweep& sweep, const SweepOptions& opt, const std::atomic<int>* stop) {
  const long long n = CaseCount(sweep);
  if (n > kMaxCases) throw InputError(fmt::format("error: sweep {}: {} cases, more than {}", sweep.name, n, kMaxCases));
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
  Progress progress(fmt::format("sweep {}", sweep.name), n, "cases", opt.progress);
  ParallelFor(static_cast<int>(n), opt.jobs, [&](int i) {
    results[i] = Simulate(scenarios[i], nullptr, stop);
    progress.Done();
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
  WriteTextFile(out.Staged("results.csv"), csv);
  if (!sweep.plot.x.empty()) {
    WritePlot(sweep, rows, fs::path(out.Staged("results.csv")).parent_path().string(), opt.figures);
  }
  out.Commit();
  return summary;
}

}  // namespace xquad
