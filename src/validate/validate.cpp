#include "validate/validate.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "io/summary.h"
#include "model/attitude.h"

namespace xquad {
namespace {

// One logged step: the true attitude and body rates.
struct Sample {
  Eigen::Vector3d rpy_rad;  // roll, pitch, yaw [rad]
  Eigen::Vector3d w_WB_B;   // [rad/s]
};

// Keeps every step of a run.
class Recorder final : public LogSink {
 public:
  explicit Recorder(long long steps) { samples.reserve(static_cast<std::size_t>(steps) + 1); }
  void Write(const LogRow& row) override {
    samples.push_back({{row.attitude.roll_rad, row.attitude.pitch_rad, row.attitude.yaw_rad}, row.w_WB_B});
  }
  std::vector<Sample> samples;
};

struct Trajectory {
  RunResult result;
  std::vector<Sample> samples;
};

Trajectory Run(const Scenario& base, PlantKind plant, double dt_s, const std::atomic<int>* stop) {
  Scenario s = base;
  s.physics.plant = plant;
  s.physics.dt_s = dt_s;
  s.output.log_every = 1;
  Recorder rec(StepCount(s));
  RunResult r = Simulate(s, &rec, stop);
  return {std::move(r), std::move(rec.samples)};
}

// Max |a - b| per component over the steps both runs reached.
TrajectoryDiff Diff(const Trajectory& a, const Trajectory& b) {
  TrajectoryDiff d;
  const std::size_t n = std::min(a.samples.size(), b.samples.size());
  for (std::size_t k = 0; k < n; ++k) {
    const Sample& x = a.samples[k];
    const Sample& y = b.samples[k];
    for (int i = 0; i < 3; ++i) {
      const double da = WrapAngle(x.rpy_rad[i] - y.rpy_rad[i]);  // roll and yaw wrap at ±π
      d.angle_rad[i] = std::max(d.angle_rad[i], std::abs(da));
      d.rate_radps[i] = std::max(d.rate_radps[i], std::abs(x.w_WB_B[i] - y.w_WB_B[i]));
    }
  }
  return d;
}

double MaxOf(const std::array<double, 3>& v) { return *std::max_element(v.begin(), v.end()); }

nlohmann::ordered_json DiffJson(const TrajectoryDiff& d) {
  return {{"roll_rad", d.angle_rad[0]}, {"pitch_rad", d.angle_rad[1]}, {"yaw_rad", d.angle_rad[2]},
          {"p_radps", d.rate_radps[0]}, {"q_radps", d.rate_radps[1]},  {"r_radps", d.rate_radps[2]}};
}

std::string DiffRow(const std::string& label, const TrajectoryDiff& d) {
  return fmt::format("| {} | {:.3e} | {:.3e} | {:.3e} | {:.3e} | {:.3e} | {:.3e} |\n", label, d.angle_rad[0],
                     d.angle_rad[1], d.angle_rad[2], d.rate_radps[0], d.rate_radps[1], d.rate_radps[2]);
}

}  // namespace

const char* AxisName(int axis) {
  static const char* const kNames[] = {"roll", "pitch", "yaw"};
  return kNames[axis];
}

TrajectoryDiff ComparePlants(const Scenario& s, PlantKind a, PlantKind b) {
  return Diff(Run(s, a, s.physics.dt_s, nullptr), Run(s, b, s.physics.dt_s, nullptr));
}

ValidationResult Validate(const Scenario& s, const std::atomic<int>* stop) {
  ValidationResult r;
  const double dt = s.physics.dt_s;
  // Reference and paper model at the scenario's dt.
  const Trajectory rigid = Run(s, PlantKind::kRigid, dt, stop);
  const Trajectory paper = Run(s, PlantKind::kPaper, dt, stop);
  r.paper_vs_rigid = Diff(paper, rigid);
  // The first run that did not end ok sets the status; an interruption wins.
  const auto note = [&r](const RunResult& run) {
    if (run.status != RunStatus::kOk && r.status != RunStatus::kInterrupted) {
      r.status = run.status;
      r.message = run.message;
    }
  };
  note(rigid.result);
  note(paper.result);

  // The axis that moves most, and the rigid run's peak rate and angular acceleration (for the tolerance).
  std::array<double, 3> peak{0.0, 0.0, 0.0};
  for (std::size_t k = 0; k < rigid.samples.size(); ++k) {
    const Sample& x = rigid.samples[k];
    for (int i = 0; i < 3; ++i) peak[i] = std::max(peak[i], std::abs(x.rpy_rad[i]));
    r.peak_rate_radps = std::max(r.peak_rate_radps, x.w_WB_B.norm());
    if (k == 0) continue;
    const double accel = (x.w_WB_B - rigid.samples[k - 1].w_WB_B).norm() / dt;
    r.peak_accel_radps2 = std::max(r.peak_accel_radps2, accel);
  }
  r.axis = static_cast<int>(std::max_element(peak.begin(), peak.end()) - peak.begin());
  r.axis_peak_rad = peak[r.axis];

  // Convergence study: bullet vs rigid at dt, dt/2, dt/4, each pair at the same dt (same control sampling).
  for (int level = 0; level < 3; ++level) {
    const double h = dt / static_cast<double>(1 << level);
    const Trajectory bullet = Run(s, PlantKind::kBullet, h, stop);
    r.levels[level].dt_s = h;
    if (level == 0) {
      r.levels[level].bullet_vs_rigid = Diff(bullet, rigid);
    } else {
      const Trajectory rigid_h = Run(s, PlantKind::kRigid, h, stop);
      r.levels[level].bullet_vs_rigid = Diff(bullet, rigid_h);
      note(rigid_h.result);
    }
    note(bullet.result);
  }

  // Observed order on the axis that moves most: log2 of successive ratios.
  const auto axis_diff = [&](int level) { return r.levels[level].bullet_vs_rigid.angle_rad[r.axis]; };
  for (int i = 0; i < 2; ++i) {
    if (axis_diff(i + 1) > kRoundingFloorRad) r.order[i] = std::log2(axis_diff(i) / axis_diff(i + 1));
  }
  r.agree_to_rounding = axis_diff(0) <= kRoundingFloorRad;
  r.first_order = r.agree_to_rounding ||
                  std::all_of(r.order.begin(), r.order.end(),
                              [](const std::optional<double>& p) { return p && std::abs(*p - 1.0) <= kOrderBand; });

  // Tolerance at dt: one step's worth of change at the fastest rate (README, "Cross-validation"), never
  // below the rounding floor (a body at rest has no rate to scale by).
  r.angle_tol_rad = std::max(dt * r.peak_rate_radps, kRoundingFloorRad);
  r.rate_tol_radps = std::max(dt * r.peak_accel_radps2, kRoundingFloorRad);
  const TrajectoryDiff& d0 = r.levels[0].bullet_vs_rigid;
  r.within_tolerance = MaxOf(d0.angle_rad) <= r.angle_tol_rad && MaxOf(d0.rate_radps) <= r.rate_tol_radps;
  r.passed = r.status == RunStatus::kOk && r.within_tolerance && r.first_order;
  return r;
}

nlohmann::ordered_json ValidationJson(const Scenario& s, const ValidationResult& r) {
  nlohmann::ordered_json levels = nlohmann::ordered_json::array();
  for (const ConvergenceLevel& l : r.levels) {
    levels.push_back({{"dt_s", l.dt_s},
                      {"axis_diff_rad", l.bullet_vs_rigid.angle_rad[r.axis]},
                      {"bullet_vs_rigid", DiffJson(l.bullet_vs_rigid)}});
  }
  nlohmann::ordered_json j;
  j["status"] = RunStatusName(r.status);
  if (!r.message.empty()) j["message"] = r.message;
  j["passed"] = r.passed;
  j["checks"] = {{"within_tolerance", r.within_tolerance},
                 {"first_order", r.first_order},
                 {"agree_to_rounding", r.agree_to_rounding}};
  j["dt_s"] = s.physics.dt_s;
  j["bullet_vs_rigid"] = DiffJson(r.levels[0].bullet_vs_rigid);
  j["paper_vs_rigid"] = DiffJson(r.paper_vs_rigid);
  j["tolerance"] = {{"angle_rad", r.angle_tol_rad},           {"rate_radps", r.rate_tol_radps},
                    {"peak_rate_radps", r.peak_rate_radps},   {"peak_angular_accel_radps2", r.peak_accel_radps2},
                    {"order_min", 1.0 - kOrderBand},          {"order_max", 1.0 + kOrderBand},
                    {"rounding_floor_rad", kRoundingFloorRad}};
  j["convergence"] = {{"axis", AxisName(r.axis)},
                      {"axis_peak_rad", r.axis_peak_rad},
                      {"levels", levels},
                      {"observed_order", {OrNull(r.order[0]), OrNull(r.order[1])}}};
  j["scenario"] = ScenarioToJson(s);
  return j;
}

std::string ValidationReport(const Scenario& s, const ValidationResult& r) {
  std::string md = fmt::format("# Cross-validation: {}\n\n", s.name);
  md += fmt::format("dt = {} s, {} s simulated; the axis that moves most is {} (peak {:.4f} rad).\n\n", s.physics.dt_s,
                    s.duration_s, AxisName(r.axis), r.axis_peak_rad);
  md += "| max abs difference | roll [rad] | pitch [rad] | yaw [rad] | p [rad/s] | q [rad/s] | r [rad/s] |\n";
  md += "|---|---|---|---|---|---|---|\n";
  md += DiffRow("bullet vs rigid", r.levels[0].bullet_vs_rigid);
  md += DiffRow("paper vs rigid", r.paper_vs_rigid);
  md += fmt::format("| tolerance, bullet vs rigid | {0:.3e} | {0:.3e} | {0:.3e} | {1:.3e} | {1:.3e} | {1:.3e} |\n\n",
                    r.angle_tol_rad, r.rate_tol_radps);
  md += fmt::format("| dt [s] | bullet vs rigid, {} [rad] | observed order |\n|---|---|---|\n", AxisName(r.axis));
  for (int level = 0; level < 3; ++level) {
    const std::optional<double> p = level > 0 ? r.order[level - 1] : std::nullopt;
    const std::string order = level == 0 ? "" : p ? fmt::format("{:.3f}", *p) : "n/a";
    md += fmt::format("| {} | {:.3e} | {} |\n", r.levels[level].dt_s, r.levels[level].bullet_vs_rigid.angle_rad[r.axis],
                      order);
  }
  md += fmt::format(
      "\nTolerance: bullet vs rigid at dt within dt·max|w_B| = {:.3e} rad on every angle and dt·max|dw_B/dt| = "
      "{:.3e} rad/s on every body rate (one step's worth of change at the fastest rate: the bias of a first-order "
      "integrator under a stable loop; free tumbling accumulates more), and the observed order within 1 ± {} "
      "(Bullet's integrator is first order). paper vs rigid is a model difference, reported, not checked.\n\n",
      r.angle_tol_rad, r.rate_tol_radps, kOrderBand);
  std::string verdict = r.passed ? "PASS" : "FAIL";
  if (r.status != RunStatus::kOk) verdict += fmt::format(" ({}: {})", RunStatusName(r.status), r.message);
  if (!r.within_tolerance) verdict += " - bullet vs rigid beyond its tolerance";
  if (!r.first_order) verdict += " - not first order";
  if (r.agree_to_rounding)
    verdict += fmt::format(" - bullet and rigid agree below {} rad: no order to observe", kRoundingFloorRad);
  md += fmt::format("Result: **{}**\n", verdict);
  return md;
}

}  // namespace xquad
