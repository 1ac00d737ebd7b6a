#include "control/indi_controller.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace xquad {
namespace {

// `controller` keys of indi.
struct IndiControllerConfig {
  PdGains gains;
  IndiConfig indi;

  template <class Self, class F>
  static void Fields(Self& s, F&& f) {
    PdGains::Fields(s.gains, f);
    f("indi", s.indi);
  }
};

class IndiParams final : public ControllerParams {
 public:
  explicit IndiParams(const IndiControllerConfig& c) : config_(c) {}
  Json ToJson() const override { return Encode(config_); }
  std::unique_ptr<Controller> Make(const ControllerContext& c) const override {
    return std::make_unique<IndiController>(c, config_.gains, config_.indi);
  }

 private:
  IndiControllerConfig config_;
};

std::shared_ptr<const ControllerParams> Decode(const Decoder& d, const YAML::Node& n, const std::string& path,
                                               const Airframe& a) {
  IndiControllerConfig c;
  c.indi.tau_motor_s = a.tau_motor_s;  // the motor model defaults to the airframe's motor
  d.Decode(n, path, c);
  const std::string at = JoinPath(path, "indi");
  if (!(c.indi.filter_hz >= 0.0)) {
    d.Fail(JoinPath(at, "filter_hz"), fmt::format("must be >= 0 (got {})", c.indi.filter_hz));
  }
  if (!(c.indi.tau_motor_s >= 0.0)) {
    d.Fail(JoinPath(at, "tau_motor_s"), fmt::format("must be >= 0 (got {})", c.indi.tau_motor_s));
  }
  std::vector<Axis> seen;
  for (Axis axis : c.indi.axes) {
    if (std::find(seen.begin(), seen.end(), axis) != seen.end()) {
      d.Fail(JoinPath(at, "axes"), "an axis is listed twice");
    }
    seen.push_back(axis);
  }
  return std::make_shared<IndiParams>(c);
}

}  // namespace

IndiController::IndiController(const ControllerContext& c, const PdGains& gains, const IndiConfig& indi)
    : context_(c),
      gains_(gains),
      config_(indi),
      mixer_(c.airframe),
      inertia_(c.airframe.inertia_kgm2[0], c.airframe.inertia_kgm2[1], c.airframe.inertia_kgm2[2]),
      motor_alpha_(indi.tau_motor_s > 0.0 ? 1.0 - std::exp(-c.control_dt_s / indi.tau_motor_s) : 1.0),
      w_model_radps_(RotorCount(c.airframe), HoverSpeedRadps(c.airframe)),
      alpha_xy_(indi.filter_hz),
      alpha_z_(indi.filter_hz),
      tau_xy_(indi.filter_hz),
      tau_z_(indi.filter_hz) {
  for (Axis axis : indi.axes) on_[static_cast<int>(axis)] = true;
}

void IndiController::Reset() {
  w_model_radps_ = RotorSpeeds(RotorCount(context_.airframe), HoverSpeedRadps(context_.airframe));
  alpha_xy_ = LowPass(config_.filter_hz);
  alpha_z_ = LowPass(config_.filter_hz);
  tau_xy_ = LowPass(config_.filter_hz);
  tau_z_ = LowPass(config_.filter_hz);
  first_ = true;
  w_prev_B_.setZero();
  out_ = ControlOutput{};
}

const ControlOutput& IndiController::Update(const ControlInput& in) {
  // The PD torque is I·ν: the virtual angular acceleration times the model's inertia.
  out_.cmd = PdWrench(gains_, context_.airframe, context_.altitude_hold, in.measured, in.reference);
  const Eigen::Vector3d nu_radps2 = out_.cmd.tau_B.cwiseQuotient(inertia_);

  // Measured angular acceleration over the previous period (0 at the first update), and the torque of the
  // motor model's speeds (those it expects the rotors applied over that period), through the same filter.
  const Eigen::Vector3d& w_B = in.measured.w_WB_B;
  Eigen::Vector3d alpha{0.0, 0.0, 0.0};
  if (!first_) alpha = (w_B - w_prev_B_) / in.dt_s;
  first_ = false;
  w_prev_B_ = w_B;
  const Eigen::Vector3d tau_model_B = Allocate(mixer_.allocation(), w_model_radps_).tau_B;
  const Eigen::Vector2d& a_xy = alpha_xy_.Update(alpha.head<2>(), in.dt_s);
  const Eigen::Vector2d& a_z = alpha_z_.Update(Eigen::Vector2d(alpha.z(), 0.0), in.dt_s);
  const Eigen::Vector2d& t_xy = tau_xy_.Update(tau_model_B.head<2>(), in.dt_s);
  const Eigen::Vector2d& t_z = tau_z_.Update(Eigen::Vector2d(tau_model_B.z(), 0.0), in.dt_s);
  const Eigen::Vector3d alpha_f(a_xy.x(), a_xy.y(), a_z.x());
  const Eigen::Vector3d tau_f(t_xy.x(), t_xy.y(), t_z.x());

  // The increment on the filtered actuator torque.
  for (int i = 0; i < 3; ++i) {
    if (on_[i]) out_.cmd.tau_B[i] = tau_f[i] + inertia_[i] * (nu_radps2[i] - alpha_f[i]);
  }
  const Eigen::Vector3d tau_est_B = inertia_.cwiseProduct(alpha_f) - tau_f;
  out_.tau_est_B = tau_est_B.head<2>();

  const MixResult mix = mixer_.Mix(out_.cmd);
  out_.w_radps = mix.w_radps;
  out_.saturated = mix.saturated;
  // The motor model follows the commands over the coming period, as the actuators do.
  for (int i = 0; i < w_model_radps_.count; ++i)
    w_model_radps_[i] += motor_alpha_ * (out_.w_radps[i] - w_model_radps_[i]);

  for (int i = 0; i < 3; ++i) {
    out_.signal[static_cast<size_t>(i)] = nu_radps2[i];
    out_.signal[static_cast<size_t>(3 + i)] = tau_est_B[i];
  }
  return out_;
}

std::vector<std::string> IndiController::signal_names() const {
  return {"nu_x_radps2", "nu_y_radps2", "nu_z_radps2", "tau_est_x_Nm", "tau_est_y_Nm", "tau_est_z_Nm"};
}

ControllerRow IndiControllerRow() {
  return {"indi",
          "Incremental Nonlinear Dynamic Inversion (Smeur, Chu, de Croon 2016): filtered motor-model torque plus "
          "I (nu - LPF(alpha)), per axis in indi.axes",
          [] {
            std::vector<std::string> keys;
            CollectKeyPaths<IndiControllerConfig>("", &keys);
            return keys;
          },
          Decode};
}

}  // namespace xquad
