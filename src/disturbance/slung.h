#pragma once
// `type: slung` — a load on a rod: a small solid sphere (mass m, radius r, so that it has a finite inertia)
// joined by a ball joint to the point ℓ above its centre, that point held at a body point of the airframe. The
// plant simulates it as a second body on a point-to-point constraint (the Bullet plant only, translation free).
// Logs slung_angle_rad (the rod from the world's downward vertical), slung_tension_N (the joint's force on the
// airframe along the rod over the last step; 0 at t = 0) and slung_dx_m, slung_dy_m, slung_dz_m (the sphere's
// centre from the airframe's origin B, the logged x_m, y_m, z_m, in world axes: where the renderer draws it).

#include <array>

#include "disturbance/disturbance_registry.h"

namespace xquad {

struct SlungConfig {
  double mass_kg = 0.1;                           ///< m [kg], > 0
  double radius_m = 0.02;                         ///< r [m], > 0
  double rod_m = 0.5;                             ///< ℓ, joint to the sphere's centre [m], > 0
  std::array<double, 3> attach_m{0.0, 0.0, 0.0};  ///< the joint, body frame from the airframe's origin [m]
  double initial_angle_rad = 0.0;  ///< the rod's start, swung about the world x axis from hanging straight down [rad]

  template <class Self, class F>
  static void Fields(Self& s, F&& f) {
    f("mass_kg", s.mass_kg);
    f("radius_m", s.radius_m);
    f("rod_m", s.rod_m);
    f("attach_m", s.attach_m);
    f("initial_angle_rad", s.initial_angle_rad);
  }
};

/// The joined body a slung load asks the plant for.
ExtraBody SlungBody(const SlungConfig& c);

/// The slung entry at run time: asks the plant for its sphere and logs the rod's angle and tension and
/// where the sphere is.
class SlungSource final : public LoadSource {
 public:
  explicit SlungSource(const SlungConfig& c) : config_(c) {}
  std::vector<std::string> channel_names() const override {
    return {"slung_angle_rad", "slung_tension_N", "slung_dx_m", "slung_dy_m", "slung_dz_m"};
  }
  void AddLoads(const DisturbanceInput& in, Loads* loads, double* channels) override;
  std::optional<ExtraBody> body() const override { return SlungBody(config_); }

 private:
  SlungConfig config_;
};

/// The registry row of `slung`.
DisturbanceRow SlungRow();

}  // namespace xquad
