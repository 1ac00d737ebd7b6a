#include "sweep/sweep.h"

// The sweep file: decoding and checking every key of it, with FILE:LINE:COL errors.

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <utility>

#include "config/data_dir.h"
#include "config/input_error.h"
#include "config/suggest.h"
#include "config/yaml_bounds.h"
#include "io/csv.h"

namespace xquad {
namespace {

namespace fs = std::filesystem;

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
      throw InputError(
          fmt::format("error: {}: a sweep file is a map of keys: base (required), set, grid, name, plot", Where(root)));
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
    std::error_code ec;  // a name the file system refuses (too long, say) is an input error too
    if (!fs::is_regular_file(file, ec)) {
      Fail(base, "base",
           fmt::format("no file '{}'{} (a relative path starts at the sweep file's folder)", file.string(),
                       WhyNotThere(ec)));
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
      if (cases > kMaxSweepCases)
        Fail(e.value, "grid." + e.key, fmt::format("more than {} cases in all", kMaxSweepCases));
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
    if ((to - from) / step > static_cast<double>(kMaxSweepCases)) {
      Fail(v, where, fmt::format("more than {} values", kMaxSweepCases));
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
             fmt::format("overlaps {} at {}: {}; give each key once, and no key inside another", keys[i].first,
                         Where(keys[i].second),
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
    const std::vector<std::string> metrics = SweepMetricColumns();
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

Sweep LoadSweep(const std::string& given_path) {
  const std::string path = ResolveDataFile(given_path);  // from the working directory, else the data folder
  return SweepDecoder(path).Decode(LoadBoundedYaml(ReadYamlFile(path), path), path);
}

}  // namespace xquad
