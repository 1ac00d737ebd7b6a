#include "plant/bullet_plant.h"

#include "plant/bullet_common.h"
#include "plant/rotor_wrench.h"

namespace xquad {

// Everything Bullet, owned here; destroyed in reverse order of construction.
struct BulletPlant::World {
  btDefaultCollisionConfiguration collision_config{ContactFreeCollisionInfo()};
  btCollisionDispatcher dispatcher{&collision_config};
  btDbvtBroadphase broadphase;
  btSequentialImpulseConstraintSolver solver;
  btDiscreteDynamicsWorld world{&dispatcher, &broadphase, &solver, &collision_config};
  btEmptyShape shape;  // no contacts: the body only needs mass and inertia
  std::unique_ptr<btRigidBody> body;

  ~World() {
    if (body) world.removeRigidBody(body.get());
  }
};

BulletPlant::BulletPlant(const Airframe& a, Translation translation)
    : rotors_(Rotors(a)), translation_(translation), world_(std::make_unique<World>()) {
  world_->world.setGravity(btVector3(0.0, 0.0, -a.gravity_mps2));
  const btVector3 inertia(a.inertia_kgm2[0], a.inertia_kgm2[1], a.inertia_kgm2[2]);
  btRigidBody::btRigidBodyConstructionInfo info(a.mass_kg, nullptr, &world_->shape, inertia);
  info.m_linearDamping = 0.0;
  info.m_angularDamping = 0.0;
  info.m_linearSleepingThreshold = 0.0;
  info.m_angularSleepingThreshold = 0.0;
  world_->body = std::make_unique<btRigidBody>(info);
  world_->body->setActivationState(DISABLE_DEACTIVATION);
  // Bullet's default, stated: the gyroscopic term ω×Iω is integrated implicitly in the body frame.
  world_->body->setFlags(world_->body->getFlags() | BT_ENABLE_GYROSCOPIC_FORCE_IMPLICIT_BODY);
  world_->world.addRigidBody(world_->body.get());
  Reset(RigidState{});
}

BulletPlant::~BulletPlant() = default;

void BulletPlant::Reset(const RigidState& s) {
  btRigidBody& body = *world_->body;
  btTransform tr;
  tr.setOrigin(ToBt(s.p_WB_W));
  tr.setRotation(btQuaternion(s.q_WB.x(), s.q_WB.y(), s.q_WB.z(), s.q_WB.w()));
  // setCenterOfMassTransform, not setWorldTransform: it also updates the world-frame inertia tensor.
  body.setCenterOfMassTransform(tr);
  body.setLinearVelocity(ToBt(s.v_WB_W));
  body.setAngularVelocity(tr.getBasis() * ToBt(s.w_WB_B));
  body.setInterpolationLinearVelocity(body.getLinearVelocity());
  body.setInterpolationAngularVelocity(body.getAngularVelocity());
  body.clearForces();
  p_locked_W_ = s.p_WB_W;
  ReadState();
}

void BulletPlant::Step(const PlantInput& in, double dt_s) {
  btRigidBody& body = *world_->body;
  const btMatrix3x3& R_WB = body.getWorldTransform().getBasis();

  // Rotors: thrust along body +z at each arm position; drag torque about body z. applyForce wants
  // the force and the offset from the centre of mass both in world axes.
  double q_drag_B = 0.0;
  for (int i = 0; i < rotors_.count; ++i) {
    const btVector3 F_B(0.0, 0.0, RotorThrustN(rotors_[i], in.w_radps[i]));
    body.applyForce(R_WB * F_B, R_WB * ToBt(rotors_[i].p_BR_B));
    q_drag_B += RotorDragTorqueNm(rotors_[i], in.w_radps[i]);
  }
  body.applyTorque(R_WB * btVector3(0.0, 0.0, q_drag_B));

  // Disturbances: each force at its own point, in the order they were added; the engine takes r × F.
  for (int i = 0; i < in.loads.force_count; ++i) {
    const PointForce& f = in.loads.force[static_cast<size_t>(i)];
    const btVector3 fd_W = f.frame == ForceFrame::kWorld ? ToBt(f.f) : R_WB * ToBt(f.f);
    body.applyForce(fd_W, R_WB * ToBt(f.p_B));
  }
  for (int i = 0; i < in.loads.torque_count; ++i) {
    const BodyTorque& t = in.loads.torque[static_cast<size_t>(i)];
    body.applyTorque(t.frame == ForceFrame::kWorld ? ToBt(t.tau) : R_WB * ToBt(t.tau));
  }

  world_->world.stepSimulation(dt_s, 0, dt_s);

  // Locked translation: put the centre of mass back; rotation is untouched (never setLinearFactor: it would also scale
  // every off-centre torque).
  if (translation_ == Translation::kLocked) {
    // Only the origin changes, so the world inertia tensor stays valid.
    btTransform tr = body.getWorldTransform();
    tr.setOrigin(ToBt(p_locked_W_));
    body.setWorldTransform(tr);
    body.setLinearVelocity(btVector3(0.0, 0.0, 0.0));
  }
  ReadState();
}

void BulletPlant::SetMassProperties(const MassProperties& m) {
  btRigidBody& body = *world_->body;
  body.setMassProps(m.mass_kg, ToBt(m.inertia_kgm2));
  body.updateInertiaTensor();  // the world-frame inverse inertia, at the current attitude
}

void BulletPlant::ReadState() {
  const btRigidBody& body = *world_->body;
  const btTransform& tr = body.getWorldTransform();
  const btQuaternion q = tr.getRotation();
  state_.p_WB_W = FromBt(tr.getOrigin());
  state_.v_WB_W = FromBt(body.getLinearVelocity());
  state_.q_WB = Eigen::Quaterniond(q.w(), q.x(), q.y(), q.z());
  // Bullet keeps ω in world axes; body rates are R_WBᵀ ω_W.
  state_.w_WB_B = FromBt(tr.getBasis().transpose() * body.getAngularVelocity());
}

}  // namespace xquad
