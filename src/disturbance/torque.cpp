#include "disturbance/torque.h"

#include <cmath>

namespace xquad {
namespace {

class TorqueParams final : public DisturbanceParams {
 public:
  explicit TorqueParams(const TorqueConfig& c) : config_(c) {}
  Json ToJson() const override { return Encode(config_); }
  std::unique_ptr<LoadSource> Make(const DisturbanceContext&) const override {
    return std::make_unique<TorqueSource>(config_);
  }

 private:
  TorqueConfig config_;
};

std::shared_ptr<const DisturbanceParams> Decode(const Decoder& d, const YAML::Node& n, const std::string& path) {
  TorqueConfig c;
  d.Decode(n, path, c);
  if (!(c.frequency_Hz >= 0.0))
    d.Fail(JoinPath(path, "frequency_Hz"), fmt::format("must be >= 0 (got {})", c.frequency_Hz));
  if (!(c.length_s >= 0.0)) d.Fail(JoinPath(path, "length_s"), fmt::format("must be >= 0 (got {})", c.length_s));
  const double norm = std::sqrt(c.axis[0] * c.axis[0] + c.axis[1] * c.axis[1] + c.axis[2] * c.axis[2]);
  // A unit vector to rounding of the digits a user writes (1e-9 admits [0.7071067812, 0.7071067812, 0]).
  if (std::abs(norm - 1.0) > 1e-9)
    d.Fail(JoinPath(path, "axis"), fmt::format("must be a unit vector (|axis| = {})", norm));
  return std::make_shared<TorqueParams>(c);
}

}  // namespace

void TorqueSource::AddLoads(const DisturbanceInput& in, Loads* loads, double* channels) {
  const double dis_Nm = WaveformValue(config_.waveform, config_.amplitude_Nm, config_.frequency_Hz, config_.start_s,
                                      config_.length_s, in.t_s);
  loads->AddTorque({dis_Nm * Eigen::Vector3d(config_.axis[0], config_.axis[1], config_.axis[2]), config_.frame});
  channels[0] = dis_Nm;
}

DisturbanceRow TorqueRow() {
  return {"torque", "a pure torque Dis(t) about a body- or world-fixed axis, with the point force's waveforms", Decode};
}

}  // namespace xquad
