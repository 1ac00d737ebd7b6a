#pragma once
// The attitude controller: PD (paper eq. 18) with optional AFC (eqs. 19-23, or the torque form), mixed to
// rotor speeds. It sees measurements and the speeds the rotors applied; it knows nothing of any plant.

#include <Eigen/Core>
#include <utility>

#include "control/afc.h"
#include "control/pd.h"
#include "model/airframe.h"
#include "model/mixer.h"

namespace xquad {

enum class ControllerType { kPd, kPdAfc };
inline constexpr std::pair<ControllerType, const char*> kControllerTypeNames[] = {{ControllerType::kPd, "pd"},
                                                                                  {ControllerType::kPdAfc, "pd_afc"}};
constexpr const auto& EnumNames(ControllerType) { return kControllerTypeNames; }

/// `controller`: the loop's structure and gains (paper Table 2 by default).
struct ControllerConfig {
  ControllerType type = ControllerType::kPd;
  PdGains gains;
  double rate_Hz = 0.0;  ///< control rate [Hz]; 0 = every physics step; lower holds the output between updates
  AfcConfig afc;         ///< used when type is pd_afc

  template <class Self, class F>
  static void Fields(Self& s, F&& f) {
    f("type", s.type);
    f("roll", s.gains.roll);
    f("pitch", s.gains.pitch);
    f("yaw", s.gains.yaw);
    f("altitude", s.gains.altitude);
    f("rate_Hz", s.rate_Hz);
    f("afc", s.afc);
  }
};

/// What one control update commands.
struct ControlOutput {
  Wrench cmd;                             ///< thrust [N] and body torques [N m] given to the mixer
  RotorSpeeds w_radps{};                  ///< rotor speeds after mixing, AFC increments and clamps [rad/s]
  Eigen::Vector2d w_afc_radps{0.0, 0.0};  ///< paper-form AFC increment, roll and pitch [rad/s]; 0 otherwise
  Eigen::Vector2d tau_est_B{0.0, 0.0};    ///< AFC's estimated disturbance torque, x and y [N m]; 0 without AFC
  bool saturated = false;                 ///< a rotor speed was clamped
};

class AttitudeController {
 public:
  /// `altitude_hold`: free translation (thrust from the altitude loop) or locked (thrust = weight).
  /// `control_dt_s`: time between updates [s].
  AttitudeController(const Airframe& a, const ControllerConfig& c, bool altitude_hold, double control_dt_s);

  /// One update. `w_applied_prev_radps`: the speeds the rotors applied over the previous step (SPEC §2).
  const ControlOutput& Update(const Measurement& m, const Reference& r, const RotorSpeeds& w_applied_prev_radps);

  /// Whether an AFC form runs (and so whether tau_est_B means anything).
  bool has_afc() const { return afc_ != Afc::kNone; }

 private:
  enum class Afc { kNone, kPaper, kTorque };

  Airframe airframe_;
  ControllerConfig config_;
  bool altitude_hold_;
  double control_dt_s_;
  Afc afc_;
  Mixer mixer_;
  PaperAfc paper_afc_;
  TorqueAfc torque_afc_;
  ControlOutput out_;
};

}  // namespace xquad
