#pragma once
// `xquad render RUNDIR`: video.mp4 and frames/frame_NNNNN.png of a finished run, from its logged states, drawn by
// the render module (render/render_module.h), which only these commands open.

#include <atomic>

#include "cli/exit_codes.h"
#include "render/render_options.h"

namespace xquad {

/// Renders the run; returns the exit code (0, or 130/143 when stopped, nothing written). Throws InputError
/// on bad input (the options, the run's files) and EnvironmentError when the render module, the HUD's font or
/// ffmpeg is missing, before anything is written.
int RenderCommand(const RenderOptions& opt, const std::atomic<int>* stop);

/// What `xquad run --render` checks before its run: the render module is there, then the options, the HUD's font
/// and ffmpeg (CheckRenderSetup); throws as RenderCommand does.
void CheckRenderCommand(const RenderOptions& opt);

}  // namespace xquad
