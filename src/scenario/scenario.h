#pragma once
// A scenario: everything one run needs, as plain structs with the defaults of the paper's setup.
// Decoded from YAML with every key checked; written back out, resolved, with every result.

#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "config/yaml_tree.h"
#include "control/controller_registry.h"
#include "control/reference.h"
#include "disturbance/disturbance_registry.h"
#include "model/airframe.h"
#include "plant/plant.h"

namespace xquad {

struct PhysicsConfig {
  PlantKind plant = PlantKind::kBullet;
  double dt_s = 0.001;  ///< fixed physics step [s]
  Translation translation = Translation::kLocked;

  template <class Self, class F>
  static void Fields(Self& s, F&& f) {
    f("plant", s.plant);
    f("dt_s", s.dt_s);
    f("translation", s.translation);
  }
};

/// Gyro imperfections, drawn from a std::mt19937_64 seeded by the scenario's seed.
struct SensorsConfig {
  double gyro_noise_radps = 0.0;                         ///< white-noise standard deviation per axis [rad/s]
  std::array<double, 3> gyro_bias_radps{0.0, 0.0, 0.0};  ///< constant bias p, q, r [rad/s]

  template <class Self, class F>
  static void Fields(Self& s, F&& f) {
    f("gyro_noise_radps", s.gyro_noise_radps);
    f("gyro_bias_radps", s.gyro_bias_radps);
  }
};

struct InitialConfig {
  double roll_rad = 0.0, pitch_rad = 0.0, yaw_rad = 0.0;
  double p_radps = 0.0, q_radps = 0.0, r_radps = 0.0;  ///< body rates [rad/s]

  template <class Self, class F>
  static void Fields(Self& s, F&& f) {
    f("roll_rad", s.roll_rad);
    f("pitch_rad", s.pitch_rad);
    f("yaw_rad", s.yaw_rad);
    f("p_radps", s.p_radps);
    f("q_radps", s.q_radps);
    f("r_radps", s.r_radps);
  }
};

struct OutputConfig {
  int log_every = 1;  ///< write every n-th physics step to timeseries.csv (metrics always use every step)

  template <class Self, class F>
  static void Fields(Self& s, F&& f) {
    f("log_every", s.log_every);
  }
};

struct MetricsConfig {
  double band_rad = 0.01;  ///< settling band for settling_time_s [rad]

  template <class Self, class F>
  static void Fields(Self& s, F&& f) {
    f("band_rad", s.band_rad);
  }
};

/// `controller`: the type (a row of the controller registry), its decoded config, and the control rate.
struct ControllerSpec {
  std::string type = "pd";
  double rate_Hz = 0.0;  ///< control rate [Hz]; 0 = every physics step; lower holds the output between updates
  double delay_s = 0.0;  ///< transport delay of the rotor commands [s], rounded to whole physics steps
  std::shared_ptr<const ControllerParams> params;  ///< the row's config; set by LoadScenario
};

/// `plant_scale`: factors on the simulated airframe only; the controller keeps the unscaled `model`.
struct PlantScale {
  double mass = 1.0;                             ///< on model.mass_kg [-]
  std::array<double, 3> inertia{1.0, 1.0, 1.0};  ///< on model.inertia_kgm2, per axis (a scalar sets all three) [-]
};

/// One entry of `disturbances:`: its type (a row of the disturbance registry) and decoded config.
struct DisturbanceSpec {
  std::string type;
  std::shared_ptr<const DisturbanceParams> params;
  std::string where;  ///< where its `type` was given, FILE:LINE:COL or --set, for errors (not a key)
};

struct Scenario {
  std::string name = "default";
  double duration_s = 15.0;          ///< simulated time [s]
  std::uint64_t seed = 0;            ///< seeds every random number of the run
  std::vector<std::string> plugins;  ///< plug-in libraries loaded before decoding (absolute once loaded)
  PhysicsConfig physics;
  Airframe model;
  ControllerSpec controller;                  ///< decoded by the registry (not in Fields)
  PlantScale plant_scale;                     ///< decoded on its own (a scalar or a list; not in Fields)
  std::vector<DisturbanceSpec> disturbances;  ///< decoded by the registry (not in Fields)
  ReferenceConfig reference;
  SensorsConfig sensors;
  InitialConfig initial;
  OutputConfig output;
  MetricsConfig metrics;

  std::string model_file;             ///< where `model` was read from; empty when inline (not a key)
  bool disturbance_shorthand = true;  ///< given as the single `disturbance:` map (written back the same way)
  /// Settings accepted that cannot do what was likely meant (keys of another controller type, a speed limit
  /// below hover), without the "warning: " prefix; printed by the command and listed in summary.json (not a key).
  std::vector<std::string> warnings;

  template <class Self, class F>
  static void Fields(Self& s, F&& f) {
    f("name", s.name);
    f("duration_s", s.duration_s);
    f("seed", s.seed);
    f("plugins", s.plugins);
    f("physics", s.physics);
    f("model", s.model);
    f("reference", s.reference);
    f("sensors", s.sensors);
    f("initial", s.initial);
    f("output", s.output);
    f("metrics", s.metrics);
  }
};

/// One `--set key.path=value`.
struct Override {
  std::string key_path;
  std::string yaml_value;
  std::string source = "--set";  ///< where it was given, for errors: "--set", or FILE:LINE:COL of a sweep file
};

/// Splits "key.path=value" into an Override; throws InputError when there is no '='.
Override ParseOverride(const std::string& text);

/// The controller the scenario names, built for its airframe model and control period.
std::unique_ptr<Controller> MakeController(const Scenario& s);

/// Loads a scenario file (or, with an empty path, the embedded default), applies the overrides and
/// checks every key and value. Throws InputError naming file:line:col (or --set) and the key.
Scenario LoadScenario(const std::string& path, const std::vector<Override>& overrides);

/// The files that many loads of one scenario share (a sweep's base scenario and its model), each parsed once.
/// Safe to share between threads.
class ScenarioFiles {
 public:
  /// A copy of the parsed file at `path` (resolved), parsed on first use.
  YamlTree Tree(const std::string& path);

 private:
  std::mutex mutex_;
  std::map<std::string, YamlTree> trees_;
};

/// LoadScenario with the files parsed once in `files`: the same scenario as without. Errors and warnings come from
/// a load without `files`, so that they name line and column (which the parsed copies do not keep).
Scenario LoadScenario(const std::string& path, const std::vector<Override>& overrides, ScenarioFiles* files);

/// The YAML text of the embedded default scenario.
const char* DefaultScenarioYaml();

/// The fully resolved scenario as JSON (every key, defaults included).
nlohmann::ordered_json ScenarioToJson(const Scenario& s);

/// The top-level keys of ScenarioToJson(s), in order.
std::vector<std::string> ScenarioJsonKeys(const Scenario& s);

/// The value of ScenarioToJson(s) at the top-level `key`, one of ScenarioJsonKeys(s).
nlohmann::ordered_json ScenarioJsonSection(const Scenario& s, const std::string& key);

/// Physics steps between control updates: 1, or round(1 / (rate_Hz dt_s)) when controller.rate_Hz is set.
long long ControlPeriodSteps(const Scenario& s);

/// Physics steps of the command delay: round(controller.delay_s / dt_s).
long long DelaySteps(const Scenario& s);

/// The airframe the plant simulates: `model` with plant_scale applied (the controller's stays `model`).
Airframe PlantAirframe(const Scenario& s);

/// Number of physics steps of the run: round(duration_s / dt_s).
long long StepCount(const Scenario& s);

}  // namespace xquad
