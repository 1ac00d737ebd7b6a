#include "cli/render_command.h"

#include "render/render_module.h"

namespace xquad {

int RenderCommand(const RenderOptions& opt, const std::atomic<int>* stop) {
  return LoadRenderModule().render_run(opt, stop) ? kExitOk : StoppedExitCode(stop);
}

void CheckRenderCommand(const RenderOptions& opt) { LoadRenderModule().check_render_setup(opt); }

}  // namespace xquad
