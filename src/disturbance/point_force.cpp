#include "disturbance/point_force.h"

namespace xquad {
namespace {

class PointForceParams final : public DisturbanceParams {
 public:
  explicit PointForceParams(const PointForceConfig& c) : config_(c) {}
  Json ToJson() const override { return Encode(config_); }
  std::unique_ptr<LoadSource> Make(const DisturbanceContext&) const override {
    return std::make_unique<PointForceSource>(config_);
  }

 private:
  PointForceConfig config_;
};

}  // namespace

double PointForceN(const PointForceConfig& c, double t_s) {
  return WaveformValue(c.waveform, c.amplitude_N, c.frequency_Hz, c.start_s, c.length_s, t_s);
}

void PointForceSource::AddLoads(const DisturbanceInput& in, Loads* loads, double* channels) {
  const double dis_N = PointForceN(config_, in.t_s);
  loads->AddForce({Eigen::Vector3d(0.0, 0.0, -dis_N), config_.frame,
                   Eigen::Vector3d(config_.offset_m[0], config_.offset_m[1], 0.0)});
  channels[0] = dis_N;
}

PointForceConfig DecodePointForce(const Decoder& d, const YAML::Node& n, const std::string& path) {
  PointForceConfig c;
  d.Decode(n, path, c);
  if (!(c.frequency_Hz >= 0.0))
    d.Fail(JoinPath(path, "frequency_Hz"), fmt::format("must be >= 0 (got {})", c.frequency_Hz));
  if (!(c.length_s >= 0.0)) d.Fail(JoinPath(path, "length_s"), fmt::format("must be >= 0 (got {})", c.length_s));
  return c;
}

std::shared_ptr<const DisturbanceParams> MakePointForceParams(const PointForceConfig& c) {
  return std::make_shared<PointForceParams>(c);
}

DisturbanceRow PointForceRow() {
  return {
      "point_force", "a force Dis(t) along -z of the world or body frame at a body point (the paper's load)",
      [](const Decoder& d, const YAML::Node& n, const std::string& path) -> std::shared_ptr<const DisturbanceParams> {
        return MakePointForceParams(DecodePointForce(d, n, path));
      }};
}

}  // namespace xquad
