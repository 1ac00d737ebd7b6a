#include "analysis/floquet.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <complex>

#include "config/input_error.h"

// The loop, written out (SI units; s = sin, c = cos; φ, θ, ψ roll, pitch, yaw; p, q, r body rates, FLU).
//
// ZYX Euler kinematics, R = Rz(ψ) Ry(θ) Rx(φ), exact for any roll:
//   φ' = p + (q sφ + r cφ) tan θ,   θ' = q cφ - r sφ,   ψ' = (q sφ + r cφ) / cos θ.
// Euler's equations in the principal body frame, I w' = τ - w × I w:
//   Ixx p' = τx + (Iyy - Izz) q r,   Iyy q' = τy + (Izz - Ixx) r p,   Izz r' = τz + (Ixx - Iyy) p q.
// Torques. The mixer inverts the allocation exactly and nothing saturates at these speeds (hover 908 rad/s,
// differentials of a few rad/s), so the rotors give the commanded PD torques, errors on Euler angles and the
// derivative on body rates (reference 0; the yaw error's wrap is the identity near 0):
//   τ_PD = (-kpφ φ - kdφ p,  -kpθ θ - kdθ q,  -kpψ ψ - kdψ r).
// The disturbance, F_W = (0, 0, -D), D(t) = A sin(2πft), at p_B = (0, ℓ, 0):
//   τ_dist_B = p_B × (R^T F_W) = (-ℓ D cφ cθ,  0,  -ℓ D sθ).
//
// θ = ψ = q = r = 0 is invariant (every right-hand side of theirs vanishes there), and on it roll obeys
//   φ' = p,   Ixx p' = -kpφ φ - kdφ p - ℓ D(t) cos φ,
// a damped, forced oscillator whose stable orbit φ0(t) has the period T = 1/f (±0.40 rad in the paper's case).
//
// Linearised about (φ0, p0, 0, 0, 0, 0): a roll perturbation enters the pitch-yaw rows only multiplied by a
// pitch-yaw quantity (second order), and pitch-yaw enter the roll rows only through cos θ and q r (second
// order), so the monodromy is block-diagonal and roll's block is its own stable loop. Pitch-yaw, x = (θ, ψ, q, r):
//   θ' =  cφ0 q - sφ0 r                                     (kinematics, roll large)
//   ψ' =  sφ0 q + cφ0 r                                     (1/cos θ = 1 + O(θ²))
//   q' = (-kpθ θ - kdθ q + (Izz - Ixx) p0 r) / Iyy          (PD + gyroscopic coupling)
//   r' = (-kpψ ψ - kdψ r - ℓ D(t) θ + (Ixx - Iyy) p0 q) / Izz   (PD + the force's yaw torque + gyroscopic)
// The eq. 10 plant takes Euler rates for body rates: q ≡ θ', r ≡ ψ', so its kinematic rows read θ' = q, ψ' = r;
// its dynamic rows are the same (its coupling terms are these with Euler rates).
//
// Why it grows (first-harmonic averaging, a check on the multipliers). Yaw is 709 times softer than pitch
// (kpθ/kpψ), so over one roll period r is nearly constant. Through (Izz - Ixx) p0 r (and, on the rigid body,
// through -sin φ0 r in θ') a yaw rate drives the pitch loop at the roll frequency Ω; pitch answers through
// G(jΩ) = 1/(kpθ - Iyy Ω² + j kdθ Ω) (phase -77° at 0.4 Hz), and the force's yaw torque -ℓ D(t) θ, with D in
// step with the roll it drives (roll ≈ -ℓ A |G| sin(Ωt + ∠G)), gets a mean proportional to r. For the gyroscopic
// path alone it is -½ ℓ A (Izz - Ixx) Φ Ω |G| sin(2∠G) r = +3.4e-3 N m s · r at A = 0.2 N (roll amplitude
// Φ = 0.41 rad): a negative yaw damping 49 times Table 2's yaw kd. Yaw then swings slowly and grows at
// (3.4e-3 - 6.84e-5)/(2 Izz) = 0.034 1/s (eq. 10's multipliers: 0.0330 1/s); the kinematic path adds to it
// (rigid body: 0.0459 1/s). Both paths scale as A² (roll ∝ A, torque ∝ A · roll).

namespace xquad {
namespace {

// Roll on the orbit: (φ, p) [rad, rad/s].
using RollState = Eigen::Vector2d;

double ForceN(const PitchYawLoop& m, double t_s) { return m.amplitude_N * std::sin(2.0 * M_PI * m.frequency_Hz * t_s); }

RollState RollRate(const PitchYawLoop& m, double t_s, const RollState& x) {
  const double tau_x =
      -m.gains.roll.kp * x[0] - m.gains.roll.kd * x[1] - m.offset_y_m * ForceN(m, t_s) * std::cos(x[0]);
  return {x[1], tau_x / m.Ixx_kgm2};
}

// A(t) of x' = A x, x = (θ, ψ, q, r), at the orbit's roll state.
Eigen::Matrix4d Jacobian(const PitchYawLoop& m, double t_s, const RollState& roll) {
  const double s = std::sin(roll[0]), c = std::cos(roll[0]), p = roll[1];
  Eigen::Matrix4d A = Eigen::Matrix4d::Zero();
  if (m.euler_kinematics) {
    A(0, 2) = c, A(0, 3) = -s;
    A(1, 2) = s, A(1, 3) = c;
  } else {
    A(0, 2) = 1.0, A(1, 3) = 1.0;
  }
  A(2, 0) = -m.gains.pitch.kp / m.Iyy_kgm2;
  A(2, 2) = -m.gains.pitch.kd / m.Iyy_kgm2;
  A(3, 1) = -m.gains.yaw.kp / m.Izz_kgm2;
  A(3, 3) = -m.gains.yaw.kd / m.Izz_kgm2;
  if (m.gyroscopic) {
    A(2, 3) = (m.Izz_kgm2 - m.Ixx_kgm2) * p / m.Iyy_kgm2;
    A(3, 2) = (m.Ixx_kgm2 - m.Iyy_kgm2) * p / m.Izz_kgm2;
  }
  if (m.disturbance_yaw_torque) A(3, 0) = -m.offset_y_m * ForceN(m, t_s) / m.Izz_kgm2;
  return A;
}

}  // namespace

PitchYawLoop PitchYawLoopOf(const Scenario& s) {
  // The model reads the resolved config: the registries hold the controller's and the disturbance's.
  const nlohmann::ordered_json j = ScenarioToJson(s);
  if (s.controller.type != "pd") throw InputError("controller.type: the Floquet model is of PD only");
  if (s.disturbances.size() != 1 || s.disturbances[0].type != "point_force") {
    throw InputError("disturbances: the Floquet model needs exactly one point force");
  }
  const nlohmann::ordered_json& d = j.contains("disturbance") ? j["disturbance"] : j["disturbances"][0];
  if (d["waveform"] != "sine") throw InputError("disturbance.waveform: the Floquet model needs sine");
  if (d["frame"] != "world") throw InputError("disturbance.frame: the Floquet model needs a force along world -z");
  if (d["offset_m"][0].get<double>() != 0.0)
    throw InputError("disturbance.offset_m: the Floquet model needs the force on the body y axis (x offset 0)");
  const nlohmann::ordered_json& c = j["controller"];
  const auto gains = [&](const char* axis) {
    return AxisGains{c[axis]["kp"].get<double>(), c[axis]["kd"].get<double>()};
  };
  PitchYawLoop m;
  m.Ixx_kgm2 = s.model.inertia_kgm2[0];
  m.Iyy_kgm2 = s.model.inertia_kgm2[1];
  m.Izz_kgm2 = s.model.inertia_kgm2[2];
  m.gains = PdGains{gains("roll"), gains("pitch"), gains("yaw"), gains("altitude")};
  m.amplitude_N = d["amplitude_N"].get<double>();
  m.frequency_Hz = d["frequency_Hz"].get<double>();
  m.offset_y_m = d["offset_m"][1].get<double>();
  m.euler_kinematics = s.physics.plant != PlantKind::kPaper;
  return m;
}

FloquetResult PitchYawFloquet(const PitchYawLoop& m, int steps_per_period, int settle_periods) {
  FloquetResult out;
  out.period_s = 1.0 / m.frequency_Hz;
  const double h = out.period_s / steps_per_period;

  // The orbit: roll from rest, whole periods, so the variational pass starts at phase 0 of D(t).
  RollState roll(0.0, 0.0);
  for (long long k = 0; k < static_cast<long long>(settle_periods) * steps_per_period; ++k) {
    const double t = static_cast<double>(k) * h;
    const RollState k1 = RollRate(m, t, roll);
    const RollState k2 = RollRate(m, t + h / 2, roll + h / 2 * k1);
    const RollState k3 = RollRate(m, t + h / 2, roll + h / 2 * k2);
    const RollState k4 = RollRate(m, t + h, roll + h * k3);
    roll += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
  }

  // Φ' = A(t, roll(t)) Φ, integrated together with roll so that every RK4 stage sees its own roll state.
  Eigen::Matrix4d Phi = Eigen::Matrix4d::Identity();
  for (int k = 0; k < steps_per_period; ++k) {
    const double t = k * h;  // D(t) is T-periodic: phase from 0
    out.roll_peak_rad = std::max(out.roll_peak_rad, std::abs(roll[0]));
    const RollState r1 = RollRate(m, t, roll);
    const Eigen::Matrix4d P1 = Jacobian(m, t, roll) * Phi;
    const RollState x2 = roll + h / 2 * r1;
    const RollState r2 = RollRate(m, t + h / 2, x2);
    const Eigen::Matrix4d P2 = Jacobian(m, t + h / 2, x2) * (Phi + h / 2 * P1);
    const RollState x3 = roll + h / 2 * r2;
    const RollState r3 = RollRate(m, t + h / 2, x3);
    const Eigen::Matrix4d P3 = Jacobian(m, t + h / 2, x3) * (Phi + h / 2 * P2);
    const RollState x4 = roll + h * r3;
    const RollState r4 = RollRate(m, t + h, x4);
    const Eigen::Matrix4d P4 = Jacobian(m, t + h, x4) * (Phi + h * P3);
    roll += h / 6 * (r1 + 2 * r2 + 2 * r3 + r4);
    Phi += h / 6 * (P1 + 2 * P2 + 2 * P3 + P4);
  }
  out.monodromy = Phi;

  Eigen::Vector4cd mu = Eigen::EigenSolver<Eigen::Matrix4d>(Phi).eigenvalues();
  std::sort(mu.data(), mu.data() + 4, [](const auto& a, const auto& b) { return std::abs(a) > std::abs(b); });
  out.multipliers = mu;
  out.growth_rate_per_s = std::log(std::abs(mu[0])) / out.period_s;
  return out;
}

}  // namespace xquad
