#include "scenario/scenario.h"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <limits>
#include <type_traits>

#include "scenario/input_error.h"
#include "scenario/suggest.h"
#include "scenario/yaml_tree.h"

namespace xquad {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

constexpr const char* kDefaultScenario =
    R"(# Embedded default: the paper's sine case under PDAFC, Csens 0.18, paper form (SPEC §8).
name: default
duration_s: 15
model: tamami2014.yaml
physics: {plant: bullet, dt_s: 0.001, translation: locked}
controller: {type: pd_afc, afc: {form: paper, csens: 0.18}}
disturbance: {waveform: sine, amplitude_N: 0.2, frequency_Hz: 0.4, offset_m: [0.0, 0.190]}
)";

// ---- Decoding: one visitor per struct (its Fields), leaf decoders below. ----

class Decoder {
 public:
  explicit Decoder(const YamlTree& tree) : tree_(tree) {}

  [[noreturn]] void Fail(const std::string& path, const std::string& what) const {
    throw InputError(fmt::format("error: {}: {}: {}", tree_.Where(path), path, what));
  }
  std::string Where(const std::string& path) const { return tree_.Where(path); }
  [[noreturn]] void FailAt(const YAML::Node& n, const std::string& path, const std::string& what) const {
    throw InputError(fmt::format("error: {}: {}: {}", tree_.WhereAt(path, n.Mark()), path, what));
  }

  void Decode(const YAML::Node& n, const std::string& path, double& out) const {
    if (!n.IsScalar()) Fail(path, "expected a number");
    try {
      out = n.as<double>();
    } catch (const YAML::Exception&) {
      Fail(path, fmt::format("expected a number, got '{}'", n.Scalar()));
    }
    if (!std::isfinite(out)) Fail(path, "expected a finite number");
  }

  void Decode(const YAML::Node& n, const std::string& path, int& out) const {
    long long v = DecodeInteger(n, path);
    if (v < std::numeric_limits<int>::min() || v > std::numeric_limits<int>::max()) Fail(path, "out of range");
    out = static_cast<int>(v);
  }

  void Decode(const YAML::Node& n, const std::string& path, std::uint64_t& out) const {
    long long v = DecodeInteger(n, path);
    if (v < 0) Fail(path, "expected a non-negative integer");
    out = static_cast<std::uint64_t>(v);
  }

  void Decode(const YAML::Node& n, const std::string& path, std::string& out) const {
    if (!n.IsScalar()) Fail(path, "expected a string");
    out = n.Scalar();
  }

  template <size_t N>
  void Decode(const YAML::Node& n, const std::string& path, std::array<double, N>& out) const {
    if (!n.IsSequence() || n.size() != N) Fail(path, fmt::format("expected a list of {} numbers", N));
    for (size_t i = 0; i < N; ++i) Decode(n[i], fmt::format("{}[{}]", path, i), out[i]);
  }

  template <class E, std::enable_if_t<std::is_enum_v<E>, int> = 0>
  void Decode(const YAML::Node& n, const std::string& path, E& out) const {
    std::vector<std::string> allowed;
    for (const auto& [value, name] : EnumNames(E{})) {
      if (n.IsScalar() && n.Scalar() == name) {
        out = value;
        return;
      }
      allowed.emplace_back(name);
    }
    Fail(path, fmt::format("expected one of {}{}", fmt::join(allowed, ", "),
                           n.IsScalar() ? fmt::format(", got '{}'", n.Scalar()) : std::string()));
  }

  template <class S, std::enable_if_t<std::is_class_v<S>, int> = 0>
  void Decode(const YAML::Node& n, const std::string& path, S& out) const {
    if (n.IsNull()) return;  // an empty section keeps its defaults
    if (!n.IsMap()) Fail(path, "expected a map of keys");
    std::vector<std::string> known;
    S::Fields(out, [&](const char* key, auto&) { known.emplace_back(key); });
    std::vector<std::string> seen;
    for (const auto& kv : n) {
      if (!kv.first.IsScalar()) FailAt(kv.first, path, "a key must be a plain name, not a list or map");
      const std::string key = kv.first.Scalar();
      const std::string sub = path.empty() ? key : path + "." + key;
      if (std::find(known.begin(), known.end(), key) == known.end()) Fail(sub, UnknownKeyMessage(key, known));
      // yaml-cpp keeps the first of two equal keys; a silent pick is worse than an error.
      if (std::find(seen.begin(), seen.end(), key) != seen.end()) FailAt(kv.first, sub, "the key is given twice");
      seen.push_back(key);
    }
    S::Fields(out, [&](const char* key, auto& field) {
      const YAML::Node& cn = n;
      const YAML::Node child = cn[key];
      if (child) Decode(child, path.empty() ? key : path + "." + key, field);
    });
  }

 private:
  long long DecodeInteger(const YAML::Node& n, const std::string& path) const {
    if (!n.IsScalar()) Fail(path, "expected an integer");
    try {
      return n.as<long long>();
    } catch (const YAML::Exception&) {
      Fail(path, fmt::format("expected an integer, got '{}'", n.Scalar()));
    }
  }

  const YamlTree& tree_;
};

// ---- Encoding: the same visitors, to JSON. ----

Json Encode(double v) { return v; }
Json Encode(int v) { return v; }
Json Encode(std::uint64_t v) { return v; }
Json Encode(const std::string& v) { return v; }
template <size_t N>
Json Encode(const std::array<double, N>& v) {
  return Json(v);
}
template <class E, std::enable_if_t<std::is_enum_v<E>, int> = 0>
Json Encode(E v) {
  for (const auto& [value, name] : EnumNames(E{}))
    if (value == v) return name;
  return nullptr;
}
template <class S, std::enable_if_t<std::is_class_v<S>, int> = 0>
Json Encode(const S& s) {
  Json j = Json::object();
  S::Fields(s, [&](const char* key, const auto& field) { j[key] = Encode(field); });
  return j;
}

// ---- Loading. ----

// A relative model name is looked up in `base_dir` (the scenario's folder, or the working directory for
// --set), then in the project's models/.
std::string ResolveModelPath(const std::string& name, const std::string& base_dir) {
  const fs::path p(name);
  if (p.is_absolute()) return p.string();
  if (!base_dir.empty() && fs::exists(fs::path(base_dir) / p)) return (fs::path(base_dir) / p).string();
  return (fs::path(XQUAD_MODELS_DIR) / p).string();
}

// A scalar `model` is a file name: replace it by that file's tree (errors there name that file).
// Returns the file's path, or "" when the model is inline.
std::string ExpandModel(YamlTree* tree) {
  const YAML::Node m = tree->Find("model");
  if (!m || !m.IsScalar()) return "";
  const std::string where = tree->Where("model");
  const std::string file = tree->FileOf("model");
  std::string base_dir;  // the embedded default looks in models/ only
  if (tree->FromOverride("model")) {
    base_dir = ".";
  } else if (!file.empty()) {
    base_dir = fs::path(file).parent_path().string();
    if (base_dir.empty()) base_dir = ".";
  }
  const std::string path = ResolveModelPath(m.Scalar(), base_dir);
  if (!fs::is_regular_file(path)) {
    throw InputError(fmt::format("error: {}: model: no model file '{}' (looked beside the scenario and in {})", where,
                                 m.Scalar(), XQUAD_MODELS_DIR));
  }
  tree->Graft("model", YamlTree::LoadFile(path));
  return path;
}

void Validate(const Scenario& s, const Decoder& d) {
  auto positive = [&](double v, const std::string& path) {
    if (!(v > 0.0)) d.Fail(path, fmt::format("must be > 0 (got {})", v));
  };
  auto non_negative = [&](double v, const std::string& path) {
    if (!(v >= 0.0)) d.Fail(path, fmt::format("must be >= 0 (got {})", v));
  };
  const bool plain_name =
      !s.name.empty() && s.name != "." && s.name != ".." && std::all_of(s.name.begin(), s.name.end(), [](char c) {
        return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.';
      });
  if (!plain_name)
    d.Fail("name", fmt::format("must be a folder name of letters, digits, '_', '-' and '.' (got '{}')", s.name));
  positive(s.duration_s, "duration_s");
  positive(s.physics.dt_s, "physics.dt_s");
  if (s.physics.dt_s > s.duration_s) d.Fail("physics.dt_s", "must not exceed duration_s");
  const double steps = s.duration_s / s.physics.dt_s;
  if (std::abs(steps - std::round(steps)) > 1e-6) {  // absolute, in steps: 1e-6 allows only rounding
    d.Fail("duration_s", fmt::format("must be a whole number of physics steps: duration_s / physics.dt_s = {} "
                                     "(physics.dt_s = {} from {})",
                                     steps, s.physics.dt_s, d.Where("physics.dt_s")));
  }
  // The metrics keep every step's error (24 bytes a step): 1e8 steps is 2.4 GB, a day of flight at 1 ms.
  if (steps > 1e8)
    d.Fail("duration_s", fmt::format("{} physics steps; at most 1e8 (raise dt_s or shorten the run)", steps));
  positive(s.model.mass_kg, "model.mass_kg");
  positive(s.model.arm_m, "model.arm_m");
  positive(s.model.kt_Ns2, "model.kt_Ns2");
  positive(s.model.kd_Nms2, "model.kd_Nms2");
  for (int i = 0; i < 3; ++i) positive(s.model.inertia_kgm2[i], fmt::format("model.inertia_kgm2[{}]", i));
  non_negative(s.model.gravity_mps2, "model.gravity_mps2");
  non_negative(s.model.w_max_radps, "model.w_max_radps");
  non_negative(s.model.tau_motor_s, "model.tau_motor_s");
  non_negative(s.controller.rate_Hz, "controller.rate_Hz");
  if (s.controller.rate_Hz > 0.0) {
    const double period_steps = 1.0 / (s.controller.rate_Hz * s.physics.dt_s);
    if (period_steps < 1.0 - 1e-9 || std::abs(period_steps - std::round(period_steps)) > 1e-6) {
      d.Fail("controller.rate_Hz", fmt::format("must be the physics rate 1/dt_s = {} Hz divided by a whole number "
                                               "(got {} steps per update)",
                                               1.0 / s.physics.dt_s, period_steps));
    }
  }
  const AfcConfig& afc = s.controller.afc;
  if (!(afc.csens >= 0.0 && afc.csens <= 1.0)) {
    d.Fail("controller.afc.csens", fmt::format("must lie in [0, 1] (got {})", afc.csens));
  }
  if (!(afc.gain >= 0.0 && afc.gain <= 1.0)) {
    d.Fail("controller.afc.gain", fmt::format("must lie in [0, 1] (got {})", afc.gain));
  }
  positive(afc.inertia_scale, "controller.afc.inertia_scale");
  non_negative(afc.filter_hz, "controller.afc.filter_hz");
  non_negative(s.disturbance.frequency_Hz, "disturbance.frequency_Hz");
  non_negative(s.disturbance.length_s, "disturbance.length_s");
  non_negative(s.sensors.gyro_noise_radps, "sensors.gyro_noise_radps");
  if (std::abs(s.initial.pitch_rad) >= M_PI / 2) d.Fail("initial.pitch_rad", "must lie in (-pi/2, pi/2)");
  if (s.output.log_every < 1) d.Fail("output.log_every", fmt::format("must be >= 1 (got {})", s.output.log_every));
  positive(s.metrics.band_rad, "metrics.band_rad");
}

}  // namespace

Override ParseOverride(const std::string& text) {
  const size_t eq = text.find('=');
  if (eq == std::string::npos || eq == 0) {
    throw InputError(fmt::format("error: --set: '{}': expected key.path=value", text));
  }
  return {text.substr(0, eq), text.substr(eq + 1)};
}

const char* DefaultScenarioYaml() { return kDefaultScenario; }

Scenario LoadScenario(const std::string& path, const std::vector<Override>& overrides) {
  YamlTree tree = path.empty() ? YamlTree::Parse(kDefaultScenario, "<embedded default>") : YamlTree::LoadFile(path);
  // A --set of `model` itself picks the file first; --set model.X then overrides that file's values.
  for (const Override& o : overrides) {
    if (o.key_path == "model") tree.Set(o.key_path, o.yaml_value, o.source);
  }
  const std::string model_file = ExpandModel(&tree);
  for (const Override& o : overrides) {
    if (o.key_path != "model") tree.Set(o.key_path, o.yaml_value, o.source);
  }

  Scenario s;
  const Decoder decoder(tree);
  decoder.Decode(tree.root(), "", s);
  s.model_file = model_file;
  Validate(s, decoder);
  return s;
}

nlohmann::ordered_json ScenarioToJson(const Scenario& s) { return Encode(s); }

long long StepCount(const Scenario& s) { return std::llround(s.duration_s / s.physics.dt_s); }

}  // namespace xquad
