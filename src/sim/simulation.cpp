#include "sim/simulation.h"

#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <memory>

#include "control/reference.h"
#include "model/mass_properties.h"
#include "plant/plant.h"
#include "sim/actuate.h"
#include "sim/check.h"
#include "sim/delay.h"
#include "sim/disturb.h"
#include "sim/sense.h"

namespace xquad {
namespace {

RigidState InitialState(const InitialConfig& c) {
  RigidState s;
  s.q_WB = QuaternionFromEuler({c.roll_rad, c.pitch_rad, c.yaw_rad});
  s.w_WB_B = Eigen::Vector3d(c.p_radps, c.q_radps, c.r_radps);
  return s;
}

// Where each component's columns start in the row.
struct Columns {
  int state = 0;        // t_s, roll, pitch, yaw, p, q, r, x, y, z
  int rotors = 0;       // w1_radps .. wN_radps
  int disturbance = 0;  // each entry's channels
  int command = 0;      // u1_cmd_N, tau_{x,y,z}_cmd_Nm, tau_dist_{x,y,z}_Nm, saturated
  int signals = 0;      // the controller's
  int signal_count = 0;
};

Columns DeclareColumns(int rotor_count, const Disturbances& dist, const Controller& controller, LogLayout* log) {
  Columns c;
  c.state = log->Add({"t_s", "roll_rad", "pitch_rad", "yaw_rad", "p_radps", "q_radps", "r_radps", "x_m", "y_m", "z_m"});
  std::vector<std::string> rotors;
  for (int i = 0; i < rotor_count; ++i) rotors.push_back(fmt::format("w{}_radps", i + 1));
  c.rotors = log->Add(rotors);
  // dist_N is always a column (the first point force's Dis(t); 0 when the run has none).
  if (ColumnIndex(dist.channel_names(), "dist_N") < 0) log->Add({"dist_N"});
  c.disturbance = log->Add(dist.channel_names());
  c.command = log->Add({"u1_cmd_N", "tau_x_cmd_Nm", "tau_y_cmd_Nm", "tau_z_cmd_Nm", "tau_dist_x_Nm", "tau_dist_y_Nm",
                        "tau_dist_z_Nm", "saturated"});
  const std::vector<std::string> signals = controller.signal_names();
  c.signals = log->Add(signals);
  c.signal_count = static_cast<int>(signals.size());
  log->Seal();
  return c;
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

std::vector<std::string> LogColumns(const Scenario& s) {
  const Disturbances dist(s);
  LogLayout log;
  DeclareColumns(RotorCount(s.model), dist, *MakeController(s), &log);
  return log.names();
}

RunResult Simulate(const Scenario& s, LogSink* sink, const std::atomic<int>* stop) {
  const auto wall_start = std::chrono::steady_clock::now();
  const double dt = s.physics.dt_s;
  const long long n_steps = StepCount(s);
  const int rotor_count = RotorCount(s.model);
  // The plant flies the scaled airframe; the controller's model of it is s.model (see MakeController).
  const Airframe plant_model = PlantAirframe(s);
  const std::unique_ptr<Plant> plant = MakePlant(s.physics.plant, plant_model, s.physics.translation);
  plant->Reset(InitialState(s.initial));

  // Control every physics step, or held over `control_period` steps when controller.rate_Hz is lower.
  const long long control_period = ControlPeriodSteps(s);
  const std::unique_ptr<Controller> controller = MakeController(s);
  Sensors sensors(s.sensors, s.seed);
  const Actuators actuators(plant_model, dt);
  Disturbances disturbances(s);
  MassProperties mass = AirframeMassProperties(plant_model);
  if (disturbances.UpdateMassProperties(0.0, &mass)) plant->SetMassProperties(mass);
  disturbances.JoinBodies(plant.get());

  LogLayout log;
  const Columns col = DeclareColumns(rotor_count, disturbances, *controller, &log);
  double* v = log.values();
  if (sink != nullptr) sink->Begin(log.names());

  RunResult result;
  result.hover_speed_radps = HoverSpeedRadps(s.model);
  // Sample blocks no longer than the run (samples t = 0 .. n dt): a short run, one case of a sweep, then does not
  // reserve a default-sized block it never fills.
  const size_t block = static_cast<size_t>(std::min<long long>(n_steps + 1, kDefaultSampleBlock));
  AxisMetricsAccumulator m_roll(dt, s.metrics.band_rad, block), m_pitch(dt, s.metrics.band_rad, block),
      m_yaw(dt, s.metrics.band_rad, block);
  double rotor_dev_sq = 0.0;
  const AllocationMatrix allocation = Allocation(plant_model);
  Eigen::Vector3d tau_sq{0.0, 0.0, 0.0};  // Σ over steps of the applied torque² [N² m²]
  const bool free = s.physics.translation == Translation::kFree;
  double pos_max_m = 0.0, pos_sq = 0.0;
  Eigen::Vector2d tau_est_err_sq{0.0, 0.0};
  const bool estimates = controller->estimates_disturbance_torque();

  PlantInput input;
  input.w_radps = RotorSpeeds(rotor_count, result.hover_speed_radps);  // "applied" before the first step: hover
  // Commands reach the motors controller.delay_s later; before the first one arrives they hold hover.
  CommandDelay delay(DelaySteps(s), input.w_radps);
  result.delay_steps = delay.steps();
  // The latest command: the controller's own output, read in place (a copy per step costs more than the PD law).
  const ControlOutput idle;
  const ControlOutput* u = &idle;
  ControlInput ci;
  ci.dt_s = static_cast<double>(control_period) * dt;
  LogRow row;
  double yaw_from_start_rad = 0.0, yaw_last_rad = 0.0;
  // Countdowns to the next control update and the next logged row (a division per step costs more than them).
  long long to_control = 0, to_log = 0;
  const bool logs = sink != nullptr;
  long long k = 0;
  for (;; ++k) {
    const double t = static_cast<double>(k) * dt;
    const RigidState& x = plant->state();
    const Eigen::Matrix3d R_WB = x.q_WB.toRotationMatrix();
    const Euler att = EulerFromRotation(R_WB);
    const Reference ref = ReferenceAt(s.reference, t);

    // Sense and control. input.w_radps still holds the speeds applied over the previous step. No update at the
    // final sample: no step follows it, so its row repeats the last applied speeds.
    const bool control_now = to_control == 0;
    to_control = control_now ? control_period - 1 : to_control - 1;
    if (control_now && k < n_steps) {
      ci.t_s = t;
      sensors.Measure(x, att, &ci.measured);
      ci.reference = ref;
      ci.w_applied_prev_radps = input.w_radps;
      u = &controller->Update(ci);
    }
    // Actuate, then disturb: the loads of this step, and the torque they make about the centre of mass.
    actuators.Apply(delay.Push(u->w_radps), &input.w_radps);
    disturbances.ReadBodies(*plant);
    disturbances.Apply({t, dt, &x, R_WB, &input.w_radps, &mass}, &input.loads, v + col.disturbance);
    const bool log_now = logs && to_log == 0;
    if (logs) to_log = log_now ? s.output.log_every - 1 : to_log - 1;
    // Their torque about the centre of mass, only where it is read: the logged row, an estimate's error.
    const Eigen::Vector3d tau_dist_B =
        log_now || estimates ? LoadTorque_B(input.loads, R_WB) : Eigen::Vector3d::Zero().eval();

    // Record: true errors for the metrics, the row for the log.
    m_roll.Add(ref.attitude.roll_rad - att.roll_rad);
    m_pitch.Add(ref.attitude.pitch_rad - att.pitch_rad);
    m_yaw.Add(WrapAngle(ref.attitude.yaw_rad - att.yaw_rad));
    // Yaw from its start, unwrapped: each step adds the wrapped change, exact while |r|·dt < π.
    if (k > 0) yaw_from_start_rad += WrapAngle(att.yaw_rad - yaw_last_rad);
    yaw_last_rad = att.yaw_rad;
    result.yaw_max_drift_rad = std::max(result.yaw_max_drift_rad, std::abs(yaw_from_start_rad));
    if (free) {
      const double d_m = (ref.p_W - x.p_WB_W).norm();
      pos_max_m = std::max(pos_max_m, d_m);
      pos_sq += d_m * d_m;
    }
    if (log_now) {
      double* st = v + col.state;
      st[0] = t;
      st[1] = att.roll_rad;
      st[2] = att.pitch_rad;
      st[3] = att.yaw_rad;
      for (int i = 0; i < 3; ++i) st[4 + i] = x.w_WB_B[i];
      for (int i = 0; i < 3; ++i) st[7 + i] = x.p_WB_W[i];
      for (int i = 0; i < rotor_count; ++i) v[col.rotors + i] = input.w_radps[i];
      double* cmd = v + col.command;
      cmd[0] = u->cmd.u1_N;
      for (int i = 0; i < 3; ++i) cmd[1 + i] = u->cmd.tau_B[i];
      for (int i = 0; i < 3; ++i) cmd[4 + i] = tau_dist_B[i];
      cmd[7] = u->saturated ? 1.0 : 0.0;
      for (int i = 0; i < col.signal_count; ++i) v[col.signals + i] = u->signal[static_cast<size_t>(i)];
      row.t_s = t;
      row.attitude = att;
      row.w_WB_B = x.w_WB_B;
      row.p_WB_W = x.p_WB_W;
      row.values = v;
      row.count = static_cast<int>(log.names().size());
      sink->Write(row);
    }

    // Check.
    if (std::optional<std::string> why = CheckDivergence(x, att, t, dt)) {
      result.status = RunStatus::kDiverged;
      result.message = std::move(*why);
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
    if (u->saturated) ++result.saturated_steps;
    tau_sq += Allocate(allocation, input.w_radps).tau_B.cwiseAbs2();
    if (estimates) tau_est_err_sq += (u->tau_est_B - tau_dist_B.head<2>()).cwiseAbs2();

    // Step the plant; a disturbance may then change the body's mass properties for the next step.
    plant->Step(input, dt);
    if (disturbances.UpdateMassProperties(t + dt, &mass)) plant->SetMassProperties(mass);
  }

  result.steps = k;
  result.roll = m_roll.Finish();
  result.pitch = m_pitch.Finish();
  result.yaw = m_yaw.Finish();
  const double taken = static_cast<double>(std::max(k, 1LL));  // steps taken (k = 0: nothing accumulated)
  result.rotor_rms_deviation_radps = std::sqrt(rotor_dev_sq / (rotor_count * taken));
  result.time_saturated_s = static_cast<double>(result.saturated_steps) * dt;
  for (int i = 0; i < 3; ++i) result.tau_rms_Nm[static_cast<size_t>(i)] = std::sqrt(tau_sq[i] / taken);
  if (free) {
    result.position_max_error_m = pos_max_m;
    result.position_rms_error_m = std::sqrt(pos_sq / static_cast<double>(k + 1));  // samples t = 0 .. k dt
  }
  if (estimates) {
    result.tau_est_rms_error_x_Nm = std::sqrt(tau_est_err_sq.x() / taken);
    result.tau_est_rms_error_y_Nm = std::sqrt(tau_est_err_sq.y() / taken);
  }
  result.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return result;
}

}  // namespace xquad
