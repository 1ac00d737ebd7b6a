#pragma once
// Off-screen drawing of an x-quad from a logged pose (OSMesa, fixed-function OpenGL). The renderer sees
// only logged states (RenderPose), never a plant.

#include <Eigen/Core>
#include <array>
#include <memory>

#include "model/attitude.h"
#include "render/image.h"

namespace xquad {

/// What does not change during a run: the airframe's size and where and how the disturbance acts.
struct RenderScene {
  double arm_m = 0.27;                        ///< hub-to-rotor distance [m]
  std::array<double, 2> offset_m{0.0, 0.19};  ///< disturbance point (x, y) in the body frame [m]
  bool force_in_body_frame = false;           ///< the force is along -z of the body (else of the world)
  double arrow_m_per_N = 1.0;                 ///< disturbance arrow length per newton [m/N]
  double hover_radps = 0.0;                   ///< HUD rotor bars are full at 2x this; 0: no rotor bars
};

/// One logged state, as read from timeseries.csv.
struct RenderPose {
  Euler attitude;                                 ///< ZYX Euler angles, R_WB = Rz Ry Rx
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();  ///< body position, world frame ENU-like, z up [m]
  std::array<double, 4> w_radps{};                ///< rotor speeds
  double dist_N = 0.0;                            ///< Dis(t): the force is (0, 0, -Dis) in its frame
  double progress = -1.0;                         ///< 0..1 draws a HUD time bar; < 0 none
};

enum class CameraView {
  kChase,    ///< fixed, behind-left-above the origin, looking at it (video frames)
  kTopDown,  ///< straight down at the origin, body +x at the top of the image, +y to the left (tests)
};

/// An OSMesa context with its colour and depth buffers. One per thread at a time.
class Renderer {
 public:
  /// Throws std::runtime_error when OSMesa cannot make the context.
  Renderer(int width, int height);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  /// Draws the scene and returns the picture, rows top-down.
  Image Render(const RenderScene& scene, const RenderPose& pose, CameraView view = CameraView::kChase);

  int width() const { return width_; }
  int height() const { return height_; }

 private:
  struct Context;
  int width_;
  int height_;
  std::unique_ptr<Context> ctx_;
};

}  // namespace xquad
