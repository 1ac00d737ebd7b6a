#include "render/hud_text.h"

#include <fmt/format.h>

#include <Eigen/Geometry>
#include <cmath>

namespace xquad {

namespace {

constexpr double kRadToDeg = 180.0 / 3.14159265358979323846;

std::string Angle(const char* name, double rad) {
  if (std::abs(rad) < 5e-4) rad = 0.0;  // no "-0.000": below half the last digit shown
  return fmt::format("{:<5} {:+.3f} rad ({:+.1f}\u00b0)", name, rad, rad * kRadToDeg);
}

}  // namespace

HudText HudTextOf(const RunLog& log, size_t row, const RunLog* ghost) {
  const RenderPose& pose = log.poses[row];
  const RenderScene& scene = log.scene;
  HudText text;
  text.left = {fmt::format("t = {:.2f} s", log.t_s[row]), Angle("roll", pose.attitude.roll_rad),
               Angle("pitch", pose.attitude.pitch_rad), Angle("yaw", pose.attitude.yaw_rad)};
  if (scene.has_point_force)
    text.left.push_back(fmt::format("Dis   {:+.3f} N", std::abs(pose.dist_N) < 5e-4 ? 0.0 : pose.dist_N));
  if (scene.has_wind) {
    const Eigen::Vector3d& w = pose.wind_W_mps;
    text.left.push_back(fmt::format("wind  {:.2f} m/s ({:+.1f}, {:+.1f}, {:+.1f})", w.norm(), w.x(), w.y(), w.z()));
  }
  if (scene.has_payload) text.left.push_back(fmt::format("payload {:.3f} kg", pose.payload_kg));
  if (scene.has_slung) {
    // The rod's angle from the downward vertical, from where the joint and the sphere are (slung_angle_rad's).
    const Eigen::Vector3d p_BA_B(scene.slung_attach_m[0], scene.slung_attach_m[1], scene.slung_attach_m[2]);
    const Eigen::Vector3d rod_W = pose.p_BS_W - QuaternionFromEuler(pose.attitude).toRotationMatrix() * p_BA_B;
    const double angle_rad = std::atan2(rod_W.head<2>().norm(), -rod_W.z());
    text.left.push_back(fmt::format("slung {:.3f} rad ({:.1f}\u00b0) from vertical", angle_rad, angle_rad * kRadToDeg));
  }
  text.right = {log.controller, log.plant + " plant",
                fmt::format("x y z  {:+.2f} {:+.2f} {:+.2f} m", pose.p_W.x(), pose.p_W.y(), pose.p_W.z())};
  if (ghost != nullptr)
    text.right.push_back(fmt::format("ghost (purple): {}, {} plant", ghost->controller, ghost->plant));
  if (scene.has_point_force) text.bottom = fmt::format("force arrow {:g} m per N", scene.arrow_m_per_N);
  if (scene.has_wind) {
    text.bottom += fmt::format("{}wind arrow {:g} m per m/s", text.bottom.empty() ? "" : ", ", scene.wind_m_per_mps);
  }
  return text;
}

}  // namespace xquad
