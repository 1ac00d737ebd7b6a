#pragma once
// The controller registry: one row per `controller.type`, each with its config decoder (located errors) and
// its factory. A new controller is one file with one row, plus that row's line in controller_registry.cpp.

#include <yaml-cpp/yaml.h>

#include <memory>
#include <string>
#include <vector>

#include "config/decode.h"
#include "control/controller.h"
#include "model/airframe.h"

namespace xquad {

/// What a factory may use besides its own config.
struct ControllerContext {
  Airframe airframe;           ///< the controller's model of the airframe (not changed by plant_scale)
  bool altitude_hold = false;  ///< free translation: thrust from the altitude loop; locked: thrust = weight
  double control_dt_s = 0.0;   ///< time between updates [s]
};

/// A controller's decoded config: written back out with the results, and able to build the controller.
class ControllerParams {
 public:
  virtual ~ControllerParams() = default;
  /// The config's keys under `controller` (type and rate_Hz excluded), resolved.
  virtual Json ToJson() const = 0;
  /// A new controller.
  virtual std::unique_ptr<Controller> Make(const ControllerContext& c) const = 0;
  /// Whether it needs physics.translation: free (it controls position).
  virtual bool needs_free_translation() const { return false; }
};

/// One registered controller type.
struct ControllerRow {
  const char* type;     ///< the value of controller.type
  const char* summary;  ///< one line for --help
  /// Key paths it reads, relative to `controller` (e.g. "roll.kp"); keys of other rows are warned about.
  std::vector<std::string> (*keys)();
  /// Decodes the `controller` map (already checked to hold this type); errors are located by `d`.
  std::shared_ptr<const ControllerParams> (*decode)(const Decoder& d, const YAML::Node& n, const std::string& path,
                                                    const Airframe& a);
};

/// Every registered controller type, in the order --help lists them.
const std::vector<ControllerRow>& ControllerTypes();

/// The row of `type`, or nullptr.
const ControllerRow* FindControllerType(const std::string& type);

/// Appends a row (a plug-in's, at start-up, before any run: the table is not locked). Returns false, and adds
/// nothing, when the type name is taken.
bool RegisterControllerType(const ControllerRow& row);

/// Decodes a `controller` map with `row`: keys that only other rows know are accepted with a warning (so a
/// resolved scenario of any type loads back), keys in `skip` (those the caller decodes itself: type, rate_Hz)
/// silently; any other unknown key is an error.
std::shared_ptr<const ControllerParams> DecodeController(const Decoder& d, const YAML::Node& n, const std::string& path,
                                                         const ControllerRow& row, const Airframe& a,
                                                         const std::vector<std::string>& skip);

}  // namespace xquad
