#pragma once
// `xquad render`: a finished run's logged states (timeseries.csv, summary.json) to video.mp4 and frames/*.png.

#include <atomic>
#include <string>
#include <vector>

#include "render/frame_sequence.h"
#include "render/renderer.h"
#include "io/run_log.h"

namespace xquad {

struct RenderOptions {
  std::string run_dir;
  double fps = 30.0;  ///< video frames per simulated second; frame k shows t = k / fps
  int png_every = 0;  ///< a PNG of every K-th video frame; 0: one per simulated second (round(fps))
  int width = 640;    ///< even, for yuv420p
  int height = 480;   ///< even
  CameraView camera = CameraView::kChase;  ///< --camera chase|fixed|top|side
  std::string ghost_dir;                   ///< --ghost: a second run folder drawn translucent over the first
  bool hud = true;                         ///< false (--no-hud): the 3-D view alone, no text, no strip
};

/// The --camera names, in the order of CameraView.
inline constexpr std::pair<CameraView, const char*> kCameraNames[] = {{CameraView::kChase, "chase"},
                                                                      {CameraView::kFixed, "fixed"},
                                                                      {CameraView::kTop, "top"},
                                                                      {CameraView::kSide, "side"}};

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
