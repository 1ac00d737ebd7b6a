#pragma once
// Off-screen drawing of a multirotor from a logged pose (OSMesa, fixed-function OpenGL). The renderer sees
// only logged states (RenderPose), never a plant.

#include <Eigen/Core>
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "io/run_log.h"
#include "model/attitude.h"
#include "render/camera.h"
#include "render/font_atlas.h"
#include "render/image.h"

namespace xquad {

/// One line of the error strip: samples in time order, of which the first `count` are drawn.
struct StripLine {
  const std::vector<double>* t_s = nullptr;    ///< [s]
  const std::vector<double>* value = nullptr;  ///< [rad]
  size_t count = 0;
  int axis = 0;        ///< 0 roll (blue), 1 pitch (vermillion)
  bool ghost = false;  ///< the ghost run's: dashed
};

/// What a video frame shows besides the airframe: its trail, a ghost run, the HUD text and the error strip.
struct FrameExtras {
  std::vector<Eigen::Vector3d> trail_W;      ///< earlier positions, oldest first, world frame [m]
  const RenderScene* ghost_scene = nullptr;  ///< a second run drawn translucent over the first; null: none
  const RenderPose* ghost_pose = nullptr;
  std::vector<Eigen::Vector3d> ghost_trail_W;  ///< the ghost's earlier positions [m]
  bool frame_both = false;              ///< a following camera looks between the two runs, far enough back to show both
  bool hud = false;                     ///< the HUD: bars and text over the view, the strip under it
  std::vector<std::string> text_left;   ///< HUD lines at the top-left of the 3-D view
  std::vector<std::string> text_right;  ///< HUD lines at the top-right, right-aligned
  std::string text_bottom;              ///< one HUD line at the bottom of the 3-D view (the arrow scales)
  std::vector<StripLine> strip;         ///< the error strip's lines; empty: no strip
  double strip_t0_s = 0.0, strip_t1_s = 1.0;  ///< the strip's time axis [s]
  double strip_max_rad = 0.1;                 ///< the strip's error axis is ±this [rad]
  std::string strip_label;                    ///< the strip's title
};

/// Where a following camera aims [m, world] and how many times its usual distance back it stands (>= 1).
struct CameraAim {
  Eigen::Vector3d target_W;
  double zoom;
};

/// The aim of a frame: the airframe; between it and its ghost, backing off as they part; with a slung load (of
/// the run or its ghost), lower and farther back, so that airframe and sphere stay in view as it swings.
CameraAim AimOf(const RenderScene& scene, const RenderPose& pose, const FrameExtras& extras);

/// The slung load's joint on the airframe, world frame [m]: p_W + R_WB · slung_attach_m, at the pose's attitude.
Eigen::Vector3d SlungJoint_W(const RenderScene& scene, const RenderPose& pose);

/// An OSMesa context with its colour and depth buffers, and the HUD's font. One per thread at a time.
class Renderer {
 public:
  /// Throws std::runtime_error when OSMesa cannot make the context; with `text`, EnvironmentError when the HUD
  /// font is missing (FindHudFont).
  Renderer(int width, int height, bool text = false);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  /// Draws the scene and returns the picture, rows top-down.
  Image Render(const RenderScene& scene, const RenderPose& pose, CameraView view = CameraView::kChase) {
    return Render(scene, pose, view, FrameExtras{});
  }
  /// The same with a trail, a ghost, the HUD and the strip (text needs a Renderer made with `text`).
  Image Render(const RenderScene& scene, const RenderPose& pose, CameraView view, const FrameExtras& extras);

  /// The part of the image the 3-D view fills when `extras` has a strip: its height [px] from the top.
  int ViewHeight(const FrameExtras& extras) const;

  int width() const { return width_; }
  int height() const { return height_; }

 private:
  struct Context;
  int width_;
  int height_;
  std::unique_ptr<Context> ctx_;
  std::unique_ptr<FontAtlas> font_;
};

}  // namespace xquad
