// example_lqr: an LQR attitude controller added to xquad from outside, as a plug-in.
//
// Each axis is a double integrator, I·θ̈ = τ, with state (θ − θ_ref, ω). The LQR gain that minimises
// ∫ q_angle·e² + q_rate·ω² + r_torque·τ² dt solves the algebraic Riccati equation, which for a double integrator
// with input gain b = 1/I has the closed form
//   K_angle = sqrt(q_angle / r_torque),   K_rate = sqrt((2·sqrt(q_angle·r_torque)/b + q_rate) / r_torque),
// and τ = −K_angle·(θ − θ_ref) − K_rate·ω. Thrust is the weight (translation locked) or the weight over the tilt.
// The torques go through xquad's own mixer, so the controller works on any rotor layout.

#include <Eigen/Core>
#include <cmath>
#include <memory>

#include "control/controller.h"
#include "control/controller_registry.h"
#include "model/mixer.h"
#include "scenario/plugin.h"

namespace {

// `controller` keys of example_lqr (besides type and rate_Hz): the LQR weights, the same for the three axes.
struct LqrConfig {
  double q_angle = 1.0;     ///< weight on the angle error [1/rad²]
  double q_rate = 0.0;      ///< weight on the body rate [s²/rad²]
  double r_torque = 100.0;  ///< weight on the torque [1/(N m)²]

  template <class Self, class F>
  static void Fields(Self& s, F&& f) {
    f("q_angle", s.q_angle);
    f("q_rate", s.q_rate);
    f("r_torque", s.r_torque);
  }
};

class LqrController final : public xquad::Controller {
 public:
  LqrController(const xquad::ControllerContext& c, const LqrConfig& q) : context_(c), mixer_(c.airframe) {
    for (int i = 0; i < 3; ++i) {
      const double b = 1.0 / c.airframe.inertia_kgm2[static_cast<size_t>(i)];
      k_angle_[i] = std::sqrt(q.q_angle / q.r_torque);
      k_rate_[i] = std::sqrt((2.0 * std::sqrt(q.q_angle * q.r_torque) / b + q.q_rate) / q.r_torque);
    }
  }
  void Reset() override {}
  std::vector<std::string> signal_names() const override { return {"lqr_k_angle_roll_Nm_per_rad"}; }

  const xquad::ControlOutput& Update(const xquad::ControlInput& in) override {
    const xquad::Euler& a = in.measured.attitude;
    const xquad::Euler& r = in.reference.attitude;
    const Eigen::Vector3d e(a.roll_rad - r.roll_rad, a.pitch_rad - r.pitch_rad,
                            std::remainder(a.yaw_rad - r.yaw_rad, 2.0 * M_PI));
    out_.cmd.tau_B = -k_angle_.cwiseProduct(e) - k_rate_.cwiseProduct(in.measured.w_WB_B);
    const double weight_N = context_.airframe.mass_kg * context_.airframe.gravity_mps2;
    const double tilt = std::cos(a.roll_rad) * std::cos(a.pitch_rad);
    out_.cmd.u1_N = context_.altitude_hold ? weight_N / std::max(tilt, 0.5) : weight_N;
    const xquad::MixResult mix = mixer_.Mix(out_.cmd);
    out_.w_radps = mix.w_radps;
    out_.saturated = mix.saturated;
    out_.signal[0] = k_angle_.x();
    return out_;
  }

 private:
  xquad::ControllerContext context_;
  xquad::Mixer mixer_;
  Eigen::Vector3d k_angle_, k_rate_;  // [N m/rad], [N m s/rad]
  xquad::ControlOutput out_;
};

class LqrParams final : public xquad::ControllerParams {
 public:
  explicit LqrParams(const LqrConfig& c) : config_(c) {}
  xquad::Json ToJson() const override { return xquad::Encode(config_); }
  std::unique_ptr<xquad::Controller> Make(const xquad::ControllerContext& c) const override {
    return std::make_unique<LqrController>(c, config_);
  }

 private:
  LqrConfig config_;
};

xquad::ControllerRow LqrRow() {
  return {"example_lqr", "an LQR per axis (a plug-in: examples/custom_controller)",
          [] {
            std::vector<std::string> keys;
            xquad::CollectKeyPaths<LqrConfig>("", &keys);
            return keys;
          },
          [](const xquad::Decoder& d, const YAML::Node& n, const std::string& path,
             const xquad::Airframe&) -> std::shared_ptr<const xquad::ControllerParams> {
            LqrConfig c;
            d.Decode(n, path, c);
            if (!(c.q_angle > 0.0)) d.Fail(path + ".q_angle", "must be > 0");
            if (!(c.q_rate >= 0.0)) d.Fail(path + ".q_rate", "must be >= 0");
            if (!(c.r_torque > 0.0)) d.Fail(path + ".r_torque", "must be > 0");
            return std::make_shared<LqrParams>(c);
          }};
}

}  // namespace

XQUAD_PLUGIN(registrar) { registrar.AddController(LqrRow()); }
