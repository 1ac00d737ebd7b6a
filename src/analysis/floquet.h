#pragma once
// Floquet analysis of the PD attitude loop about the periodic roll that a sine point force drives: the
// stability of pitch and yaw when both are zero and roll swings, which eq. 10 and a single-axis view miss.

#include <Eigen/Core>

#include "control/pd.h"
#include "scenario/scenario.h"

namespace xquad {

/// The PD loop under a sine force A·sin(2πft) along world -z at the body point (0, ℓ, 0), linearised in
/// pitch and yaw about the roll-only periodic orbit. Which couplings are kept can be switched off one by one.
struct PitchYawLoop {
  double Ixx_kgm2 = 0.012, Iyy_kgm2 = 0.012, Izz_kgm2 = 0.048;  ///< principal inertia [kg m²]
  PdGains gains;                                                ///< roll, pitch, yaw PD gains (Table 2)
  double amplitude_N = 0.2;                                     ///< A [N]
  double frequency_Hz = 0.4;                                    ///< f [Hz]; the orbit's period is 1/f
  double offset_y_m = 0.190;                                    ///< ℓ, body +y offset of the force [m]
  bool euler_kinematics = true;        ///< ZYX Euler-angle kinematics (rigid body); false: eq. 10's rates
  bool gyroscopic = true;              ///< the (Izz - Ixx)·p·r term of Euler's pitch equation
  bool disturbance_yaw_torque = true;  ///< the force's torque about body z, -ℓ·D(t)·sin(pitch)
};

/// The loop a scenario runs: its airframe, PD gains and sine disturbance. Throws InputError unless the
/// scenario is PD with a sine force along world -z at a body offset (0, ℓ).
PitchYawLoop PitchYawLoopOf(const Scenario& s);

/// The Floquet multipliers of the linearised pitch-yaw loop over one period of the roll orbit.
struct FloquetResult {
  double period_s = 0.0;                                    ///< T = 1/f [s]
  double roll_peak_rad = 0.0;                               ///< max |roll| on the orbit [rad]
  Eigen::Matrix4d monodromy = Eigen::Matrix4d::Zero();      ///< Φ(T) of x = (pitch, yaw, q, r), x(T) = Φ(T) x(0)
  Eigen::Vector4cd multipliers = Eigen::Vector4cd::Zero();  ///< eigenvalues of Φ(T), largest modulus first
  double growth_rate_per_s = 0.0;  ///< ln|μ_max| / T: the exponential rate of the fastest mode [1/s]
};

/// Integrates the roll orbit (roll equations with pitch = yaw = 0, from rest, `settle_periods` periods to let
/// the transient die), then the variational equations dΦ/dt = A(t)·Φ, Φ(0) = I, over one more period along it;
/// classic RK4 at T/`steps_per_period` for both. Floquet's theorem (e.g. Nayfeh & Mook, Nonlinear Oscillations,
/// 1979, ch. 5): the periodic orbit is stable iff every multiplier (eigenvalue of Φ(T)) has |μ| < 1.
FloquetResult PitchYawFloquet(const PitchYawLoop& m, int steps_per_period = 20000, int settle_periods = 20);

}  // namespace xquad
