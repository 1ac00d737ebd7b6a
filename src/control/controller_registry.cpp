#include "control/controller_registry.h"

#include <algorithm>

#include "control/indi_controller.h"
#include "control/pd_afc_controller.h"
#include "control/pd_controller.h"
#include "control/pid_controller.h"
#include "control/position_controller.h"

namespace xquad {

namespace {

// The built-in rows, then what plug-ins add.
std::vector<ControllerRow>& Rows() {
  static std::vector<ControllerRow> rows = {
      PdControllerRow(),
      PdAfcControllerRow(),
      IndiControllerRow(),
      PidControllerRow(),
      PositionControllerRow(),
  };
  return rows;
}

}  // namespace

const std::vector<ControllerRow>& ControllerTypes() { return Rows(); }

bool RegisterControllerType(const ControllerRow& row) {
  if (FindControllerType(row.type) != nullptr) return false;
  Rows().push_back(row);
  return true;
}

const ControllerRow* FindControllerType(const std::string& type) {
  for (const ControllerRow& r : ControllerTypes()) {
    if (type == r.type) return &r;
  }
  return nullptr;
}

std::shared_ptr<const ControllerParams> DecodeController(const Decoder& d, const YAML::Node& n, const std::string& path,
                                                         const ControllerRow& row, const Airframe& a,
                                                         const std::vector<std::string>& skip) {
  Decoder lenient = d;
  lenient.SetTolerated([&](const std::string& key_path) -> std::optional<std::string> {
    const std::string rel = key_path.substr(path.size() + 1);  // below `controller.`
    if (std::find(skip.begin(), skip.end(), rel) != skip.end()) return std::string();
    for (const ControllerRow& other : ControllerTypes()) {
      if (&other == &row) continue;
      const std::vector<std::string> keys = other.keys();
      if (std::find(keys.begin(), keys.end(), rel) != keys.end()) return std::string(other.type);
    }
    return std::nullopt;
  });
  return row.decode(lenient, n, path, a);
}

}  // namespace xquad
