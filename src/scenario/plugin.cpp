#include "scenario/plugin.h"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <system_error>

#include "config/input_error.h"
#include "config/shared_library.h"

namespace xquad {
namespace {

namespace fs = std::filesystem;

std::vector<std::string>& Loaded() {
  static std::vector<std::string> loaded;
  return loaded;
}

}  // namespace

const std::vector<std::string>& LoadedPlugins() { return Loaded(); }

std::string LoadPlugin(const std::string& path, const std::string& source) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec))
    throw InputError(fmt::format("error: {}: {}: no such plug-in file", source, path));
  const std::string absolute = fs::weakly_canonical(fs::absolute(path), ec).string();
  if (std::find(Loaded().begin(), Loaded().end(), absolute) != Loaded().end()) return absolute;

  // Loaded for good (never closed): the registries hold pointers into it.
  std::string why;
  void* lib = OpenSharedLibrary(absolute, &why);
  if (lib == nullptr) throw InputError(fmt::format("error: {}: {}: cannot load the plug-in: {}", source, path, why));
  using AbiFn = int (*)();
  using RegisterFn = void (*)(PluginRegistrar&);
  const auto abi = reinterpret_cast<AbiFn>(FindSymbol(lib, "xquad_plugin_abi_version"));
  const auto reg = reinterpret_cast<RegisterFn>(FindSymbol(lib, "xquad_plugin_register"));
  if (abi == nullptr || reg == nullptr) {
    CloseSharedLibrary(lib);
    throw InputError(
        fmt::format("error: {}: {}: not an xquad plug-in (no xquad_plugin_register entry point; define "
                    "it with XQUAD_PLUGIN from scenario/plugin.h)",
                    source, path));
  }
  using LayoutFn = unsigned long long (*)();
  const auto layout = reinterpret_cast<LayoutFn>(FindSymbol(lib, "xquad_plugin_layout"));
  if (const int v = abi(); v != kPluginAbiVersion) {
    CloseSharedLibrary(lib);
    throw InputError(
        fmt::format("error: {}: {}: built for plug-in ABI {}, this xquad has ABI {}: rebuild it against "
                    "this xquad's package",
                    source, path, v, kPluginAbiVersion));
  }
  if (layout == nullptr || layout() != kPluginLayout) {
    CloseSharedLibrary(lib);
    throw InputError(
        fmt::format("error: {}: {}: built against other sizes of xquad's interfaces (same ABI number): "
                    "rebuild it against this xquad's package",
                    source, path));
  }
  PluginRegistrar r;
  reg(r);
  // All or none: check every name before adding any.
  for (size_t i = 0; i < r.controllers_.size(); ++i) {
    const ControllerRow& row = r.controllers_[i];
    const bool twice = std::any_of(r.controllers_.begin(), r.controllers_.begin() + static_cast<long>(i),
                                   [&](const ControllerRow& o) { return std::string(o.type) == row.type; });
    if (twice || FindControllerType(row.type) != nullptr) {
      throw InputError(
          fmt::format("error: {}: {}: controller type '{}' is already registered", source, path, row.type));
    }
  }
  for (size_t i = 0; i < r.disturbances_.size(); ++i) {
    const DisturbanceRow& row = r.disturbances_[i];
    const bool twice = std::any_of(r.disturbances_.begin(), r.disturbances_.begin() + static_cast<long>(i),
                                   [&](const DisturbanceRow& o) { return std::string(o.type) == row.type; });
    if (twice || FindDisturbanceType(row.type) != nullptr) {
      throw InputError(
          fmt::format("error: {}: {}: disturbance type '{}' is already registered", source, path, row.type));
    }
  }
  for (const ControllerRow& row : r.controllers_) RegisterControllerType(row);
  for (const DisturbanceRow& row : r.disturbances_) RegisterDisturbanceType(row);
  Loaded().push_back(absolute);
  return absolute;
}

}  // namespace xquad
