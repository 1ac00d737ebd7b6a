#pragma once
// `type: point_force` — a force Dis(t) along −z of the world (like the weight of a mass) or of the body, at a
// body point (paper section III.A, eqs. 14-15: 0.2 N at (Loxe, Loye) = (0, 0.19 m)). The plants take r × F.
// Logs dist_N, the signed Dis(t). The old single `disturbance:` map is shorthand for one of these.

#include <array>

#include "disturbance/disturbance_registry.h"
#include "disturbance/waveform.h"
#include "model/loads.h"

namespace xquad {

/// Config of a point force (paper Table 1 by default, waveform none).
struct PointForceConfig {
  Waveform waveform = Waveform::kNone;
  double amplitude_N = 0.2;                    ///< A [N]
  double frequency_Hz = 0.4;                   ///< f of sine, sawtooth, square [Hz]
  std::array<double, 2> offset_m{0.0, 0.190};  ///< (Loxe, Loye), body frame [m]
  ForceFrame frame = ForceFrame::kWorld;       ///< the force is along −z of this frame
  double start_s = 0.0;                        ///< pulse start [s]
  double length_s = 1.0;                       ///< pulse length [s]

  template <class Self, class F>
  static void Fields(Self& s, F&& f) {
    f("waveform", s.waveform);
    f("amplitude_N", s.amplitude_N);
    f("frequency_Hz", s.frequency_Hz);
    f("offset_m", s.offset_m);
    f("frame", s.frame);
    f("start_s", s.start_s);
    f("length_s", s.length_s);
  }
};

/// Dis(t) [N] of a point force.
double PointForceN(const PointForceConfig& c, double t_s);

class PointForceSource final : public LoadSource {
 public:
  explicit PointForceSource(const PointForceConfig& c) : config_(c) {}
  std::vector<std::string> channel_names() const override { return {"dist_N"}; }
  void AddLoads(const DisturbanceInput& in, Loads* loads, double* channels) override;

 private:
  PointForceConfig config_;
};

/// Decodes a point force's map (also the shorthand `disturbance:`); errors located by `d`.
PointForceConfig DecodePointForce(const Decoder& d, const YAML::Node& n, const std::string& path);

/// The params of a decoded point force, as its registry row makes them.
std::shared_ptr<const DisturbanceParams> MakePointForceParams(const PointForceConfig& c);

/// The registry row of `point_force`.
DisturbanceRow PointForceRow();

}  // namespace xquad
