#pragma once
// The render layer as a module, xquad_render.so, opened only by what draws (`xquad render`, `xquad run --render`,
// the render case of `xquad bench`): OSMesa with the LLVM it loads, FreeType, fontconfig and libpng are not loaded
// by every start of xquad. The module has one entry point, xquad_render_module(), which returns this table.

#include <atomic>
#include <functional>
#include <string>
#include <vector>

#include "render/render_options.h"

namespace xquad {

/// The version of the table and of what crosses it: a module of another version is refused.
inline constexpr int kRenderModuleAbiVersion = 1;

/// The render layer's entry points (render_run.h). They throw as they do in the layer: InputError and
/// EnvironmentError (libxquad.so, which the binary and the module both link) reach the command's caller.
struct RenderModule {
  int abi_version;            ///< kRenderModuleAbiVersion of the module's build (first: readable whatever follows)
  unsigned long long layout;  ///< kRenderModuleLayout of the module's build
  std::string (*check_render_setup)(const RenderOptions& opt);                 ///< CheckRenderSetup
  bool (*render_run)(const RenderOptions& opt, const std::atomic<int>* stop);  ///< RenderRun
  /// A function that draws the next video frame of the run in `run_dir` at `fps`, frame after frame, as `xquad
  /// render` draws it by default (chase camera, HUD text and error strip), read back and dropped: `xquad bench`'s
  /// render case.
  std::function<void()> (*frame_drawer)(const std::string& run_dir, double fps, int width_px, int height_px);
};

/// The sizes of what crosses the table, folded into one number: a change that nobody counted in
/// kRenderModuleAbiVersion is refused as well.
inline constexpr unsigned long long kRenderModuleLayout =
    sizeof(RenderModule) * 1000003ULL ^ sizeof(RenderOptions) * 10007ULL ^ sizeof(std::function<void()>) * 101ULL;

/// Where the module is looked for, in order: LIBDIR/xquad/xquad_render.so in the binary's folder (the build tree),
/// else ../LIBDIR/xquad/xquad_render.so from it (an installed tree: P/bin/xquad, P/lib/xquad/xquad_render.so).
/// Empty when the binary's folder is unknown.
std::vector<std::string> RenderModuleCandidates();

/// The module, opened on first use from the first of RenderModuleCandidates that exists, and kept open. Throws
/// EnvironmentError (exit 74) naming the paths when there is none, and naming the file when it cannot be loaded (a
/// library it needs is missing) or is of another version.
const RenderModule& LoadRenderModule();

}  // namespace xquad

/// The module's entry point (render_module_entry.cpp).
extern "C" const xquad::RenderModule* xquad_render_module();
