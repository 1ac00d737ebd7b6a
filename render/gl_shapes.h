#pragma once
// The few solids the renderer builds its pictures from (fixed-function OpenGL, immediate mode), and its colours.
// Every function draws in the current model-view frame; lengths in metres.

#include <Eigen/Core>

namespace xquad {

/// A colour, 0..1 per channel.
struct Rgb {
  float r, g, b;
};

// Okabe-Ito colours (told apart under the common colour-vision deficiencies) for the lines and arrows.
inline constexpr Rgb kBlue{0.00f, 0.45f, 0.70f};        ///< roll error; counter-clockwise rotors
inline constexpr Rgb kVermillion{0.84f, 0.37f, 0.00f};  ///< pitch error
inline constexpr Rgb kOrange{0.90f, 0.62f, 0.00f};      ///< the disturbance force
inline constexpr Rgb kGreen{0.00f, 0.62f, 0.45f};       ///< the wind; clockwise rotors
inline constexpr Rgb kPurple{0.60f, 0.22f, 0.70f};      ///< the ghost run (a deeper purple: it is drawn translucent)

/// Sets the current colour.
void Color(const Rgb& c, float alpha = 1.0f);
/// One vertex or normal.
void Vertex(const Eigen::Vector3d& v);
void Normal(const Eigen::Vector3d& n);

/// A box from `a` to `b` (its long axis), `width` across and `height` along `up` [m].
void DrawBar(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& up, double width,
             double height);
/// A cylinder from `a` to `b`, or a cone with its tip at `b` when `cone` [m]; nothing when they coincide.
void DrawTube(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double radius, bool cone);
/// A sphere of `radius` at `center` [m].
void DrawSphere(const Eigen::Vector3d& center, double radius);
/// An arrow from `tail` to `head` (shaft of `radius`, a cone at the head) [m]; nothing when shorter than 1 mm.
void DrawArrow(const Eigen::Vector3d& tail, const Eigen::Vector3d& head, double radius);
/// A flat disc in the x-y plane of the current frame at `center`, filled at `fill_alpha` and with a solid rim.
void DrawDisc(const Eigen::Vector3d& center, double radius, const Rgb& color, float fill_alpha);

}  // namespace xquad
