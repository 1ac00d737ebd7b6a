#pragma once
// Active Force Control for roll and pitch, in two forms:
//   paper  — Tamami et al. 2014 eqs. 19-23 read literally: an angular-acceleration error turned into a
//            rotor-speed increment ±w_afc added to the mixer's speeds;
//   torque — the classic Hewit-Burdess loop: an estimated disturbance torque subtracted from the PD torque.
// No Bullet, no scenario: inputs are the measured body rate and what the rotors applied on the previous step.

#include <Eigen/Core>
#include <string>
#include <utility>
#include <vector>

#include "model/airframe.h"
#include "model/mixer.h"

namespace xquad {

enum class AfcForm { kPaper, kTorque };
inline constexpr std::pair<AfcForm, const char*> kAfcFormNames[] = {{AfcForm::kPaper, "paper"},
                                                                    {AfcForm::kTorque, "torque"}};
constexpr const auto& EnumNames(AfcForm) { return kAfcFormNames; }

/// The log columns of the PD + AFC family: the paper form's increments and the estimated disturbance torque:
/// w_afc_roll_radps, w_afc_pitch_radps, tau_est_x_Nm, tau_est_y_Nm.
std::vector<std::string> AfcSignalNames();

/// `controller.afc`: which form and its parameters. Used when controller.type is pd_afc.
struct AfcConfig {
  AfcForm form = AfcForm::kPaper;
  double csens = 0.18;         ///< paper form: sensitivity Csens of eq. 23 [-] (paper: 0.13, 0.15, 0.18)
  double gain = 1.0;           ///< torque form: fraction of the estimated torque fed back, in [0, 1] [-]
  double inertia_scale = 1.0;  ///< torque form: I_N = inertia_scale·I, the inertia the estimator assumes [-]
  double filter_hz = 50.0;     ///< torque form: cut-off of the first-order low-pass on α and τ [Hz]; 0 = none

  template <class Self, class F>
  static void Fields(Self& s, F&& f) {
    f("form", s.form);
    f("csens", s.csens);
    f("gain", s.gain);
    f("inertia_scale", s.inertia_scale);
    f("filter_hz", s.filter_hz);
  }
};

/// First-order low-pass y += (1 - exp(-2π f_c dt))·(x - y), starting at 0; f_c = 0 passes x through.
class LowPass {
 public:
  explicit LowPass(double cutoff_hz) : cutoff_hz_(cutoff_hz) {}
  /// Filters one sample taken dt_s after the previous one; returns the new output.
  const Eigen::Vector2d& Update(const Eigen::Vector2d& x, double dt_s);
  const Eigen::Vector2d& value() const { return y_; }

 private:
  double cutoff_hz_;
  double last_dt_s_ = -1.0;  // dt of the cached coefficient
  double alpha_ = 1.0;       // cached 1 - exp(-2π f_c dt)
  Eigen::Vector2d y_{0.0, 0.0};
};

/// Differences of the applied speeds of an x4 airframe that roll and pitch it (eq. 20 in our signs):
/// W_roll = w1 + w2 - w3 - w4, W_pitch = -w1 + w2 + w3 - w4 [rad/s].
Eigen::Vector2d SpeedDifferentials(const RotorSpeeds& w_radps);

/// Adds the paper form's increments to rotor speeds: roll pattern (+,+,-,-)·w_afc_roll and pitch pattern
/// (-,+,+,-)·w_afc_pitch, each rotor the whole increment; then clamps each speed to [0, w_max] (w_max <= 0:
/// no upper limit). Returns whether a speed was clamped.
bool AddAfcSpeeds(const Eigen::Vector2d& w_afc_radps, double w_max_radps, RotorSpeeds* w_radps);

/// AFC, paper form (eqs. 19-23 read literally), x4 airframes only, roll and pitch. State: the previous measured rate.
class PaperAfc {
 public:
  PaperAfc(const Airframe& a, double csens);

  /// One control step. `w_WB_B`: measured body rates [rad/s]; `dt_s`: time since the previous call [s];
  /// `w_applied_prev`: rotor speeds applied over the previous step, AFC increment included [rad/s].
  /// Returns w_afc (roll, pitch) [rad/s]. The first call returns 0 (γ = 0, W = 0 at k = 0).
  Eigen::Vector2d Update(const Eigen::Vector3d& w_WB_B, double dt_s, const RotorSpeeds& w_applied_prev);

  /// γ_afc of the last step (roll, pitch) [rad/s²], eq. 22.
  const Eigen::Vector2d& gamma_afc_radps2() const { return gamma_afc_; }
  /// The disturbance torque this estimator implies, -I·γ_afc (roll, pitch) [N m].
  Eigen::Vector2d tau_est_B() const { return -inertia_.cwiseProduct(gamma_afc_); }

 private:
  double kt_L_;              // kt·L [N m s²]
  Eigen::Vector2d inertia_;  // Ixx, Iyy [kg m²]
  double csens_;
  bool first_ = true;
  Eigen::Vector2d pq_prev_{0.0, 0.0};
  Eigen::Vector2d gamma_afc_{0.0, 0.0};
};

/// AFC, torque form, roll and pitch: Q = I_N·LPF(α) - LPF(τ_applied), the estimated disturbance torque.
class TorqueAfc {
 public:
  TorqueAfc(const Airframe& a, const AfcConfig& c);

  /// One control step. `w_WB_B`: measured body rates [rad/s]; `dt_s`: time since the previous call [s];
  /// `tau_applied_prev_B`: roll and pitch torque the rotors applied over the previous step (the allocation of
  /// the applied w²) [N m]. Returns Q (roll, pitch) [N m]; the controller commands τ_PD - gain·Q.
  /// The first call takes α = 0 (no previous rate).
  Eigen::Vector2d Update(const Eigen::Vector3d& w_WB_B, double dt_s, const Eigen::Vector2d& tau_applied_prev_B);

  /// The last estimate Q (roll, pitch) [N m].
  const Eigen::Vector2d& tau_est_B() const { return q_; }
  double gain() const { return gain_; }

 private:
  Eigen::Vector2d inertia_n_;  // I_N for x and y [kg m²]
  double gain_;
  LowPass alpha_lpf_;  // [rad/s²]
  LowPass tau_lpf_;    // [N m]
  bool first_ = true;
  Eigen::Vector2d pq_prev_{0.0, 0.0};
  Eigen::Vector2d q_{0.0, 0.0};
};

}  // namespace xquad
