#include "plant/bullet_bare.h"

#include "plant/bullet_common.h"
#include "plant/rotor_wrench.h"

namespace xquad {

RigidState RunBareBulletSteps(const Airframe& a, const PlantInput& in, double dt_s, long long steps) {
  // The world of BulletPlant, built the same way (bullet_plant.cpp), but the stock btDiscreteDynamicsWorld with
  // its contact phases (BulletPlant's ContactFreeWorld leaves them out): this loop is the yardstick of plain Bullet.
  btDefaultCollisionConfiguration collision_config{ContactFreeCollisionInfo()};
  btCollisionDispatcher dispatcher(&collision_config);
  btDbvtBroadphase broadphase;
  btSequentialImpulseConstraintSolver solver;
  btDiscreteDynamicsWorld world(&dispatcher, &broadphase, &solver, &collision_config);
  btEmptyShape shape;
  world.setGravity(btVector3(0.0, 0.0, -a.gravity_mps2));
  const btVector3 inertia(a.inertia_kgm2[0], a.inertia_kgm2[1], a.inertia_kgm2[2]);
  btRigidBody::btRigidBodyConstructionInfo info(a.mass_kg, nullptr, &shape, inertia);
  info.m_linearDamping = 0.0;
  info.m_angularDamping = 0.0;
  info.m_linearSleepingThreshold = 0.0;
  info.m_angularSleepingThreshold = 0.0;
  btRigidBody body(info);
  body.setActivationState(DISABLE_DEACTIVATION);
  body.setFlags(body.getFlags() | BT_ENABLE_GYROSCOPIC_FORCE_IMPLICIT_BODY);
  world.addRigidBody(&body);

  // The input is constant: body-frame loads once, in the order BulletPlant::Step sums them.
  const RotorSet rotors = Rotors(a);
  btVector3 F_B[kMaxRotors], p_BRi_B[kMaxRotors];  // thrust [N], arm [m], per rotor
  double q_drag_B = 0.0;                           // summed drag torque about body z [N m]
  for (int i = 0; i < rotors.count; ++i) {
    F_B[i] = btVector3(0.0, 0.0, RotorThrustN(rotors[i], in.w_radps[i]));
    p_BRi_B[i] = ToBt(rotors[i].p_BR_B);
    q_drag_B += RotorDragTorqueNm(rotors[i], in.w_radps[i]);
  }
  const btVector3 tau_drag_B(0.0, 0.0, q_drag_B);
  const PointForce dist = in.loads.force_count > 0 ? in.loads.force[0] : PointForce{};
  const btVector3 f_dist = ToBt(dist.f);
  const btVector3 p_dist_B = ToBt(dist.p_B);
  const bool dist_in_world = dist.frame == ForceFrame::kWorld;

  for (long long k = 0; k < steps; ++k) {
    const btMatrix3x3& R_WB = body.getWorldTransform().getBasis();
    for (int i = 0; i < rotors.count; ++i) body.applyForce(R_WB * F_B[i], R_WB * p_BRi_B[i]);
    body.applyTorque(R_WB * tau_drag_B);
    body.applyForce(dist_in_world ? f_dist : R_WB * f_dist, R_WB * p_dist_B);
    world.stepSimulation(dt_s, 0, dt_s);
  }

  RigidState s;
  const btTransform& tr = body.getWorldTransform();
  const btQuaternion q = tr.getRotation();
  s.p_WB_W = FromBt(tr.getOrigin());
  s.v_WB_W = FromBt(body.getLinearVelocity());
  s.q_WB = Eigen::Quaterniond(q.w(), q.x(), q.y(), q.z());
  s.w_WB_B = FromBt(tr.getBasis().transpose() * body.getAngularVelocity());
  world.removeRigidBody(&body);
  return s;
}

int BulletVersion() { return btGetVersion(); }

}  // namespace xquad
