#pragma once
// `type: torque` — a pure torque Dis(t)·axis about the centre of mass, in body or world axes, with the point
// force's waveforms. Logs dist_torque_Nm, the signed Dis(t).

#include <array>

#include "disturbance/disturbance_registry.h"
#include "disturbance/waveform.h"
#include "model/loads.h"

namespace xquad {

struct TorqueConfig {
  Waveform waveform = Waveform::kNone;
  double amplitude_Nm = 0.0;                  ///< A [N m]
  double frequency_Hz = 0.4;                  ///< f of sine, sawtooth, square [Hz]
  std::array<double, 3> axis{1.0, 0.0, 0.0};  ///< unit vector the torque is about, in `frame` [-]
  ForceFrame frame = ForceFrame::kBody;
  double start_s = 0.0;   ///< pulse start [s]
  double length_s = 1.0;  ///< pulse length [s]

  template <class Self, class F>
  static void Fields(Self& s, F&& f) {
    f("waveform", s.waveform);
    f("amplitude_Nm", s.amplitude_Nm);
    f("frequency_Hz", s.frequency_Hz);
    f("axis", s.axis);
    f("frame", s.frame);
    f("start_s", s.start_s);
    f("length_s", s.length_s);
  }
};

class TorqueSource final : public LoadSource {
 public:
  explicit TorqueSource(const TorqueConfig& c) : config_(c) {}
  std::vector<std::string> channel_names() const override { return {"dist_torque_Nm"}; }
  void AddLoads(const DisturbanceInput& in, Loads* loads, double* channels) override;

 private:
  TorqueConfig config_;
};

/// The registry row of `torque`.
DisturbanceRow TorqueRow();

}  // namespace xquad
