#pragma once
// What a rendering is asked for: the options of `xquad render` and `xquad run --render`, and the camera views they
// name. Plain data: the command line reads it without the render layer (render_module.h).

#include <string>
#include <utility>

namespace xquad {

enum class CameraView {
  kChase,  ///< behind-left-above the airframe, moving with it (the default: a free flight stays in frame)
  kFixed,  ///< the same direction from the world origin, never moving (motion against a still background)
  kTop,    ///< straight down at the airframe, world +x at the top of the image, +y to the left
  kSide,   ///< from the world -y side, level, at the airframe: world +x to the right, z up
};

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

}  // namespace xquad
