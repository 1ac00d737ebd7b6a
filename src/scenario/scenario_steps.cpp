#include "scenario/scenario_steps.h"

#include <fmt/format.h>

#include <Eigen/LU>
#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <limits>

#include "config/data_dir.h"
#include "config/decode.h"
#include "config/input_error.h"
#include "disturbance/point_force.h"
#include "scenario/plugin.h"

namespace xquad {
namespace {

namespace fs = std::filesystem;

// A relative model name is looked up in `base_dir` (the scenario's folder, or the working directory for
// --set), then in the project's models/.
std::string ResolveModelPath(const std::string& name, const std::string& base_dir) {
  const fs::path p(name);
  if (p.is_absolute()) return p.string();
  std::error_code ec;  // a name the file system refuses (too long, say) is not there: the caller says so, located
  if (!base_dir.empty() && fs::exists(fs::path(base_dir) / p, ec)) return (fs::path(base_dir) / p).string();
  if (DataDir().empty()) return std::string();  // no data folder: nothing to fall back on
  return (fs::path(DataDir()) / "models" / p).string();
}

// Whether an override's text is a YAML map (text that does not parse is not; Set reports it).
bool IsYamlMap(const std::string& yaml_value) {
  try {
    return YAML::Load(yaml_value).IsMap();
  } catch (const YAML::Exception&) {
    return false;
  }
}

// A scalar `model` is a file name: replace it by that file's tree (errors there name that file).
// Returns the file's path, or "" when the model is inline.
std::string ExpandModel(YamlTree* tree, ScenarioFiles* files) {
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
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) {
    throw InputError(fmt::format("error: {}: model: no model file '{}'{} (looked beside the scenario and in {})", where,
                                 m.Scalar(), WhyNotThere(ec),
                                 DataDir().empty() ? "found no data folder among " + DataDirSearchText()
                                                   : (fs::path(DataDir()) / "models").string()));
  }
  tree->Graft("model", files != nullptr ? files->Tree(path) : YamlTree::LoadFile(path));
  return path;
}

// `plugins:` entries, resolved beside the scenario file (from --set: the working directory), loaded before the
// registry sections are decoded; written back as absolute paths.
void LoadScenarioPlugins(const YamlTree& tree, std::vector<std::string>* plugins) {
  const std::string file = tree.FileOf("plugins");
  const fs::path base = tree.FromOverride("plugins") || file.empty() ? fs::path(".") : fs::path(file).parent_path();
  for (size_t i = 0; i < plugins->size(); ++i) {
    std::string& p = (*plugins)[i];
    const fs::path path = fs::path(p).is_absolute() ? fs::path(p) : base / p;
    p = LoadPlugin(path.string(), fmt::format("{}: plugins.{}", tree.Where(fmt::format("plugins.{}", i)), i));
  }
}

void ValidateRotors(const Airframe& a, const Decoder& d) {
  if (a.layout == Layout::kCustom && a.rotors.empty()) d.Fail("model.layout", "custom needs a `rotors:` list");
  if (a.rotors.size() > static_cast<size_t>(kMaxRotors)) {
    d.Fail("model.rotors", fmt::format("{} rotors; at most {}", a.rotors.size(), kMaxRotors));
  }
  for (size_t i = 0; i < a.rotors.size(); ++i) {
    const std::string at = fmt::format("model.rotors.{}", i);
    if (!(a.rotors[i].kt_Ns2 >= 0.0)) d.Fail(at + ".kt_Ns2", "must be >= 0 (0: the airframe's kt_Ns2)");
    if (!(a.rotors[i].kd_Nms2 >= 0.0)) d.Fail(at + ".kd_Nms2", "must be >= 0 (0: the airframe's kd_Nms2)");
  }
  // The mixer needs every thrust and torque reachable: the allocation must have rank 4.
  const AllocationMatrix A = Allocation(a);
  const char* const kRowNames[] = {"thrust", "roll torque", "pitch torque", "yaw torque"};
  for (int row = 0; row < 4; ++row) {
    if (A.row(row).cwiseAbs().maxCoeff() == 0.0) {
      d.Fail(
          a.rotors.empty() ? "model.layout" : "model.rotors",
          fmt::format("these {} rotors cannot produce any {} (the allocation has rank < 4)", A.cols(), kRowNames[row]));
    }
  }
  const Eigen::Matrix4d AAt = A * A.transpose();
  const Eigen::Vector4d scale = AAt.diagonal().cwiseSqrt().cwiseInverse();  // rows to unit length
  const Eigen::Matrix4d normalised = scale.asDiagonal() * AAt * scale.asDiagonal();
  // Rank on the row-normalised Gram matrix; 1e-9 is far above rounding (1e-16) and far below any real airframe.
  Eigen::FullPivLU<Eigen::Matrix4d> lu(normalised);
  lu.setThreshold(1e-9);
  if (lu.rank() < 4) {
    d.Fail(a.rotors.empty() ? "model.layout" : "model.rotors",
           fmt::format("these {} rotors cannot produce every thrust and torque (the allocation has rank {} < 4)",
                       A.cols(), lu.rank()));
  }
}

void ValidateReference(const ReferenceConfig& r, const Decoder& d) {
  for (int axis = 0; axis < 3; ++axis) {
    double last_t = -std::numeric_limits<double>::infinity();
    for (size_t i = 0; i < r.steps.size(); ++i) {
      if (static_cast<int>(r.steps[i].axis) != axis) continue;
      if (!(r.steps[i].t_s > last_t)) {
        d.Fail(fmt::format("reference.steps.{}.t_s", i), "the steps of one axis must be in increasing time order");
      }
      last_t = r.steps[i].t_s;
    }
  }
  for (size_t i = 0; i < r.sines.size(); ++i) {
    if (!(r.sines[i].frequency_Hz >= 0.0)) d.Fail(fmt::format("reference.sines.{}.frequency_Hz", i), "must be >= 0");
  }
}

// `controller`: type and rate_Hz here, the rest by the type's registry row.
ControllerSpec DecodeControllerSection(const Decoder& d, const YamlTree& tree, const Airframe& a) {
  ControllerSpec c;
  const YAML::Node n = tree.Find("controller");
  const YAML::Node node = n && !n.IsNull() ? n : YAML::Node(YAML::NodeType::Map);
  if (!node.IsMap()) d.Fail("controller", "expected a map of keys");
  // The first entry of each key, as node[key] finds it (which also formats the text of a key that is absent).
  YAML::Node type(YAML::NodeType::Undefined), rate(YAML::NodeType::Undefined), delay(YAML::NodeType::Undefined);
  for (const auto& kv : node) {
    if (!kv.first.IsScalar()) continue;
    const std::string& key = kv.first.Scalar();
    YAML::Node* first = key == "type" ? &type : key == "rate_Hz" ? &rate : key == "delay_s" ? &delay : nullptr;
    if (first != nullptr && !*first) first->reset(kv.second);
  }
  if (type) d.Decode(type, "controller.type", c.type);
  if (rate) d.Decode(rate, "controller.rate_Hz", c.rate_Hz);
  if (delay) d.Decode(delay, "controller.delay_s", c.delay_s);
  const ControllerRow* row = FindControllerType(c.type);
  if (row == nullptr) {
    std::vector<std::string> names;
    for (const ControllerRow& r : ControllerTypes()) names.emplace_back(r.type);
    d.Fail("controller.type",
           fmt::format("unknown controller type '{}' (registered: {})", c.type, fmt::join(names, ", ")));
  }
  c.params = DecodeController(d, node, "controller", *row, a, {"type", "rate_Hz", "delay_s"});
  return c;
}

// `plant_scale`: mass a number, inertia a number (all three axes) or a list [x, y, z].
PlantScale DecodePlantScale(const Decoder& d, const YamlTree& tree) {
  PlantScale p;
  const YAML::Node n = tree.Find("plant_scale");
  if (!n || n.IsNull()) return p;
  d.CheckKeys(n, "plant_scale", {"mass", "inertia"});
  if (n["mass"]) d.Decode(n["mass"], "plant_scale.mass", p.mass);
  if (const YAML::Node i = n["inertia"]) {
    if (i.IsScalar()) {
      double v = 1.0;
      d.Decode(i, "plant_scale.inertia", v);
      p.inertia = {v, v, v};
    } else {
      d.Decode(i, "plant_scale.inertia", p.inertia);
    }
  }
  // A factor of 0 or less is no airframe; beyond 100 is a typo rather than an uncertainty.
  auto in_range = [](double v) { return v > 0.0 && v <= 100.0; };
  if (!in_range(p.mass)) d.Fail("plant_scale.mass", fmt::format("must lie in (0, 100] (got {})", p.mass));
  for (double v : p.inertia) {
    if (!in_range(v)) d.Fail("plant_scale.inertia", fmt::format("each factor must lie in (0, 100] (got {})", v));
  }
  return p;
}

// One entry of `disturbances:` (its `type` picks the registry row).
DisturbanceSpec DecodeDisturbanceEntry(const Decoder& d, const YAML::Node& n, const std::string& path) {
  if (!n.IsMap()) d.Fail(path, "expected a map of keys with a `type`");
  if (!n["type"]) d.Fail(path, "missing `type`");
  DisturbanceSpec spec;
  d.Decode(n["type"], JoinPath(path, "type"), spec.type);
  const DisturbanceRow* row = FindDisturbanceType(spec.type);
  if (row == nullptr) {
    std::vector<std::string> names;
    for (const DisturbanceRow& r : DisturbanceTypes()) names.emplace_back(r.type);
    d.Fail(JoinPath(path, "type"),
           fmt::format("unknown disturbance type '{}' (registered: {})", spec.type, fmt::join(names, ", ")));
  }
  Decoder typed = d;
  const std::string type_key = JoinPath(path, "type");
  typed.SetTolerated([type_key](const std::string& p) -> std::optional<std::string> {
    if (p == type_key) return std::string();
    return std::nullopt;
  });
  spec.params = row->decode(typed, n, path);
  spec.where = d.Where(type_key);
  return spec;
}

// The most disturbance entries a scenario may list (each adds at most a few loads a step; see kMaxLoads).
constexpr size_t kMaxDisturbances = 16;

// `disturbance:` (one point force, the shorthand) or `disturbances:` (a list of typed entries); not both.
void DecodeDisturbances(const Decoder& d, const YamlTree& tree, Scenario* s) {
  const YAML::Node given = tree.Find("disturbance");
  const YAML::Node list = tree.Find("disturbances");
  // `disturbance: null` (e.g. --set disturbance=null) counts as absent, so a shorthand file can take a list.
  const YAML::Node one = given && !(given.IsNull() && list) ? given : YAML::Node(YAML::NodeType::Undefined);
  if (one && list) {
    d.Fail("disturbances", fmt::format("give either `disturbance:` (one point force, at {}) or `disturbances:` (a "
                                       "list), not both (--set disturbance=null drops the first)",
                                       d.Where("disturbance")));
  }
  s->disturbances.clear();
  if (list) {
    s->disturbance_shorthand = false;
    if (list.IsNull()) return;
    if (!list.IsSequence()) d.Fail("disturbances", "expected a list of entries, each with a `type`");
    if (list.size() > kMaxDisturbances)
      d.Fail("disturbances", fmt::format("{} entries; at most {}", list.size(), kMaxDisturbances));
    for (size_t i = 0; i < list.size(); ++i)
      s->disturbances.push_back(DecodeDisturbanceEntry(d, list[i], fmt::format("disturbances.{}", i)));
    return;
  }
  s->disturbance_shorthand = true;
  const YAML::Node none(YAML::NodeType::Map);
  s->disturbances.push_back({"point_force", MakePointForceParams(DecodePointForce(d, one ? one : none, "disturbance")),
                             d.Where("disturbance")});
}

// Payloads and slung loads need a plant that can model them.
void ValidatePlantForDisturbances(const Scenario& s, const Decoder& d) {
  for (size_t i = 0; i < s.disturbances.size(); ++i) {
    const DisturbanceSpec& e = s.disturbances[i];
    const std::string entry = fmt::format("disturbances.{} ({})", i, e.type);
    if (e.params->joins_body() && s.physics.plant != PlantKind::kBullet) {
      d.Fail("physics.plant", fmt::format("{} joins a second body to the airframe: only the bullet plant models one "
                                          "(rigid and paper integrate a single body)",
                                          entry));
    }
    if (e.params->joins_body() && s.physics.translation != Translation::kFree) {
      d.Fail("physics.translation",
             fmt::format("{} needs physics.translation: free (locked translation resets the airframe after the "
                         "solver has split the joint's impulse between the two bodies)",
                         entry));
    }
    if (e.params->changes_mass() && s.physics.plant == PlantKind::kPaper) {
      d.Fail("physics.plant",
             fmt::format("{} moves the centre of mass (and may add products of inertia), which the paper "
                         "plant's equations (principal moments about the airframe's centre) do not "
                         "have: use bullet or rigid",
                         entry));
    }
  }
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
  // Step numbers and times stay exact in a double up to 2^53; 1e15 steps is 30 000 years at 1 ms.
  if (steps > 1e15)
    d.Fail("duration_s", fmt::format("{} physics steps; at most 1e15 (raise dt_s or shorten the run)", steps));
  positive(s.model.mass_kg, "model.mass_kg");
  positive(s.model.arm_m, "model.arm_m");
  positive(s.model.kt_Ns2, "model.kt_Ns2");
  positive(s.model.kd_Nms2, "model.kd_Nms2");
  for (int i = 0; i < 3; ++i) positive(s.model.inertia_kgm2[i], fmt::format("model.inertia_kgm2.{}", i));
  non_negative(s.model.gravity_mps2, "model.gravity_mps2");
  non_negative(s.model.w_max_radps, "model.w_max_radps");
  non_negative(s.model.tau_motor_s, "model.tau_motor_s");
  positive(s.model.aero.air_density_kg_per_m3, "model.aero.air_density_kg_per_m3");
  non_negative(s.model.aero.rotor_drag_kg_per_rad, "model.aero.rotor_drag_kg_per_rad");
  non_negative(s.model.aero.body_drag_coefficient, "model.aero.body_drag_coefficient");
  non_negative(s.model.aero.body_area_m2, "model.aero.body_area_m2");
  non_negative(s.controller.rate_Hz, "controller.rate_Hz");
  if (s.controller.rate_Hz > 0.0) {
    const double period_steps = 1.0 / (s.controller.rate_Hz * s.physics.dt_s);
    if (period_steps < 1.0 - 1e-9 || std::abs(period_steps - std::round(period_steps)) > 1e-6) {
      d.Fail("controller.rate_Hz", fmt::format("must be the physics rate 1/dt_s = {} Hz divided by a whole number "
                                               "(got {} steps per update)",
                                               1.0 / s.physics.dt_s, period_steps));
    }
  }
  non_negative(s.controller.delay_s, "controller.delay_s");
  // The ring buffer holds one command per step of delay: a million steps (72 MB at 8 rotors) is the most.
  if (s.controller.delay_s / s.physics.dt_s > 1e6) {
    d.Fail("controller.delay_s",
           fmt::format("{} physics steps of delay; at most 1e6", s.controller.delay_s / s.physics.dt_s));
  }
  if (s.controller.params->needs_free_translation() && s.physics.translation != Translation::kFree) {
    d.Fail("controller.type",
           fmt::format("{} controls position: it needs physics.translation: free", s.controller.type));
  }
  non_negative(s.sensors.gyro_noise_radps, "sensors.gyro_noise_radps");
  if (std::abs(s.initial.pitch_rad) >= M_PI / 2) d.Fail("initial.pitch_rad", "must lie in (-pi/2, pi/2)");
  if (s.output.log_every < 1) d.Fail("output.log_every", fmt::format("must be >= 1 (got {})", s.output.log_every));
  positive(s.metrics.band_rad, "metrics.band_rad");
  ValidateRotors(s.model, d);
  ValidateReference(s.reference, d);
  ValidatePlantForDisturbances(s, d);
}

// A disturbance's event set at or after the run's end: a pulse that never starts, a payload never dropped, a gust
// that never arrives. Only a time the file (or --set) gives is warned about, at its own line.
void WarnAboutEventsAfterTheEnd(const YamlTree& tree, Scenario* s) {
  for (size_t i = 0; i < s->disturbances.size(); ++i) {
    const DisturbanceSpec& d = s->disturbances[i];
    const std::string entry = s->disturbance_shorthand ? "disturbance" : fmt::format("disturbances.{}", i);
    const Json j = d.params->ToJson();
    const auto warn = [&](const std::string& key, const Json& time_s, const char* what) {
      const std::string path = entry + "." + key;
      const YAML::Node n = tree.Find(path);
      if (!n.IsDefined() || !time_s.is_number() || time_s.get<double>() < s->duration_s) return;
      s->warnings.push_back(fmt::format("{}: {}: {} s is not before the run's end (duration_s {} s): {}",
                                        tree.WhereAt(path, n.Mark()), path, time_s.get<double>(), s->duration_s, what));
    };
    if ((d.type == "point_force" || d.type == "torque") && j.value("waveform", "") == "pulse") {
      warn("start_s", j.value("start_s", Json()), "the pulse never starts");
    } else if (d.type == "payload") {
      warn("drop_s", j.value("drop_s", Json()), "the payload is carried all run (a negative drop_s says so)");
    } else if (d.type == "wind" && j.contains("gust") && j["gust"].is_object() &&
               j["gust"].value("amplitude_mps", 0.0) != 0.0) {
      warn("gust.start_s", j["gust"].value("start_s", Json()), "the gust never reaches the vehicle");
    }
  }
}

// Settings that are valid but defeat themselves: warned about, not refused (a study may want them).
void WarnAboutSettings(const YamlTree& tree, Scenario* s) {
  WarnAboutEventsAfterTheEnd(tree, s);
  const double w_max_radps = s->model.w_max_radps;
  if (w_max_radps <= 0.0) return;
  const std::string where = tree.Where("model.w_max_radps");
  // The controller commands the model's hover speed; the simulated airframe weighs plant_scale.mass times the
  // model, and thrust grows as w², so it hovers at sqrt(scale) times that speed.
  const double model_hover_radps = HoverSpeedRadps(s->model);
  const double sim_hover_radps = model_hover_radps * std::sqrt(s->plant_scale.mass);
  if (w_max_radps < model_hover_radps) {
    s->warnings.push_back(
        fmt::format("{}: model.w_max_radps: {} rad/s is below the controller model's hover "
                    "speed, {:.1f} rad/s: the hover command exceeds it: every step saturates",
                    where, w_max_radps, model_hover_radps));
  }
  if (w_max_radps < sim_hover_radps) {
    s->warnings.push_back(
        fmt::format("{}: model.w_max_radps: {} rad/s is below the simulated airframe's hover "
                    "speed, {:.1f} rad/s (plant_scale.mass {}): the rotors cannot carry the "
                    "simulated weight",
                    where, w_max_radps, sim_hover_radps, s->plant_scale.mass));
  }
}

}  // namespace

YamlTree LoadScenarioTree(const std::string& path, const std::vector<Override>& overrides, ScenarioFiles* files,
                          std::string* model_file) {
  YamlTree tree = path.empty()       ? YamlTree::Parse(DefaultScenarioYaml(), "<embedded default>")
                  : files != nullptr ? files->Tree(ResolveDataFile(path))
                                     : YamlTree::LoadFile(ResolveDataFile(path));
  // A --set of `model` to a file name picks the file first; --set model.X, or model={...} (a map merges), then
  // overrides that file's values.
  for (const Override& o : overrides) {
    if (PicksModelFile(o)) tree.Set(o.key_path, o.yaml_value, o.source);
  }
  *model_file = ExpandModel(&tree, files);
  for (const Override& o : overrides) {
    if (!PicksModelFile(o)) tree.Set(o.key_path, o.yaml_value, o.source);
  }
  return tree;
}

bool PicksModelFile(const Override& o) { return o.key_path == "model" && !IsYamlMap(o.yaml_value); }

void DecodeScenarioSections(const YamlTree& tree, const SectionFilter& decodes, Scenario* s) {
  Decoder decoder(tree, &s->warnings);
  // The sections decoded by registries are decoded after the rest, with the airframe known.
  decoder.SetTolerated([](const std::string& key) -> std::optional<std::string> {
    if (key == "controller" || key == "disturbance" || key == "disturbances" || key == "plant_scale") {
      return std::string();
    }
    return std::nullopt;
  });
  decoder.SetAlsoKnown({"controller", "disturbance", "disturbances"});
  decoder.Decode(tree.root(), "", *s);
  if (decodes("plugins")) {
    LoadScenarioPlugins(tree, &s->plugins);
    // Plug-ins loaded by --plugin are part of what the run needs: the resolved scenario lists them, so it loads back.
    for (const std::string& p : LoadedPlugins()) {
      if (std::find(s->plugins.begin(), s->plugins.end(), p) == s->plugins.end()) s->plugins.push_back(p);
    }
  }
  const Decoder strict(tree, &s->warnings);
  // `rotors:` makes the layout custom; a named layout beside a list is a contradiction.
  if (!s->model.rotors.empty()) {
    if (tree.Find("model.layout") && s->model.layout != Layout::kCustom) {
      strict.Fail("model.layout", "a model that lists `rotors:` has layout custom (or none)");
    }
    s->model.layout = Layout::kCustom;
  }
  if (decodes("controller")) s->controller = DecodeControllerSection(strict, tree, s->model);
  if (decodes("plant_scale")) s->plant_scale = DecodePlantScale(strict, tree);
  if (decodes("disturbance") || decodes("disturbances")) DecodeDisturbances(strict, tree, s);
}

void CheckScenario(const YamlTree& tree, Scenario* s) {
  Validate(*s, Decoder(tree, &s->warnings));
  WarnAboutSettings(tree, s);
}

}  // namespace xquad
