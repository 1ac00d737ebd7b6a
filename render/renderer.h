#pragma once
// Off-screen drawing of a multirotor from a logged pose (OSMesa, fixed-function OpenGL). The renderer sees
// only logged states (RenderPose), never a plant.

#include <Eigen/Core>
#include <array>
#include <memory>
#include <vector>

#include "model/attitude.h"
#include "render/image.h"

namespace xquad {

/// One rotor as drawn: where its hub is and which way it spins.
struct RenderRotor {
  Eigen::Vector3d p_BR_B = Eigen::Vector3d::Zero();  ///< hub position, body frame FLU [m]
  bool ccw = true;                                   ///< counter-clockwise seen from above (else clockwise)
};

/// The x4 layout's rotors on arms of `arm_m` [m], in the airframe's order (rotor 1 front-left, counter-clockwise).
std::vector<RenderRotor> X4RenderRotors(double arm_m);

/// What does not change during a run: the airframe's rotors and where and how the disturbance acts.
struct RenderScene {
  std::vector<RenderRotor> rotors = X4RenderRotors(0.27);  ///< in log order: rotor i's speed is w{i+1}_radps
  bool has_point_force = true;                             ///< false: no disturbance arrow, marker or HUD bar
  std::array<double, 2> offset_m{0.0, 0.19};               ///< disturbance point (x, y) in the body frame [m]
  bool force_in_body_frame = false;                        ///< the force is along -z of the body (else of the world)
  double arrow_m_per_N = 1.0;                              ///< disturbance arrow length per newton [m/N]
  double hover_radps = 0.0;  ///< HUD rotor bars are full at 2x this [rad/s]; 0: no rotor bars
};

/// One logged state, as read from timeseries.csv.
struct RenderPose {
  Euler attitude;                                 ///< ZYX Euler angles, R_WB = Rz Ry Rx
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();  ///< body position, world frame ENU-like, z up [m]
  std::vector<double> w_radps;                    ///< rotor speeds, one per scene rotor [rad/s]
  double dist_N = 0.0;                            ///< Dis(t): the force is (0, 0, -Dis) in its frame [N]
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
