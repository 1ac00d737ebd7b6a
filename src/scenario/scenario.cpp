#include "scenario/scenario.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "config/decode.h"
#include "config/input_error.h"
#include "config/yaml_tree.h"
#include "scenario/scenario_steps.h"

namespace xquad {
namespace {

constexpr const char* kDefaultScenario =
    R"(# Embedded default: the paper's sine case under PDAFC, Csens 0.18, paper form.
name: default
duration_s: 15
model: tamami2014.yaml
physics: {plant: bullet, dt_s: 0.001, translation: locked}
controller: {type: pd_afc, afc: {form: paper, csens: 0.18}}
disturbance: {waveform: sine, amplitude_N: 0.2, frequency_Hz: 0.4, offset_m: [0.0, 0.190]}
)";

}  // namespace

Override ParseOverride(const std::string& text) {
  const size_t eq = text.find('=');
  if (eq == std::string::npos || eq == 0) {
    throw InputError(fmt::format("error: --set: '{}': expected key.path=value", text));
  }
  return {text.substr(0, eq), text.substr(eq + 1)};
}

const char* DefaultScenarioYaml() { return kDefaultScenario; }

namespace {

// The load itself: the files parsed anew, or copies from `files` (may be null).
Scenario LoadScenarioFrom(const std::string& path, const std::vector<Override>& overrides, ScenarioFiles* files) {
  Scenario s;
  const YamlTree tree = LoadScenarioTree(path, overrides, files, &s.model_file);
  DecodeScenarioSections(tree, [](const std::string&) { return true; }, &s);
  CheckScenario(tree, &s);
  return s;
}

// Whether the disturbances are written back as the single `disturbance:` map they were given as.
bool WritesShorthand(const Scenario& s) {
  return s.disturbance_shorthand && s.disturbances.size() == 1 && s.disturbances[0].type == "point_force";
}

}  // namespace

YamlTree ScenarioFiles::Tree(const std::string& path) {
  const std::lock_guard<std::mutex> lock(mutex_);
  auto it = trees_.find(path);
  if (it == trees_.end()) it = trees_.emplace(path, YamlTree::LoadFile(path)).first;
  return it->second.Clone();
}

Scenario LoadScenario(const std::string& path, const std::vector<Override>& overrides, ScenarioFiles* files) {
  if (files == nullptr) return LoadScenario(path, overrides);
  try {
    Scenario s = LoadScenarioFrom(path, overrides, files);
    if (s.warnings.empty()) return s;
  } catch (const InputError&) {
    // Thrown again by the load below, located.
  }
  return LoadScenario(path, overrides);
}

Scenario LoadScenario(const std::string& path, const std::vector<Override>& overrides) {
  return LoadScenarioFrom(path, overrides, nullptr);
}

std::vector<std::string> ScenarioJsonKeys(const Scenario& s) {
  // Fields' keys in order, with the registry sections after `model`.
  std::vector<std::string> keys;
  Scenario::Fields(s, [&](const char* key, const auto&) {
    keys.emplace_back(key);
    if (keys.back() != "model") return;
    keys.insert(keys.end(), {"plant_scale", "controller", WritesShorthand(s) ? "disturbance" : "disturbances"});
  });
  return keys;
}

nlohmann::ordered_json ScenarioJsonSection(const Scenario& s, const std::string& key) {
  if (key == "plant_scale") return {{"mass", s.plant_scale.mass}, {"inertia", s.plant_scale.inertia}};
  if (key == "controller") {
    Json c = {{"type", s.controller.type}, {"rate_Hz", s.controller.rate_Hz}, {"delay_s", s.controller.delay_s}};
    if (s.controller.params) c.update(s.controller.params->ToJson());
    return c;
  }
  if (key == "disturbance" && WritesShorthand(s)) return s.disturbances[0].params->ToJson();
  if (key == "disturbances") {
    Json list = Json::array();
    for (const DisturbanceSpec& e : s.disturbances) {
      Json j = {{"type", e.type}};
      j.update(e.params->ToJson());
      list.push_back(std::move(j));
    }
    return list;
  }
  Json value;
  Scenario::Fields(s, [&](const char* k, const auto& field) {
    if (key == k) value = Encode(field);
  });
  return value;
}

nlohmann::ordered_json ScenarioToJson(const Scenario& s) {
  Json out = Json::object();
  for (const std::string& key : ScenarioJsonKeys(s)) out[key] = ScenarioJsonSection(s, key);
  return out;
}

std::unique_ptr<Controller> MakeController(const Scenario& s) {
  ControllerContext c;
  c.airframe = s.model;
  for (const DisturbanceSpec& e : s.disturbances) c.airframe.mass_kg += e.params->controller_mass_kg();
  c.altitude_hold = s.physics.translation == Translation::kFree;
  c.control_dt_s = static_cast<double>(ControlPeriodSteps(s)) * s.physics.dt_s;
  return s.controller.params->Make(c);
}

long long ControlPeriodSteps(const Scenario& s) {
  return s.controller.rate_Hz > 0.0 ? std::max(1LL, std::llround(1.0 / (s.controller.rate_Hz * s.physics.dt_s))) : 1;
}

long long DelaySteps(const Scenario& s) { return std::llround(s.controller.delay_s / s.physics.dt_s); }

Airframe PlantAirframe(const Scenario& s) {
  Airframe a = s.model;
  a.mass_kg *= s.plant_scale.mass;
  for (size_t i = 0; i < 3; ++i) a.inertia_kgm2[i] *= s.plant_scale.inertia[i];
  return a;
}

long long StepCount(const Scenario& s) { return std::llround(s.duration_s / s.physics.dt_s); }

}  // namespace xquad
