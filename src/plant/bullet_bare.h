#pragma once
// The least a Bullet step can cost: the Bullet plant's world and forces, without controller, mixer or logging.
// For `xquad bench`, which compares the full step loop with this. Bullet types stay in the .cpp.

#include "model/airframe.h"
#include "plant/plant.h"

namespace xquad {

/// Builds the Bullet plant's world (one btRigidBody in a btDiscreteDynamicsWorld, same settings) with the body
/// at rest at the origin, level, then takes `steps` steps of dt_s [s] under the constant input `in`: each step
/// N rotor forces and the first disturbance force (N + 1 applyForce; none given: a zero force), the summed drag torque
/// (1 applyTorque), then stepSimulation(dt_s, 0, dt_s). Translation is free (no reset after the step). Returns the
/// final state, so the work cannot be optimised away; it equals BulletPlant(a, Translation::kFree) under the same
/// steps.
RigidState RunBareBulletSteps(const Airframe& a, const PlantInput& in, double dt_s, long long steps);

/// The version of the Bullet headers built against, e.g. 324 for 3.24.
int BulletVersion();

}  // namespace xquad
