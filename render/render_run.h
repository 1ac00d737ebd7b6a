#pragma once
// `xquad render`: a finished run's logged states (timeseries.csv, summary.json) to video.mp4 and frames/*.png.

#include <atomic>
#include <string>
#include <vector>

#include "render/frame_sequence.h"
#include "render/render_options.h"
#include "render/renderer.h"
#include "io/run_log.h"

namespace xquad {

/// Checks what a rendering needs before any run is read or written: the options (InputError naming the option),
/// the HUD's font when the HUD is on and ffmpeg on the PATH (EnvironmentError naming what is missing and what to
/// install). Returns ffmpeg's path. `xquad run --render` calls it before the run, so that a missing one costs no
/// run and leaves nothing behind.
std::string CheckRenderSetup(const RenderOptions& opt);

/// CheckRenderSetup, then checks the run and its ghost (InputError naming the file), then renders into a staged copy of
/// RUNDIR (without an earlier video.mp4 and frames/), with a progress line on stderr, and swaps it in for RUNDIR in one
/// step. Returns false, with nothing written, when `stop` turned non-zero between two frames.
bool RenderRun(const RenderOptions& opt, const std::atomic<int>* stop);

}  // namespace xquad
