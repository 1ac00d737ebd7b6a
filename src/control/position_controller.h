#pragma once
// `controller.type: position` — a cascaded position loop around any attitude controller (`controller.inner`,
// any other registered type): PD on the position error gives a desired world acceleration
//   a = kp·(p_ref − p) − kd·v   (per axis x, y, z),
// turned into the roll and pitch that tilt the thrust toward it (yaw from the reference) and the collective
// thrust m·(g + a_z)/(cos roll cos pitch); the inner controller then tracks that attitude with that thrust.
// Needs physics.translation: free.

#include <memory>
#include <string>
#include <vector>

#include "control/controller.h"
#include "control/controller_registry.h"
#include "control/pd.h"

namespace xquad {

/// `controller.position`: the outer loop's gains, as accelerations per metre and per metre per second.
struct PositionGains {
  /// x and y: kp [1/s²], kd [1/s]; ω_n = 0.5 rad/s, ζ = 1 (a sixth of the attitude loop's 2.8 rad/s).
  AxisGains x{0.25, 1.0};
  AxisGains y{0.25, 1.0};
  AxisGains z{4.0, 4.0};       ///< ω_n = 2 rad/s, ζ = 1 (the altitude hold's)
  double max_tilt_rad = 0.35;  ///< largest roll or pitch it asks for [rad]

  template <class Self, class F>
  static void Fields(Self& s, F&& f) {
    f("x", s.x);
    f("y", s.y);
    f("z", s.z);
    f("max_tilt_rad", s.max_tilt_rad);
  }
};

/// The attitude and thrust that produce world acceleration a_W (z up) at yaw `yaw_rad`, for mass m under
/// gravity g, tilt clamped to ±max_tilt_rad; the thrust leaves the tilt compensation to the caller.
struct AttitudeThrust {
  double roll_rad = 0.0, pitch_rad = 0.0;
  double lift_N = 0.0;  ///< m·(g + a_z), the vertical force wanted [N]
};
AttitudeThrust AttitudeForAcceleration(const Eigen::Vector3d& a_W, double yaw_rad, double mass_kg, double gravity_mps2,
                                       double max_tilt_rad);

class PositionController final : public Controller {
 public:
  PositionController(const ControllerContext& c, const PositionGains& gains, std::unique_ptr<Controller> inner);
  void Reset() override { inner_->Reset(); }
  const ControlOutput& Update(const ControlInput& in) override;
  /// The inner controller's signals, then roll_des_rad, pitch_des_rad.
  std::vector<std::string> signal_names() const override;
  bool estimates_disturbance_torque() const override { return inner_->estimates_disturbance_torque(); }

 private:
  ControllerContext context_;
  PositionGains gains_;
  std::unique_ptr<Controller> inner_;
  size_t inner_signals_ = 0;
  ControlOutput out_;
};

/// The registry row of `position`.
ControllerRow PositionControllerRow();

}  // namespace xquad
