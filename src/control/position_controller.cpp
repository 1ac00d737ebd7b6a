#include "control/position_controller.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace xquad {
namespace {

// `controller` keys of position: the outer gains; `inner` is decoded by its own row.
struct PositionConfig {
  PositionGains position;

  template <class Self, class F>
  static void Fields(Self& s, F&& f) {
    f("position", s.position);
  }
};

class PositionParams final : public ControllerParams {
 public:
  PositionParams(const PositionConfig& c, std::string inner_type, std::shared_ptr<const ControllerParams> inner)
      : config_(c), inner_type_(std::move(inner_type)), inner_(std::move(inner)) {}
  Json ToJson() const override {
    Json j = Encode(config_);
    Json in = {{"type", inner_type_}};
    in.update(inner_->ToJson());
    j["inner"] = in;
    return j;
  }
  std::unique_ptr<Controller> Make(const ControllerContext& c) const override {
    return std::make_unique<PositionController>(c, config_.position, inner_->Make(c));
  }
  bool needs_free_translation() const override { return true; }

 private:
  PositionConfig config_;
  std::string inner_type_;
  std::shared_ptr<const ControllerParams> inner_;
};

std::shared_ptr<const ControllerParams> Decode(const Decoder& d, const YAML::Node& n, const std::string& path,
                                               const Airframe& a) {
  // The outer keys, with `inner` taken out (it is decoded below by its own row).
  YAML::Node outer = YAML::Clone(n);
  if (outer.IsMap()) outer.remove("inner");
  PositionConfig c;
  d.Decode(outer, path, c);
  const PositionGains& g = c.position;
  const std::string at = JoinPath(path, "position");
  for (const auto& [name, axis] : {std::pair<const char*, const AxisGains*>{"x", &g.x}, {"y", &g.y}, {"z", &g.z}}) {
    if (!(axis->kp >= 0.0))
      d.Fail(JoinPath(at, std::string(name) + ".kp"), fmt::format("must be >= 0 (got {})", axis->kp));
    if (!(axis->kd >= 0.0))
      d.Fail(JoinPath(at, std::string(name) + ".kd"), fmt::format("must be >= 0 (got {})", axis->kd));
  }
  if (!(g.max_tilt_rad > 0.0 && g.max_tilt_rad < M_PI / 2)) {
    d.Fail(JoinPath(at, "max_tilt_rad"), fmt::format("must lie in (0, pi/2) (got {})", g.max_tilt_rad));
  }

  const std::string inner_path = JoinPath(path, "inner");
  const YAML::Node none(YAML::NodeType::Map);
  const YAML::Node inner = n.IsMap() && n["inner"] && !n["inner"].IsNull() ? n["inner"] : none;
  if (!inner.IsMap()) d.Fail(inner_path, "expected a map with the inner controller's `type` and keys");
  std::string type = "pd";
  if (inner["type"]) d.Decode(inner["type"], JoinPath(inner_path, "type"), type);
  const ControllerRow* row = FindControllerType(type);
  if (row == nullptr || type == "position") {
    std::vector<std::string> names;
    for (const ControllerRow& r : ControllerTypes()) {
      if (std::string(r.type) != "position") names.emplace_back(r.type);
    }
    d.Fail(JoinPath(inner_path, "type"),
           fmt::format("the inner controller must be an attitude controller (one of {}; got '{}')",
                       fmt::join(names, ", "), type));
  }
  return std::make_shared<PositionParams>(c, type, DecodeController(d, inner, inner_path, *row, a, {"type"}));
}

}  // namespace

AttitudeThrust AttitudeForAcceleration(const Eigen::Vector3d& a_W, double yaw_rad, double mass_kg, double gravity_mps2,
                                       double max_tilt_rad) {
  // Thrust along body z = R e3 with R = Rz(yaw) Ry(pitch) Rx(roll): in the yaw-rotated frame its horizontal
  // parts over its vertical one are tan(pitch) forward and −tan(roll)/cos(pitch) to the left.
  const double c = std::cos(yaw_rad), s = std::sin(yaw_rad);
  const double a_fwd = c * a_W.x() + s * a_W.y();
  const double a_left = -s * a_W.x() + c * a_W.y();
  // Never ask for less than a fifth of the weight: the tilt would be undefined at zero lift.
  const double lift = std::max(gravity_mps2 + a_W.z(), 0.2 * gravity_mps2);
  AttitudeThrust out;
  out.pitch_rad = std::clamp(std::atan2(a_fwd, lift), -max_tilt_rad, max_tilt_rad);
  out.roll_rad = std::clamp(std::atan2(-a_left * std::cos(out.pitch_rad), lift), -max_tilt_rad, max_tilt_rad);
  out.lift_N = mass_kg * lift;
  return out;
}

PositionController::PositionController(const ControllerContext& c, const PositionGains& gains,
                                       std::unique_ptr<Controller> inner)
    : context_(c), gains_(gains), inner_(std::move(inner)), inner_signals_(inner_->signal_names().size()) {}

const ControlOutput& PositionController::Update(const ControlInput& in) {
  const Eigen::Vector3d e_W = in.reference.p_W - in.measured.p_WB_W;
  const Eigen::Vector3d& v_W = in.measured.v_WB_W;
  const Eigen::Vector3d a_W(gains_.x.kp * e_W.x() - gains_.x.kd * v_W.x(),
                            gains_.y.kp * e_W.y() - gains_.y.kd * v_W.y(),
                            gains_.z.kp * e_W.z() - gains_.z.kd * v_W.z());
  const AttitudeThrust at = AttitudeForAcceleration(a_W, in.reference.attitude.yaw_rad, context_.airframe.mass_kg,
                                                    context_.airframe.gravity_mps2, gains_.max_tilt_rad);
  ControlInput inner_in = in;
  inner_in.reference.attitude.roll_rad = at.roll_rad;
  inner_in.reference.attitude.pitch_rad = at.pitch_rad;
  const double tilt_cos = std::cos(in.measured.attitude.roll_rad) * std::cos(in.measured.attitude.pitch_rad);
  inner_in.reference.thrust_N = at.lift_N / std::max(tilt_cos, kMinTiltCos);
  out_ = inner_->Update(inner_in);
  if (inner_signals_ + 2 <= out_.signal.size()) {
    out_.signal[inner_signals_] = at.roll_rad;
    out_.signal[inner_signals_ + 1] = at.pitch_rad;
  }
  return out_;
}

std::vector<std::string> PositionController::signal_names() const {
  std::vector<std::string> names = inner_->signal_names();
  if (names.size() + 2 <= static_cast<size_t>(kMaxControlSignals)) {
    names.emplace_back("roll_des_rad");
    names.emplace_back("pitch_des_rad");
  }
  return names;
}

ControllerRow PositionControllerRow() {
  return {"position",
          "cascaded position loop (PD on position -> attitude and thrust) around controller.inner (any attitude "
          "type); needs physics.translation: free",
          [] {
            std::vector<std::string> keys;
            CollectKeyPaths<PositionConfig>("", &keys);
            keys.emplace_back("inner");
            return keys;
          },
          Decode};
}

}  // namespace xquad
