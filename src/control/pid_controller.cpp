#include "control/pid_controller.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace xquad {
namespace {

// `controller` keys of pid.
struct PidConfig {
  PdGains gains;
  PidIntegral pid;

  template <class Self, class F>
  static void Fields(Self& s, F&& f) {
    PdGains::Fields(s.gains, f);
    f("pid", s.pid);
  }
};

class PidParams final : public ControllerParams {
 public:
  explicit PidParams(const PidConfig& c) : config_(c) {}
  Json ToJson() const override { return Encode(config_); }
  std::unique_ptr<Controller> Make(const ControllerContext& c) const override {
    return std::make_unique<PidController>(c, config_.gains, config_.pid);
  }

 private:
  PidConfig config_;
};

std::shared_ptr<const ControllerParams> Decode(const Decoder& d, const YAML::Node& n, const std::string& path,
                                               const Airframe&) {
  PidConfig c;
  d.Decode(n, path, c);
  const std::string at = JoinPath(path, "pid");
  for (double ki : c.pid.ki) {
    if (!(ki >= 0.0)) d.Fail(JoinPath(at, "ki"), fmt::format("each gain must be >= 0 (got {})", ki));
  }
  if (!(c.pid.i_limit_Nm > 0.0)) {
    d.Fail(JoinPath(at, "i_limit_Nm"), fmt::format("must be > 0 (got {})", c.pid.i_limit_Nm));
  }
  return std::make_shared<PidParams>(c);
}

}  // namespace

PidController::PidController(const ControllerContext& c, const PdGains& gains, const PidIntegral& integral)
    : context_(c), gains_(gains), integral_(integral), mixer_(c.airframe) {}

void PidController::Reset() {
  z_rad_s_.setZero();
  out_ = ControlOutput{};
}

const ControlOutput& PidController::Update(const ControlInput& in) {
  const Reference& r = in.reference;
  const Euler& m = in.measured.attitude;
  const Eigen::Vector3d e(r.attitude.roll_rad - m.roll_rad, r.attitude.pitch_rad - m.pitch_rad,
                          WrapAngle(r.attitude.yaw_rad - m.yaw_rad));
  // Conditional integration: out_.saturated is still the previous update's.
  const bool freeze = integral_.anti_windup == AntiWindup::kFreeze && out_.saturated;
  out_.cmd = PdWrench(gains_, context_.airframe, context_.altitude_hold, in.measured, r);
  for (int i = 0; i < 3; ++i) {
    const double ki = integral_.ki[static_cast<size_t>(i)];
    if (ki <= 0.0) continue;
    if (!freeze) {
      const double z_max = integral_.i_limit_Nm / ki;  // the clamp, in the integrator's own unit [rad s]
      z_rad_s_[i] = std::clamp(z_rad_s_[i] + e[i] * in.dt_s, -z_max, z_max);
    }
    out_.signal[static_cast<size_t>(i)] = ki * z_rad_s_[i];
    out_.cmd.tau_B[i] += ki * z_rad_s_[i];
  }
  const MixResult mix = mixer_.Mix(out_.cmd);
  out_.w_radps = mix.w_radps;
  out_.saturated = mix.saturated;
  return out_;
}

std::vector<std::string> PidController::signal_names() const { return {"i_x_Nm", "i_y_Nm", "i_z_Nm"}; }

ControllerRow PidControllerRow() {
  return {"pid",
          "PD plus integral per axis; integrator frozen while a rotor saturates (conditional integration, "
          "Astrom and Hagglund 2006)",
          [] {
            std::vector<std::string> keys;
            CollectKeyPaths<PidConfig>("", &keys);
            return keys;
          },
          Decode};
}

}  // namespace xquad
