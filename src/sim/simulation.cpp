#include "sim/simulation.h"

#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <random>
#include <vector>

#include "control/controller.h"
#include "disturbance/disturbance.h"
#include "plant/plant.h"
#include "plant/rotor_wrench.h"

namespace xquad {
namespace {

constexpr double kDivergedRateRadps = 1000.0;  // SPEC §8: a body rate above this is divergence
// Bullet caps a step's rotation at π/4 (ANGULAR_MOTION_THRESHOLD), silently; no plant's step means much beyond it.
constexpr double kMaxRotationPerStepRad = M_PI / 4.0;

bool Finite(const RigidState& s) {
  return s.p_WB_W.allFinite() && s.v_WB_W.allFinite() && s.q_WB.coeffs().allFinite() && s.w_WB_B.allFinite();
}

// The gyro: true body rates plus bias and seeded white noise (SPEC §2); attitude and altitude are exact.
class Gyro {
 public:
  Gyro(const SensorsConfig& c, std::uint64_t seed)
      : noise_radps_(c.gyro_noise_radps),
        bias_radps_(c.gyro_bias_radps[0], c.gyro_bias_radps[1], c.gyro_bias_radps[2]),
        rng_(seed) {}

  Measurement Measure(const RigidState& x, const Euler& att) {
    Measurement m;
    m.attitude = att;
    m.w_WB_B = x.w_WB_B + bias_radps_;
    if (noise_radps_ > 0.0) {
      for (int i = 0; i < 3; ++i) m.w_WB_B[i] += noise_radps_ * unit_normal_(rng_);
    }
    m.z_m = x.p_WB_W.z();
    m.vz_mps = x.v_WB_W.z();
    return m;
  }

 private:
  double noise_radps_;
  Eigen::Vector3d bias_radps_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> unit_normal_{0.0, 1.0};
};

RigidState InitialState(const InitialConfig& c) {
  RigidState s;
  s.q_WB = QuaternionFromEuler({c.roll_rad, c.pitch_rad, c.yaw_rad});
  s.w_WB_B = Eigen::Vector3d(c.p_radps, c.q_radps, c.r_radps);
  return s;
}

}  // namespace

const char* RunStatusName(RunStatus s) {
  switch (s) {
    case RunStatus::kOk:
      return "ok";
    case RunStatus::kDiverged:
      return "diverged";
    case RunStatus::kInterrupted:
      return "interrupted";
  }
  return "?";
}

RunResult Simulate(const Scenario& s, LogSink* sink, const std::atomic<int>* stop) {
  const auto wall_start = std::chrono::steady_clock::now();
  const Airframe& a = s.model;
  const double dt = s.physics.dt_s;
  const long long n_steps = StepCount(s);
  const std::unique_ptr<Plant> plant = MakePlant(s.physics.plant, a, s.physics.translation);
  plant->Reset(InitialState(s.initial));

  // Control every physics step, or held over `control_period` steps when controller.rate_Hz is lower.
  const long long control_period =
      s.controller.rate_Hz > 0.0 ? std::max(1LL, std::llround(1.0 / (s.controller.rate_Hz * dt))) : 1;
  AttitudeController controller(a, s.controller, s.physics.translation == Translation::kFree,
                                static_cast<double>(control_period) * dt);
  Gyro gyro(s.sensors, s.seed);
  const double motor_alpha = a.tau_motor_s > 0.0 ? 1.0 - std::exp(-dt / a.tau_motor_s) : 1.0;
  const Reference ref;  // level attitude, z = 0 (SPEC §4)

  RunResult result;
  result.hover_speed_radps = HoverSpeedRadps(a);
  // Error samples for the metrics, one per physics step including t = 0; sized up front.
  std::vector<double> e_roll, e_pitch, e_yaw;
  e_roll.reserve(n_steps + 1);
  e_pitch.reserve(n_steps + 1);
  e_yaw.reserve(n_steps + 1);
  double rotor_dev_sq = 0.0;
  Eigen::Vector2d tau_est_err_sq{0.0, 0.0};

  PlantInput input;
  input.w_radps.fill(result.hover_speed_radps);  // "applied" before the first step: hover
  ControlOutput u;
  LogRow row;
  long long k = 0;
  for (;; ++k) {
    const double t = static_cast<double>(k) * dt;
    const RigidState& x = plant->state();
    const Eigen::Matrix3d R_WB = x.q_WB.toRotationMatrix();
    const Euler att = EulerFromRotation(R_WB);

    // input.w_radps still holds the speeds applied over the previous step. No update at the final sample:
    // no step follows it, so its row repeats the last applied speeds.
    if (k % control_period == 0 && k < n_steps) u = controller.Update(gyro.Measure(x, att), ref, input.w_radps);
    for (int i = 0; i < kRotorCount; ++i) input.w_radps[i] += motor_alpha * (u.w_radps[i] - input.w_radps[i]);
    SetDisturbance(s.disturbance, t, &input);
    const Eigen::Vector3d tau_dist_B = input.p_dist_B.cross(R_WB.transpose() * DisturbanceForce_W(input, R_WB));

    // Record the step: true errors for the metrics, the row for the log.
    e_roll.push_back(ref.attitude.roll_rad - att.roll_rad);
    e_pitch.push_back(ref.attitude.pitch_rad - att.pitch_rad);
    e_yaw.push_back(WrapAngle(ref.attitude.yaw_rad - att.yaw_rad));
    if (sink != nullptr && k % s.output.log_every == 0) {
      row.t_s = t;
      row.attitude = att;
      row.w_WB_B = x.w_WB_B;
      row.p_WB_W = x.p_WB_W;
      row.w_radps = input.w_radps;
      row.dist_N = -input.f_dist.z();
      row.cmd = u.cmd;
      row.tau_dist_B = tau_dist_B;
      row.saturated = u.saturated;
      row.w_afc_radps = u.w_afc_radps;
      row.tau_est_B = u.tau_est_B;
      sink->Write(row);
    }

    const bool too_fast = x.w_WB_B.cwiseAbs().maxCoeff() > kDivergedRateRadps;
    const bool too_coarse = x.w_WB_B.norm() * dt >= kMaxRotationPerStepRad;
    if (!Finite(x) || too_fast || too_coarse) {
      result.status = RunStatus::kDiverged;
      result.message = fmt::format(
          "diverged at t = {} s: roll {} rad, pitch {} rad, yaw {} rad, body rates ({}, {}, {}) rad/s{}", t,
          att.roll_rad, att.pitch_rad, att.yaw_rad, x.w_WB_B.x(), x.w_WB_B.y(), x.w_WB_B.z(),
          too_coarse && !too_fast ? fmt::format(" (|w|·dt_s >= pi/4: the step is too coarse for this rate)") : "");
      break;
    }
    if (k == n_steps) break;
    if (stop != nullptr && stop->load(std::memory_order_relaxed) != 0) {
      result.status = RunStatus::kInterrupted;
      result.message = fmt::format("interrupted at t = {} s", t);
      break;
    }
    // Per-step statistics count the steps taken: the final sample has no step (and no fresh command).
    for (double w : input.w_radps) rotor_dev_sq += (w - result.hover_speed_radps) * (w - result.hover_speed_radps);
    if (u.saturated) ++result.saturated_steps;
    if (controller.has_afc()) tau_est_err_sq += (u.tau_est_B - tau_dist_B.head<2>()).cwiseAbs2();
    plant->Step(input, dt);
  }

  result.steps = k;
  result.roll = ComputeAxisMetrics(e_roll, dt, s.metrics.band_rad);
  result.pitch = ComputeAxisMetrics(e_pitch, dt, s.metrics.band_rad);
  result.yaw = ComputeAxisMetrics(e_yaw, dt, s.metrics.band_rad);
  const double taken = static_cast<double>(std::max(k, 1LL));  // steps taken (k = 0: nothing accumulated)
  result.rotor_rms_deviation_radps = std::sqrt(rotor_dev_sq / (kRotorCount * taken));
  if (controller.has_afc()) {
    result.tau_est_rms_error_x_Nm = std::sqrt(tau_est_err_sq.x() / taken);
    result.tau_est_rms_error_y_Nm = std::sqrt(tau_est_err_sq.y() / taken);
  }
  result.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return result;
}

}  // namespace xquad
