// The render module's one entry point: the render layer's functions as a table (render_module.h).

#include <memory>

#include "io/run_log.h"
#include "render/frame_sequence.h"
#include "render/render_module.h"
#include "render/render_run.h"

namespace xquad {
namespace {

std::function<void()> FrameDrawer(const std::string& run_dir, double fps, int width_px, int height_px) {
  auto log = std::make_shared<const RunLog>(LoadRun(run_dir));
  auto renderer = std::make_shared<Renderer>(width_px, height_px, true);
  auto frames = std::make_shared<const FrameSequence>(*log, nullptr, fps);
  auto k = std::make_shared<size_t>(0);
  // `frames` reads `log`: the function keeps both alive.
  return [log, renderer, frames, k] {
    frames->Draw(renderer.get(), *k, FrameStyle{});
    *k = (*k + 1) % frames->size();
  };
}

constexpr RenderModule kRenderModule = {kRenderModuleAbiVersion, kRenderModuleLayout, &CheckRenderSetup, &RenderRun,
                                        &FrameDrawer};

}  // namespace
}  // namespace xquad

extern "C" const xquad::RenderModule* xquad_render_module() { return &xquad::kRenderModule; }
