#include "disturbance/slung.h"

#include <algorithm>
#include <cmath>

namespace xquad {
namespace {

class SlungParams final : public DisturbanceParams {
 public:
  explicit SlungParams(const SlungConfig& c) : config_(c) {}
  Json ToJson() const override { return Encode(config_); }
  std::unique_ptr<LoadSource> Make(const DisturbanceContext&) const override {
    return std::make_unique<SlungSource>(config_);
  }
  bool joins_body() const override { return true; }

 private:
  SlungConfig config_;
};

std::shared_ptr<const DisturbanceParams> Decode(const Decoder& d, const YAML::Node& n, const std::string& path) {
  SlungConfig c;
  d.Decode(n, path, c);
  auto positive = [&](double v, const char* key) {
    if (!(v > 0.0)) d.Fail(JoinPath(path, key), fmt::format("must be > 0 (got {})", v));
  };
  positive(c.mass_kg, "mass_kg");
  positive(c.radius_m, "radius_m");
  positive(c.rod_m, "rod_m");
  if (!(c.radius_m < c.rod_m))
    d.Fail(JoinPath(path, "radius_m"), fmt::format("must be less than rod_m = {} (got {})", c.rod_m, c.radius_m));
  if (!(std::abs(c.initial_angle_rad) < M_PI))
    d.Fail(JoinPath(path, "initial_angle_rad"), fmt::format("must lie in (-pi, pi) (got {})", c.initial_angle_rad));
  return std::make_shared<SlungParams>(c);
}

}  // namespace

ExtraBody SlungBody(const SlungConfig& c) {
  ExtraBody b;
  b.mass_kg = c.mass_kg;
  b.radius_m = c.radius_m;
  b.p_BA_B = Eigen::Vector3d(c.attach_m[0], c.attach_m[1], c.attach_m[2]);
  b.p_SA_S = Eigen::Vector3d(0.0, 0.0, c.rod_m);
  b.q_WS = Eigen::Quaterniond(Eigen::AngleAxisd(c.initial_angle_rad, Eigen::Vector3d::UnitX()));
  return b;
}

void SlungSource::AddLoads(const DisturbanceInput& in, Loads* /*loads*/, double* channels) {
  // The joint's force reaches the airframe through the plant's constraint; here only what is logged.
  const Eigen::Vector3d rod_W = in.body->p_WS_W - in.body->p_WA_W;  // from the joint to the sphere's centre
  const Eigen::Vector3d u_W = rod_W.normalized();
  channels[0] = std::acos(std::clamp(-u_W.z(), -1.0, 1.0));
  channels[1] = in.body->f_A_W.dot(u_W);  // a rod in tension pulls the airframe toward the sphere
  const Eigen::Vector3d p_BS_W = in.body->p_WS_W - in.state->p_WB_W;  // from B, as the log's x_m, y_m, z_m are
  for (int i = 0; i < 3; ++i) channels[2 + i] = p_BS_W[i];
}

DisturbanceRow SlungRow() {
  return {"slung",
          "a sphere on a rod from a body point: a second body on a ball joint (bullet plant, translation free)",
          Decode};
}

}  // namespace xquad
