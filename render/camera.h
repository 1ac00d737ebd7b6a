#pragma once
// Where the render camera stands and looks, for each view, as OpenGL matrices (column-major, world z up).

#include <Eigen/Core>

#include "render/render_options.h"  // CameraView

namespace xquad {

/// The two matrices of one view.
struct CameraMatrices {
  Eigen::Matrix4d projection;  ///< eye to clip
  Eigen::Matrix4d view;        ///< world to eye (GL's eye: -z forward, y up)
};

/// The camera of `view` looking at `p_W` [m] (world frame) from `zoom` (>= 1) times its usual distance, for an
/// image of aspect width/height. The fixed camera ignores both.
CameraMatrices CameraFor(CameraView view, const Eigen::Vector3d& p_W, double aspect, double zoom = 1.0);

/// Where world point `q_W` lands in an image of `width` x `height` [px, x right, y down from the top-left]; false
/// when behind the camera.
bool ProjectToPixel(const CameraMatrices& cam, const Eigen::Vector3d& q_W, int width, int height, double* x_px,
                    double* y_px);

}  // namespace xquad
