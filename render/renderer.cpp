#include "render/renderer.h"

#include <GL/gl.h>
#include <GL/osmesa.h>
#include <fmt/format.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "config/input_error.h"
#include "model/airframe.h"
#include "render/gl_shapes.h"
#include "render/hud.h"

namespace xquad {

namespace {

// Drawn at this many times the output size and box-filtered down: cheap anti-aliasing, same bytes every time.
constexpr int kSupersample = 2;
constexpr double kPi = 3.14159265358979323846;

constexpr Rgb kSky{0.88f, 0.91f, 0.95f};
constexpr Rgb kGround{0.78f, 0.80f, 0.78f};
constexpr Rgb kGrid{0.60f, 0.63f, 0.60f};
constexpr Rgb kHub{0.20f, 0.20f, 0.23f};
constexpr Rgb kFrontArm{0.90f, 0.12f, 0.08f};  // the arms on the body's +x side
constexpr Rgb kRearArm{0.28f, 0.28f, 0.32f};
constexpr Rgb kCcwRotor{0.10f, 0.40f, 0.95f};  // counter-clockwise rotors (x4: 1 and 3)
constexpr Rgb kCwRotor{0.10f, 0.72f, 0.25f};   // clockwise rotors (x4: 2 and 4)
constexpr Rgb kTrail{0.15f, 0.15f, 0.20f};
constexpr Rgb kPayload{0.45f, 0.30f, 0.15f};  // a payload's box and a slung load's sphere
constexpr Rgb kRod{0.25f, 0.25f, 0.28f};
constexpr float kGhostAlpha = 0.55f;

// A ground grid of `half_m` around the point below `center_W`, its lines fixed in the world (every 0.25 m times
// a power of two), so a moving camera sees it slide by.
void DrawGround(const Eigen::Vector3d& center_W, double z_m, double half_m, double step_m) {
  glDisable(GL_LIGHTING);
  const double cx = std::round(center_W.x() / step_m) * step_m, cy = std::round(center_W.y() / step_m) * step_m;
  Color(kGround);
  glBegin(GL_QUADS);
  glVertex3d(cx - half_m, cy - half_m, z_m);
  glVertex3d(cx + half_m, cy - half_m, z_m);
  glVertex3d(cx + half_m, cy + half_m, z_m);
  glVertex3d(cx - half_m, cy + half_m, z_m);
  glEnd();
  // Lines drawn slightly above the ground so depth testing never hides them.
  Color(kGrid);
  glBegin(GL_LINES);
  const int n = static_cast<int>(std::lround(half_m / step_m));
  for (int i = -n; i <= n; ++i) {
    const double v = i * step_m;
    glVertex3d(cx + v, cy - half_m, z_m + 1e-3);
    glVertex3d(cx + v, cy + half_m, z_m + 1e-3);
    glVertex3d(cx - half_m, cy + v, z_m + 1e-3);
    glVertex3d(cx + half_m, cy + v, z_m + 1e-3);
  }
  glEnd();
}

// A soft dark ellipse under the body: where it is above the ground.
void DrawShadow(const Eigen::Vector3d& p_W, double radius, double z_m) {
  glDisable(GL_LIGHTING);
  glDepthMask(GL_FALSE);
  constexpr int kSegments = 32;
  glBegin(GL_TRIANGLE_FAN);
  glColor4f(0.0f, 0.0f, 0.0f, 0.25f);
  glVertex3d(p_W.x(), p_W.y(), z_m + 2e-3);
  glColor4f(0.0f, 0.0f, 0.0f, 0.0f);
  for (int k = 0; k <= kSegments; ++k) {
    const double ang = 2.0 * kPi * k / kSegments;
    glVertex3d(p_W.x() + radius * std::cos(ang), p_W.y() + radius * std::sin(ang), z_m + 2e-3);
  }
  glEnd();
  glDepthMask(GL_TRUE);
}

// The path flown so far, fading towards its start.
void DrawTrail(const std::vector<Eigen::Vector3d>& trail_W, const Rgb& color, float alpha) {
  if (trail_W.size() < 2) return;
  glDisable(GL_LIGHTING);
  glDepthMask(GL_FALSE);
  glBegin(GL_LINE_STRIP);
  const double n = static_cast<double>(trail_W.size() - 1);
  for (size_t i = 0; i < trail_W.size(); ++i) {
    Color(color, alpha * static_cast<float>(0.15 + 0.85 * static_cast<double>(i) / n));
    Vertex(trail_W[i]);
  }
  glEnd();
  glDepthMask(GL_TRUE);
}

// Farthest hub from the centre, in the body's x-y plane [m]: the airframe's size for the shadow and discs.
double SpanM(const RenderScene& scene) {
  double span = 0.0;
  for (const RenderRotor& r : scene.rotors) span = std::max(span, std::hypot(r.p_BR_B.x(), r.p_BR_B.y()));
  return span;
}

// Rotor disc radius [m]: at most 0.12 m and 0.65 of the span, and discs of neighbouring hubs do not overlap.
double DiscRadiusM(const RenderScene& scene) {
  double r = std::min(0.12, 0.65 * SpanM(scene));
  for (size_t i = 0; i < scene.rotors.size(); ++i) {
    for (size_t j = i + 1; j < scene.rotors.size(); ++j) {
      r = std::min(r, 0.45 * (scene.rotors[i].p_BR_B - scene.rotors[j].p_BR_B).head<2>().norm());
    }
  }
  return r;
}

// Body-frame drawing: hub, arms, rotor discs, the payload. The model-view matrix already holds the body's
// pose. A ghost is drawn in one translucent colour.
void DrawBody(const RenderScene& scene, const RenderPose& pose, bool ghost) {
  const auto paint = [&](const Rgb& c) { Color(ghost ? kPurple : c, ghost ? kGhostAlpha : 1.0f); };
  const Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
  glEnable(GL_LIGHTING);
  paint(kHub);
  DrawBar(Eigen::Vector3d(-0.045, 0, 0), Eigen::Vector3d(0.045, 0, 0), up, 0.09, 0.035);
  for (const RenderRotor& r : scene.rotors) {
    const Eigen::Vector3d& tip = r.p_BR_B;
    // Arms ahead of the centre are red (a plus frame's side arms, at x = 0 up to rounding, are not).
    paint(tip.x() > 1e-9 ? kFrontArm : kRearArm);
    if (tip.head<2>().norm() > 1e-6) DrawBar(Eigen::Vector3d::Zero(), tip, up, 0.022, 0.016);
    paint(kHub);
    DrawTube(tip - Eigen::Vector3d(0, 0, 0.012), tip + Eigen::Vector3d(0, 0, 0.03), 0.016, false);  // motor
  }
  if (scene.has_payload && pose.payload_kg > 0.0) {
    const Eigen::Vector3d p(scene.payload_offset_m[0], scene.payload_offset_m[1], scene.payload_offset_m[2]);
    paint(kPayload);
    DrawBar(p - Eigen::Vector3d(0.03, 0, 0), p + Eigen::Vector3d(0.03, 0, 0), up, 0.06, 0.06);
  }
  glDisable(GL_LIGHTING);
  glDepthMask(GL_FALSE);  // translucent discs last, not hiding each other
  const double disc_r = DiscRadiusM(scene);
  for (const RenderRotor& r : scene.rotors) {
    const Rgb& c = ghost ? kPurple : (r.ccw ? kCcwRotor : kCwRotor);
    DrawDisc(r.p_BR_B + Eigen::Vector3d(0, 0, 0.032), disc_r, c, ghost ? 0.25f : 0.55f);
  }
  glDepthMask(GL_TRUE);
}

// The airframe at its pose.
void DrawAirframe(const RenderScene& scene, const RenderPose& pose, bool ghost) {
  Eigen::Matrix4d T_WB = Eigen::Matrix4d::Identity();
  T_WB.block<3, 3>(0, 0) = QuaternionFromEuler(pose.attitude).toRotationMatrix();
  T_WB.block<3, 1>(0, 3) = pose.p_W;
  glPushMatrix();
  glMultMatrixd(T_WB.data());
  DrawBody(scene, pose, ghost);
  glPopMatrix();
}

// A slung load: its rod from the joint on the airframe to the sphere's centre, and the sphere.
void DrawSlung(const RenderScene& scene, const RenderPose& pose, bool ghost) {
  const Eigen::Vector3d joint_W = SlungJoint_W(scene, pose), sphere_W = pose.p_W + pose.p_BS_W;
  const auto paint = [&](const Rgb& c) { Color(ghost ? kPurple : c, ghost ? kGhostAlpha : 1.0f); };
  glEnable(GL_LIGHTING);
  paint(kRod);
  DrawTube(joint_W, sphere_W, 0.004, false);
  paint(kPayload);
  DrawSphere(sphere_W, scene.slung_radius_m);
}

// The disturbance: an arrow along the force whose head touches the point it acts on, and the point itself.
void DrawDisturbance(const RenderScene& scene, const RenderPose& pose, const Eigen::Matrix3d& R_WB) {
  const Eigen::Vector3d point_W = pose.p_W + R_WB * Eigen::Vector3d(scene.offset_m[0], scene.offset_m[1], 0.02);
  const Eigen::Vector3d down = scene.force_in_body_frame ? Eigen::Vector3d(-R_WB.col(2)) : -Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d arrow = down * (pose.dist_N * scene.arrow_m_per_N);
  glEnable(GL_LIGHTING);
  Color(kOrange);
  DrawArrow(point_W - arrow, point_W, 0.008);
  DrawBar(point_W - Eigen::Vector3d(0.012, 0, 0), point_W + Eigen::Vector3d(0.012, 0, 0), Eigen::Vector3d::UnitZ(),
          0.024, 0.024);
}

// The wind at the centre of mass: an arrow along it, centred 0.32 m above the airframe.
void DrawWind(const RenderScene& scene, const RenderPose& pose) {
  const Eigen::Vector3d center = pose.p_W + Eigen::Vector3d(0, 0, 0.32);
  const Eigen::Vector3d half = 0.5 * scene.wind_m_per_mps * pose.wind_W_mps;
  glEnable(GL_LIGHTING);
  Color(kGreen);
  DrawArrow(center - half, center + half, 0.007);
}

}  // namespace

Eigen::Vector3d SlungJoint_W(const RenderScene& scene, const RenderPose& pose) {
  const Eigen::Matrix3d R_WB = QuaternionFromEuler(pose.attitude).toRotationMatrix();
  const Eigen::Vector3d p_BA_B(scene.slung_attach_m[0], scene.slung_attach_m[1], scene.slung_attach_m[2]);
  return pose.p_W + R_WB * p_BA_B;
}

CameraAim AimOf(const RenderScene& scene, const RenderPose& pose, const FrameExtras& extras) {
  // At its usual distance the view is about 1 m across: `zoom` keeps a ghost inside ~60% of it.
  CameraAim aim{pose.p_W, 1.0};
  if (extras.frame_both && extras.ghost_pose != nullptr) {
    aim.target_W = 0.5 * (pose.p_W + extras.ghost_pose->p_W);
    aim.zoom = std::max(1.0, (pose.p_W - extras.ghost_pose->p_W).norm() / 0.6);
  }
  const double reach_m = std::max(
      scene.has_slung ? scene.slung_reach_m : 0.0,
      extras.ghost_scene != nullptr && extras.ghost_scene->has_slung ? extras.ghost_scene->slung_reach_m : 0.0);
  // A slung load: its reach inside ~40% of the view, the aim lowered by 0.3 of it, which centres airframe and
  // sphere in a chase view from above (the nearer airframe looks the larger) and keeps the airframe clear of the HUD.
  if (reach_m > 0.0) {
    aim.target_W.z() -= 0.3 * reach_m;
    aim.zoom = std::max(aim.zoom, reach_m / 0.4);
  }
  return aim;
}

struct Renderer::Context {
  OSMesaContext osmesa = nullptr;
  std::vector<GLubyte> buffer;  // RGBA, rows bottom-up (OSMesa's default)
};

Renderer::Renderer(int width, int height, bool text)
    : width_(width), height_(height), ctx_(std::make_unique<Context>()) {
  if (width <= 0 || height <= 0) throw std::runtime_error(fmt::format("renderer: bad size {}x{}", width, height));
  // The font first: a missing font fails before any GL work.
  if (text) font_ = std::make_unique<FontAtlas>(FindHudFont(), HudFontPixels(height));
  ctx_->osmesa = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr);
  if (ctx_->osmesa == nullptr)
    throw EnvironmentError("OSMesa: cannot create an off-screen OpenGL context (Debian: apt-get install libosmesa6)");
  const int bw = width * kSupersample, bh = height * kSupersample;
  ctx_->buffer.assign(static_cast<size_t>(bw) * bh * 4, 0);
  if (!OSMesaMakeCurrent(ctx_->osmesa, ctx_->buffer.data(), GL_UNSIGNED_BYTE, bw, bh)) {
    OSMesaDestroyContext(ctx_->osmesa);
    throw EnvironmentError(fmt::format("OSMesa: cannot make a {}x{} buffer current (out of memory?)", bw, bh));
  }
}

Renderer::~Renderer() {
  if (ctx_->osmesa != nullptr) OSMesaDestroyContext(ctx_->osmesa);
}

int Renderer::ViewHeight(const FrameExtras& extras) const {
  return extras.hud && !extras.strip.empty() ? height_ - StripHeight(height_) : height_;
}

Image Renderer::Render(const RenderScene& scene, const RenderPose& pose, CameraView view, const FrameExtras& extras) {
  const int bw = width_ * kSupersample, bh = height_ * kSupersample;
  const int view_h = ViewHeight(extras), strip_h = height_ - view_h;
  OSMesaMakeCurrent(ctx_->osmesa, ctx_->buffer.data(), GL_UNSIGNED_BYTE, bw, bh);
  glViewport(0, 0, bw, bh);
  glClearColor(kSky.r, kSky.g, kSky.b, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  // The 3-D view above the strip (GL counts rows from the bottom).
  glViewport(0, strip_h * kSupersample, bw, view_h * kSupersample);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glEnable(GL_NORMALIZE);
  glEnable(GL_COLOR_MATERIAL);
  glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
  glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
  glShadeModel(GL_SMOOTH);
  glLineWidth(static_cast<float>(kSupersample));

  const CameraAim aim = AimOf(scene, pose, extras);
  const Eigen::Vector3d& target_W = aim.target_W;
  const double zoom = aim.zoom;
  const CameraMatrices cam = CameraFor(view, target_W, static_cast<double>(width_) / view_h, zoom);
  glMatrixMode(GL_PROJECTION);
  glLoadMatrixd(cam.projection.data());
  glMatrixMode(GL_MODELVIEW);
  glLoadMatrixd(cam.view.data());

  // A directional light in world coordinates (set after the camera), from above, front-right.
  const GLfloat light_dir[4] = {0.35f, -0.45f, 1.0f, 0.0f};
  const GLfloat ambient[4] = {0.40f, 0.40f, 0.40f, 1.0f};
  const GLfloat diffuse[4] = {0.70f, 0.70f, 0.70f, 1.0f};
  glEnable(GL_LIGHT0);
  glLightfv(GL_LIGHT0, GL_POSITION, light_dir);
  glLightfv(GL_LIGHT0, GL_AMBIENT, ambient);
  glLightfv(GL_LIGHT0, GL_DIFFUSE, diffuse);

  // The fixed camera's ground stays at the origin; the others' moves with the airframe (its lines do not).
  const double grid_m = 0.25 * std::exp2(std::ceil(std::log2(zoom)));
  DrawGround(view == CameraView::kFixed ? Eigen::Vector3d::Zero() : target_W, scene.ground_z_m,
             view == CameraView::kFixed ? 3.0 : 6.0 * zoom, grid_m);
  DrawShadow(pose.p_W, 0.55 * SpanM(scene) + 0.12, scene.ground_z_m);
  glLineWidth(1.5f * kSupersample);
  DrawTrail(extras.ghost_trail_W, kPurple, 0.7f);
  DrawTrail(extras.trail_W, kTrail, 0.8f);
  glLineWidth(static_cast<float>(kSupersample));

  const Eigen::Matrix3d R_WB = QuaternionFromEuler(pose.attitude).toRotationMatrix();
  if (scene.has_point_force) DrawDisturbance(scene, pose, R_WB);
  if (scene.has_wind) DrawWind(scene, pose);
  DrawAirframe(scene, pose, false);
  if (scene.has_slung) DrawSlung(scene, pose, false);
  if (extras.ghost_scene != nullptr && extras.ghost_pose != nullptr) {
    glClear(GL_DEPTH_BUFFER_BIT);  // over the first run: hidden only by its own nearer parts
    DrawAirframe(*extras.ghost_scene, *extras.ghost_pose, true);
    if (extras.ghost_scene->has_slung) DrawSlung(*extras.ghost_scene, *extras.ghost_pose, true);
  }

  if (extras.hud) {
    DrawHudBars(scene, pose, bw, view_h * kSupersample);
    glViewport(0, 0, bw, bh);
    if (strip_h > 0) DrawStrip(extras, width_, height_, kSupersample);
  }
  glFinish();

  // Box-filter down, flipping OSMesa's bottom-up rows to top-down.
  Image img;
  img.width = width_;
  img.height = height_;
  img.rgb.resize(static_cast<size_t>(width_) * height_ * 3);
  constexpr int kN = kSupersample * kSupersample;
  for (int y = 0; y < height_; ++y) {
    const int src_y0 = (height_ - 1 - y) * kSupersample;
    for (int x = 0; x < width_; ++x) {
      for (int c = 0; c < 3; ++c) {
        int sum = 0;
        for (int dy = 0; dy < kSupersample; ++dy) {
          const GLubyte* row = &ctx_->buffer[(static_cast<size_t>(src_y0 + dy) * bw + x * kSupersample) * 4];
          for (int dx = 0; dx < kSupersample; ++dx) sum += row[dx * 4 + c];
        }
        img.rgb[(static_cast<size_t>(y) * width_ + x) * 3 + c] = static_cast<uint8_t>((sum + kN / 2) / kN);
      }
    }
  }
  if (extras.hud && font_ != nullptr) DrawHudText(*font_, extras, view_h, &img);
  return img;
}

}  // namespace xquad
