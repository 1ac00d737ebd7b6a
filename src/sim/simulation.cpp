#include "sim/simulation.h"

#include <chrono>
#include <cmath>
#include <random>
#include <vector>

#include <fmt/format.h>

#include "control/afc.h"
#include "control/pd.h"
#include "disturbance/disturbance.h"
#include "plant/plant.h"
#include "plant/rotor_wrench.h"

namespace xquad {
namespace {

constexpr double kDivergedRateRadps = 1000.0;  // SPEC §8: a body rate above this is divergence

bool Finite(const RigidState& s) {
  return s.p_WB_W.allFinite() && s.v_WB_W.allFinite() && s.q_WB.coeffs().allFinite() && s.w_WB_B.allFinite();
}

RigidState InitialState(const InitialConfig& c) {
  RigidState s;
  s.q_WB = QuaternionFromEuler({c.roll_rad, c.pitch_rad, c.yaw_rad});
  s.w_WB_B = Eigen::Vector3d(c.p_radps, c.q_radps, c.r_radps);
  return s;
}

}  // namespace

const char* RunStatusName(RunStatus s) {
  switch (s) {
    case RunStatus::kOk: return "ok";
    case RunStatus::kDiverged: return "diverged";
    case RunStatus::kInterrupted: return "interrupted";
  }
  return "?";
}

RunResult Simulate(const Scenario& s, LogSink* sink, const std::atomic<int>* stop) {
  const auto wall_start = std::chrono::steady_clock::now();
  const Airframe& a = s.model;
  const double dt = s.physics.dt_s;
  const long long n_steps = StepCount(s);
  const bool free_flight = s.physics.translation == Translation::kFree;
  const Mixer mixer(a);
  const std::unique_ptr<Plant> plant = MakePlant(s.physics.plant, a, s.physics.translation);
  plant->Reset(InitialState(s.initial));

  const long long control_period =
      s.controller.rate_Hz > 0.0 ? std::max(1LL, std::llround(1.0 / (s.controller.rate_Hz * dt))) : 1;
  const double motor_alpha = a.tau_motor_s > 0.0 ? 1.0 - std::exp(-dt / a.tau_motor_s) : 1.0;
  std::mt19937_64 rng(s.seed);
  std::normal_distribution<double> gyro_noise(0.0, 1.0);
  const Eigen::Vector3d gyro_bias(s.sensors.gyro_bias_radps[0], s.sensors.gyro_bias_radps[1],
                                  s.sensors.gyro_bias_radps[2]);
  const Reference ref;  // level attitude, z = 0 (SPEC §4)

  // AFC (SPEC §4): one of the two forms, or none under plain PD.
  enum class AfcMode { kNone, kPaper, kTorque };
  const AfcMode afc_form = s.controller.type != ControllerType::kPdAfc ? AfcMode::kNone
                           : s.controller.afc.form == AfcForm::kPaper  ? AfcMode::kPaper
                                                                       : AfcMode::kTorque;
  const double control_dt = static_cast<double>(control_period) * dt;
  PaperAfc paper_afc(a, s.controller.afc.csens);
  TorqueAfc torque_afc(a, s.controller.afc);
  Eigen::Vector2d tau_est_err_sq{0.0, 0.0};

  RunResult result;
  result.hover_speed_radps = HoverSpeedRadps(a);
  // Error samples for the metrics, one per physics step including t = 0; sized up front.
  std::vector<double> e_roll, e_pitch, e_yaw;
  e_roll.reserve(n_steps + 1);
  e_pitch.reserve(n_steps + 1);
  e_yaw.reserve(n_steps + 1);
  double rotor_dev_sq = 0.0;

  PlantInput input;
  input.w_radps.fill(result.hover_speed_radps);
  RotorSpeeds w_cmd = input.w_radps;
  LogRow row;
  long long k = 0;
  for (;; ++k) {
    const double t = static_cast<double>(k) * dt;
    const RigidState& x = plant->state();
    const Eigen::Matrix3d R_WB = x.q_WB.toRotationMatrix();
    const Euler att = EulerFromRotation(R_WB);

    // Control, held between updates when controller.rate_Hz is below the physics rate.
    if (k % control_period == 0) {
      Measurement m;
      m.attitude = att;
      m.w_WB_B = x.w_WB_B + gyro_bias;
      if (s.sensors.gyro_noise_radps > 0.0) {
        for (int i = 0; i < 3; ++i) m.w_WB_B[i] += s.sensors.gyro_noise_radps * gyro_noise(rng);
      }
      m.z_m = x.p_WB_W.z();
      m.vz_mps = x.v_WB_W.z();
      row.cmd.tau_B = PdTorque(s.controller.gains, m, ref);
      row.cmd.u1_N = CollectiveThrustN(s.controller.gains, a.mass_kg, a.gravity_mps2, free_flight, m, ref);
      // input.w_radps still holds the speeds applied over the previous step (SPEC §2 "applied").
      if (afc_form == AfcMode::kTorque) {
        const Eigen::Vector2d tau_applied_B = Allocate(mixer.allocation(), input.w_radps).tau_B.head<2>();
        row.tau_est_B = torque_afc.Update(m.w_WB_B, control_dt, tau_applied_B);
        row.cmd.tau_B.head<2>() -= torque_afc.gain() * row.tau_est_B;
      }
      const MixResult mix = mixer.Mix(row.cmd);
      w_cmd = mix.w_radps;
      row.saturated = mix.saturated;
      if (afc_form == AfcMode::kPaper) {
        row.w_afc_radps = paper_afc.Update(m.w_WB_B, control_dt, input.w_radps);
        row.tau_est_B = paper_afc.tau_est_B();
        if (AddAfcSpeeds(row.w_afc_radps, a.w_max_radps, &w_cmd)) row.saturated = true;
      }
    }
    for (int i = 0; i < kRotorCount; ++i) input.w_radps[i] += motor_alpha * (w_cmd[i] - input.w_radps[i]);
    SetDisturbance(s.disturbance, t, &input);

    // Record the step: true errors for the metrics, the row for the log.
    e_roll.push_back(ref.attitude.roll_rad - att.roll_rad);
    e_pitch.push_back(ref.attitude.pitch_rad - att.pitch_rad);
    e_yaw.push_back(WrapAngle(ref.attitude.yaw_rad - att.yaw_rad));
    for (double w : input.w_radps) rotor_dev_sq += (w - result.hover_speed_radps) * (w - result.hover_speed_radps);
    if (row.saturated) ++result.saturated_steps;
    row.tau_dist_B = input.p_dist_B.cross(R_WB.transpose() * DisturbanceForce_W(input, R_WB));
    if (afc_form != AfcMode::kNone) tau_est_err_sq += (row.tau_est_B - row.tau_dist_B.head<2>()).cwiseAbs2();
    if (sink != nullptr && k % s.output.log_every == 0) {
      row.t_s = t;
      row.attitude = att;
      row.w_WB_B = x.w_WB_B;
      row.p_WB_W = x.p_WB_W;
      row.w_radps = input.w_radps;
      row.dist_N = -input.f_dist.z();
      sink->Write(row);
    }

    if (!Finite(x) || x.w_WB_B.cwiseAbs().maxCoeff() > kDivergedRateRadps) {
      result.status = RunStatus::kDiverged;
      result.message = fmt::format(
          "diverged at t = {} s: roll {} rad, pitch {} rad, yaw {} rad, body rates ({}, {}, {}) rad/s", t,
          att.roll_rad, att.pitch_rad, att.yaw_rad, x.w_WB_B.x(), x.w_WB_B.y(), x.w_WB_B.z());
      break;
    }
    if (k == n_steps) break;
    if (stop != nullptr && stop->load(std::memory_order_relaxed) != 0) {
      result.status = RunStatus::kInterrupted;
      result.message = fmt::format("interrupted at t = {} s", t);
      break;
    }
    plant->Step(input, dt);
  }

  result.steps = k;
  result.roll = ComputeAxisMetrics(e_roll, dt, s.metrics.band_rad);
  result.pitch = ComputeAxisMetrics(e_pitch, dt, s.metrics.band_rad);
  result.yaw = ComputeAxisMetrics(e_yaw, dt, s.metrics.band_rad);
  result.rotor_rms_deviation_radps = std::sqrt(rotor_dev_sq / (kRotorCount * static_cast<double>(e_roll.size())));
  if (afc_form != AfcMode::kNone) {
    const double n = static_cast<double>(e_roll.size());
    result.tau_est_rms_error_x_Nm = std::sqrt(tau_est_err_sq.x() / n);
    result.tau_est_rms_error_y_Nm = std::sqrt(tau_est_err_sq.y() / n);
  }
  result.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return result;
}

}  // namespace xquad
