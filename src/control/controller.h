#pragma once
// The controller interface: what a controller may read each update and what it commands. Plain data in and
// out; a controller knows nothing of any plant, disturbance or file format.

#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

#include "model/attitude.h"
#include "model/mixer.h"
#include "model/rotor_speeds.h"

namespace xquad {

/// What the sensors report (true state plus the gyro's bias and noise; the rest is exact).
struct Measurement {
  Euler attitude;                         ///< [rad]
  Eigen::Vector3d w_WB_B{0.0, 0.0, 0.0};  ///< body rates p, q, r [rad/s]
  Eigen::Vector3d p_WB_W{0.0, 0.0, 0.0};  ///< position of the centre of mass, world [m]
  Eigen::Vector3d v_WB_W{0.0, 0.0, 0.0};  ///< velocity, world [m/s]
};

/// The reference at one instant: attitude and position.
struct Reference {
  Euler attitude;                      ///< [rad]
  Eigen::Vector3d p_W{0.0, 0.0, 0.0};  ///< [m]
  /// Collective thrust an outer loop commands [N]; 0 = the controller's own (the weight, or the altitude hold).
  double thrust_N = 0.0;
};

/// Everything a controller may read at one update.
struct ControlInput {
  double t_s = 0.0;
  Measurement measured;
  Reference reference;
  RotorSpeeds w_applied_prev_radps;  ///< speeds the rotors applied over the previous step [rad/s]
  double dt_s = 0.0;                 ///< control period: time since the previous update [s]
};

/// The most named signals a controller may log.
inline constexpr int kMaxControlSignals = 16;

/// What one update commands.
struct ControlOutput {
  RotorSpeeds w_radps;     ///< rotor speed commands [rad/s]
  Wrench cmd;              ///< thrust [N] and body torques [N m] it asked the allocation for
  bool saturated = false;  ///< a command was clamped
  /// Estimated disturbance torque about body x and y [N m], for controllers that estimate one.
  Eigen::Vector2d tau_est_B{0.0, 0.0};
  std::array<double, kMaxControlSignals> signal{};  ///< values of signal_names(), in that order
};

/// A closed-loop attitude controller, updated at the control rate.
class Controller {
 public:
  virtual ~Controller() = default;
  /// Back to the state before the first update.
  virtual void Reset() = 0;
  /// One update.
  virtual const ControlOutput& Update(const ControlInput& in) = 0;
  /// Unit-suffixed names of the signals it logs (ControlOutput::signal), fixed at construction.
  virtual std::vector<std::string> signal_names() const { return {}; }
  /// Whether tau_est_B is an estimate (its error against the true disturbance torque is then a metric).
  virtual bool estimates_disturbance_torque() const { return false; }
};

}  // namespace xquad
