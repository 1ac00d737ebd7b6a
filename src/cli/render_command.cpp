#include "cli/render_command.h"

namespace xquad {

int RenderCommand(const RenderOptions& opt, const std::atomic<int>* stop) {
  return RenderRun(opt, stop) ? kExitOk : StoppedExitCode(stop);
}

}  // namespace xquad
