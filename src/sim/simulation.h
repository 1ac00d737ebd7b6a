#pragma once
// The step loop: measure, control, mix, disturb, step the plant, log. One scenario, one run.

#include <Eigen/Core>
#include <atomic>
#include <optional>
#include <string>

#include "metrics/metrics.h"
#include "model/attitude.h"
#include "model/mixer.h"
#include "scenario/scenario.h"

namespace xquad {

/// What one logged physics step holds (SPEC §8 timeseries columns).
struct LogRow {
  double t_s = 0.0;
  Euler attitude;                             ///< true attitude [rad]
  Eigen::Vector3d w_WB_B{0.0, 0.0, 0.0};      ///< true body rates [rad/s]
  Eigen::Vector3d p_WB_W{0.0, 0.0, 0.0};      ///< position [m]
  RotorSpeeds w_radps{};                      ///< applied rotor speeds over the step [rad/s]
  double dist_N = 0.0;                        ///< Dis(t) [N]
  Wrench cmd;                                 ///< commanded thrust [N] and torques [N m]
  Eigen::Vector3d tau_dist_B{0.0, 0.0, 0.0};  ///< true disturbance torque p × F, body axes [N m]
  bool saturated = false;                     ///< the mixer clamped a rotor this step
  Eigen::Vector2d w_afc_radps{0.0, 0.0};      ///< paper-form AFC increment, roll and pitch [rad/s]; 0 otherwise
  Eigen::Vector2d tau_est_B{0.0, 0.0};        ///< AFC's estimated disturbance torque, x and y [N m]; 0 without AFC
};

/// Receives every logged row, in step order.
class LogSink {
 public:
  virtual ~LogSink() = default;
  virtual void Write(const LogRow& row) = 0;
};

enum class RunStatus { kOk, kDiverged, kInterrupted };
const char* RunStatusName(RunStatus s);

/// Outcome of one run.
struct RunResult {
  RunStatus status = RunStatus::kOk;
  long long steps = 0;  ///< physics steps taken
  std::string message;  ///< why it diverged or stopped; empty when ok
  AxisMetrics roll, pitch, yaw;
  double rotor_rms_deviation_radps = 0.0;  ///< RMS over the steps taken and the rotors of w_i - w_hover
  double hover_speed_radps = 0.0;
  long long saturated_steps = 0;
  /// Where AFC runs: RMS over steps of estimated minus true disturbance torque, body x and y [N m].
  std::optional<double> tau_est_rms_error_x_Nm, tau_est_rms_error_y_Nm;
  double wall_time_s = 0.0;
};

/// Runs the scenario. `sink` may be null (metrics only). When `stop` becomes non-zero the run ends at
/// the next step boundary with status interrupted.
RunResult Simulate(const Scenario& s, LogSink* sink, const std::atomic<int>* stop = nullptr);

}  // namespace xquad
