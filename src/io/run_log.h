#pragma once
// A finished run as the renderer reads it: RUNDIR/timeseries.csv (the logged states) and RUNDIR/summary.json
// (the airframe, the disturbances, the controller, the reference).

#include <Eigen/Core>
#include <array>
#include <cstdint>

#include "control/reference.h"
#include "model/attitude.h"

namespace xquad {

/// One rotor as drawn: where its hub is and which way it spins.
struct RenderRotor {
  Eigen::Vector3d p_BR_B = Eigen::Vector3d::Zero();  ///< hub position, body frame FLU [m]
  bool ccw = true;                                   ///< counter-clockwise seen from above (else clockwise)
};

/// The x4 layout's rotors on arms of `arm_m` [m], in the airframe's order (rotor 1 front-left, counter-clockwise).
std::vector<RenderRotor> X4RenderRotors(double arm_m);

/// What does not change during a run: the airframe's rotors, where and how the disturbance acts, the arrows'
/// scales, the ground.
struct RenderScene {
  std::vector<RenderRotor> rotors = X4RenderRotors(0.27);  ///< in log order: rotor i's speed is w{i+1}_radps
  bool has_point_force = true;                             ///< false: no disturbance arrow, marker or HUD bar
  std::array<double, 2> offset_m{0.0, 0.19};               ///< disturbance point (x, y) in the body frame [m]
  bool force_in_body_frame = false;                        ///< the force is along -z of the body (else of the world)
  double arrow_m_per_N = 1.0;                              ///< disturbance arrow length per newton [m/N]
  double hover_radps = 0.0;      ///< HUD rotor bars are full at 2x this [rad/s]; 0: no rotor bars
  bool has_wind = false;         ///< the log has wind_{x,y,z}_mps: a wind arrow above the airframe
  double wind_m_per_mps = 0.05;  ///< wind arrow length per m/s of wind [m/(m/s)]
  bool has_payload = false;      ///< the log has payload_mass_kg: a box at payload_offset_m while it is carried
  std::array<double, 3> payload_offset_m{0.0, 0.0, 0.0};  ///< where the payload hangs, body frame [m]
  bool has_slung = false;  ///< the log has slung_d{x,y,z}_m: a rod from slung_attach_m and a sphere at its end
  std::array<double, 3> slung_attach_m{0.0, 0.0, 0.0};  ///< the rod's joint, body frame from B [m]
  double slung_radius_m = 0.02;                         ///< the sphere's radius [m]
  double slung_reach_m = 0.0;  ///< the farthest the sphere's surface gets from B: |attach_m| + rod_m + radius_m [m]
  double ground_z_m = -0.35;   ///< height of the ground grid, world frame [m]
};

/// One logged state, as read from timeseries.csv.
struct RenderPose {
  Euler attitude;                                        ///< ZYX Euler angles, R_WB = Rz Ry Rx
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();         ///< body position, world frame ENU-like, z up [m]
  std::vector<double> w_radps;                           ///< rotor speeds, one per scene rotor [rad/s]
  double dist_N = 0.0;                                   ///< Dis(t): the force is (0, 0, -Dis) in its frame [N]
  double progress = -1.0;                                ///< 0..1 draws a HUD time bar; < 0 none
  Eigen::Vector3d wind_W_mps = Eigen::Vector3d::Zero();  ///< wind at the centre of mass, world frame [m/s]
  double payload_kg = 0.0;                               ///< payload mass still carried [kg]
  Eigen::Vector3d p_BS_W = Eigen::Vector3d::Zero();  ///< a slung sphere's centre from the body position, world axes [m]
};

/// The logged states of a run, in time order, and what the scene and the HUD need from its summary.
struct RunLog {
  RenderScene scene;
  std::vector<double> t_s;
  std::vector<RenderPose> poses;
  std::vector<double> roll_error_rad;   ///< reference − state at each row [rad]
  std::vector<double> pitch_error_rad;  ///< reference − state at each row [rad]
  std::string controller;               ///< what flew it, e.g. "pd_afc (paper, Csens 0.18)"
  std::string plant;                    ///< bullet, rigid or paper
  std::string csv_path;                 ///< where the states came from, for error messages
  std::string summary_path;
};

/// What the reader takes from summary.json besides the scene: the attitude reference, whether a payload or a
/// slung load flew.
struct SummaryFacts {
  ReferenceConfig reference;
  bool payload = false;
  bool slung = false;
};

/// The largest summary.json the reader takes [bytes]: a summary is a few kB; beyond this it is not one.
inline constexpr std::uintmax_t kMaxSummaryBytes = std::uintmax_t{16} << 20;

/// Parses summary.json's text (`path` for messages) into `log`'s scene, controller and plant. Throws InputError.
SummaryFacts ParseRunSummary(const std::string& json_text, const std::string& path, RunLog* log);

/// Parses timeseries.csv's text (`log->csv_path` for messages) into `log`'s rows, with the scene that
/// ParseRunSummary filled in. Throws InputError.
void ParseRunTimeseries(const std::string& csv_text, const SummaryFacts& facts, RunLog* log);

/// Reads RUNDIR/timeseries.csv and RUNDIR/summary.json. Throws InputError naming the file on bad input.
/// A last row with a non-finite value (a diverged run's) is dropped; a non-finite value on an earlier row is bad
/// input. Optional columns, each group all present or all absent (some of a group is bad input): the first
/// wind entry's wind_{x,y,z}_mps, a payload's payload_mass_kg, the first slung load's slung_d{x,y,z}_m, an outer
/// loop's roll_des_rad and pitch_des_rad (the attitude reference it commanded; without them the reference is the
/// summary's `reference`, read through ReferenceConfig's own key list).
RunLog LoadRun(const std::string& run_dir);

/// Checks that `ghost` can be drawn over `main` (the same logged span and rotor count); throws InputError naming
/// the ghost's file and what differs.
void CheckGhost(const RunLog& main, const RunLog& ghost);

/// The largest "round" number (1, 2 or 5 times a power of ten) not above `x` (> 0): arrow scales a reader can
/// read off.
double RoundScaleDown(double x);

}  // namespace xquad
