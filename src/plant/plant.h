#pragma once
// The plant interface: one rigid airframe, advanced by fixed steps. Control never sees what is behind it.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <memory>
#include <string>

#include "model/airframe.h"
#include "model/mixer.h"

namespace xquad {

/// State of the rigid body B in the world W (z up).
struct RigidState {
  Eigen::Vector3d p_WB_W{0.0, 0.0, 0.0};                     ///< position of the centre of mass [m]
  Eigen::Vector3d v_WB_W{0.0, 0.0, 0.0};                     ///< linear velocity [m/s]
  Eigen::Quaterniond q_WB = Eigen::Quaterniond::Identity();  ///< attitude R_WB
  Eigen::Vector3d w_WB_B{0.0, 0.0, 0.0};                     ///< body rates p, q, r [rad/s]
};

/// Frame in which the disturbance force is fixed.
enum class ForceFrame { kWorld, kBody };

/// What acts on the body over one step, held constant over it.
struct PlantInput {
  RotorSpeeds w_radps{};                  ///< applied rotor speeds [rad/s]
  Eigen::Vector3d f_dist{0.0, 0.0, 0.0};  ///< disturbance force, in `dist_frame` [N]
  ForceFrame dist_frame = ForceFrame::kWorld;
  Eigen::Vector3d p_dist_B{0.0, 0.0, 0.0};  ///< point where it acts, body frame [m]
};

/// How translation is treated (SPEC §4).
enum class Translation { kLocked, kFree };

/// A model of the airframe's rigid-body dynamics.
class Plant {
 public:
  virtual ~Plant() = default;
  /// Puts the body in `s`; with locked translation that position is kept.
  virtual void Reset(const RigidState& s) = 0;
  /// Advances the state by one step of dt_s under `in`.
  virtual void Step(const PlantInput& in, double dt_s) = 0;
  /// The current state.
  virtual const RigidState& state() const = 0;
};

/// Plant names accepted by `physics.plant`.
enum class PlantKind { kBullet, kRigid, kPaper };

/// A new plant of the given kind for airframe `a`.
std::unique_ptr<Plant> MakePlant(PlantKind kind, const Airframe& a, Translation translation);

}  // namespace xquad
