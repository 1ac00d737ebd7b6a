#include "render/render_module.h"

#include <fmt/format.h>

#include <filesystem>
#include <system_error>

#include "config/data_dir.h"
#include "config/input_error.h"
#include "config/shared_library.h"

namespace xquad {
namespace {

namespace fs = std::filesystem;

constexpr char kEntryPoint[] = "xquad_render_module";

const RenderModule& OpenRenderModule() {
  const std::vector<std::string> candidates = RenderModuleCandidates();
  std::error_code ec;
  std::string path;
  for (const std::string& c : candidates) {
    if (fs::is_regular_file(c, ec)) {
      path = c;
      break;
    }
  }
  if (path.empty()) {
    throw EnvironmentError(
        fmt::format("render module: no xquad_render.so at {} (xquad draws through it: reinstall xquad, or build the "
                    "target xquad_render_module)",
                    candidates.empty() ? std::string("the binary's folder (/proc/self/exe cannot be read)")
                                       : fmt::format("{}", fmt::join(candidates, " or "))));
  }
  std::string why;
  void* lib = OpenSharedLibrary(path, &why);
  if (lib == nullptr) throw EnvironmentError(fmt::format("render module: {}: cannot load it: {}", path, why));
  using EntryFn = const RenderModule* (*)();
  const auto entry = reinterpret_cast<EntryFn>(FindSymbol(lib, kEntryPoint));
  if (entry == nullptr) {
    CloseSharedLibrary(lib);
    throw EnvironmentError(
        fmt::format("render module: {}: not xquad's render module (no {} entry point)", path, kEntryPoint));
  }
  const RenderModule* module = entry();
  if (module->abi_version != kRenderModuleAbiVersion || module->layout != kRenderModuleLayout) {
    const std::string what =
        module->abi_version != kRenderModuleAbiVersion
            ? fmt::format("version {}, this xquad's is {}", module->abi_version, kRenderModuleAbiVersion)
            : std::string("other sizes of what crosses it than this xquad's (same version)");
    CloseSharedLibrary(lib);
    throw EnvironmentError(
        fmt::format("render module: {}: {}: it comes from another build; reinstall xquad", path, what));
  }
  return *module;
}

}  // namespace

std::vector<std::string> RenderModuleCandidates() {
  const std::string bin = ExecutableFolder();
  if (bin.empty()) return {};
  const fs::path file = fs::path(XQUAD_LIBDIR) / "xquad" / "xquad_render.so";
  // The build tree's first: an installed bin/ never holds lib/xquad, while a build folder may sit beside an
  // installed tree's lib/ (a build in ~/build with the prefix ~), whose module would be another build's.
  return {(fs::path(bin) / file).lexically_normal().string(),
          (fs::path(bin).parent_path() / file).lexically_normal().string()};
}

const RenderModule& LoadRenderModule() {
  static const RenderModule& module = OpenRenderModule();  // a throw leaves it unset: the next call tries again
  return module;
}

}  // namespace xquad
