#pragma once
// `xquad render RUNDIR`: video.mp4 and frames/frame_NNNNN.png of a finished run, from its logged states.

#include <atomic>

#include "cli/exit_codes.h"
#include "render/render_run.h"

namespace xquad {

/// Renders the run; returns the exit code (0, or 130/143 when stopped, nothing written). Throws InputError
/// on bad input (the options, the run's files) and EnvironmentError when the HUD's font or ffmpeg is missing,
/// before anything is written.
int RenderCommand(const RenderOptions& opt, const std::atomic<int>* stop);

}  // namespace xquad
