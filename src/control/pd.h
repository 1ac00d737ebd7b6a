#pragma once
// PD attitude control (paper section III, Table 2) and the altitude hold of free translation.

#include <Eigen/Core>

#include "control/controller.h"
#include "model/attitude.h"
#include "model/mixer.h"

namespace xquad {

/// Gains of one axis: τ = kp·(ref - angle) - kd·rate.
struct AxisGains {
  double kp = 0.0;  ///< [N m/rad] (altitude: [N/m])
  double kd = 0.0;  ///< [N m s/rad] (altitude: [N s/m])

  template <class Self, class F>
  static void Fields(Self& s, F&& f) {
    f("kp", s.kp);
    f("kd", s.kd);
  }
};

/// The PD gains of the four loops. Attitude: paper Table 2. Altitude (ours): ω_n = 2 rad/s, ζ = 1 for 1.05 kg.
struct PdGains {
  AxisGains roll{0.097, 0.036};
  AxisGains pitch{0.097, 0.036};
  AxisGains yaw{1.368e-4, 6.84e-5};
  AxisGains altitude{4.2, 4.2};

  template <class Self, class F>
  static void Fields(Self& s, F&& f) {
    f("roll", s.roll);
    f("pitch", s.pitch);
    f("yaw", s.yaw);
    f("altitude", s.altitude);
  }
};

/// Body torques of PD on the error e = ref - measured, derivative on the body rate.
Eigen::Vector3d PdTorque(const PdGains& g, const Measurement& m, const Reference& r);

/// Smallest cos roll·cos pitch the altitude hold compensates for (60° of tilt: at most twice the thrust).
inline constexpr double kMinTiltCos = 0.5;

/// The wrench PD asks the mixer for: PdTorque and CollectiveThrustN of the controller's airframe model.
Wrench PdWrench(const PdGains& g, const Airframe& a, bool altitude_hold, const Measurement& m, const Reference& r);

/// Collective thrust: r.thrust_N when an outer loop sets it (> 0); else m g when translation is locked; with free
/// translation, the altitude hold (m g + kp (z_ref - z) - kd ż) / max(cos roll cos pitch, kMinTiltCos).
double CollectiveThrustN(const PdGains& g, double mass_kg, double gravity_mps2, bool altitude_hold,
                         const Measurement& m, const Reference& r);

}  // namespace xquad
