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
      PdControllerRow(), PdAfcControllerRow(), IndiControllerRow(), PidControllerRow(), PositionControllerRow(),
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

namespace {

// Every key under `n` (at relative path `rel`) must be one of `keys`; the first that is not is an error.
void CheckKnownLeaves(const Decoder& d, const YAML::Node& n, const std::string& rel, const std::string& path,
                      const std::vector<std::string>& keys) {
  std::vector<std::string> here;  // the keys `keys` has at this level, for the suggestion
  for (const std::string& k : keys) {
    if (k.size() > rel.size() + 1 && k.compare(0, rel.size() + 1, rel + ".") == 0 &&
        k.find('.', rel.size() + 1) == std::string::npos) {
      here.push_back(k.substr(rel.size() + 1));
    }
  }
  for (const auto& kv : n) {
    const std::string key = kv.first.Scalar();
    if (std::find(here.begin(), here.end(), key) == here.end())
      d.Fail(JoinPath(path, key), UnknownKeyMessage(key, here));
    if (kv.second.IsMap()) CheckKnownLeaves(d, kv.second, rel + "." + key, JoinPath(path, key), keys);
  }
}

}  // namespace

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
  // A map that another row reads (controller.afc under pd) is accepted with a warning, but only if every key in it
  // is one that row knows: a typo inside it stays an error.
  if (n && n.IsMap()) {
    const std::vector<std::string> own = row.keys();
    for (const auto& kv : n) {
      const std::string key = kv.first.Scalar();
      if (std::find(own.begin(), own.end(), key) != own.end() || !kv.second.IsMap()) continue;
      for (const ControllerRow& other : ControllerTypes()) {
        const std::vector<std::string> keys = other.keys();
        if (&other == &row || std::find(keys.begin(), keys.end(), key) == keys.end()) continue;
        CheckKnownLeaves(d, kv.second, key, JoinPath(path, key), keys);
      }
    }
  }
  return row.decode(lenient, n, path, a);
}

}  // namespace xquad
