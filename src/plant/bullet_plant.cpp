#include "plant/bullet_plant.h"

#include <BulletDynamics/MLCPSolvers/btDantzigSolver.h>
#include <BulletDynamics/MLCPSolvers/btMLCPSolver.h>

#include <deque>
#include <memory>
#include <vector>

#include "config/demand.h"
#include "plant/bullet_common.h"
#include "plant/contact_free_world.h"
#include "plant/rotor_wrench.h"

namespace xquad {

namespace {

// The collision configuration and dispatcher of a world. Building a dispatcher fills its table of collision
// algorithms for every pair of shape types (36 x 36 entries), which costs more than a one-step run of a sweep; and
// neither keeps anything of a world once the world's bodies are gone (the dispatcher's manifolds go with their
// pairs). So a thread keeps the last one for its next world (a test checks that a run after others has the bytes of
// the first).
struct Collision {
  btDefaultCollisionConfiguration config{ContactFreeCollisionInfo()};
  btCollisionDispatcher dispatcher{&config};
};

thread_local std::unique_ptr<Collision> spare_collision;

// A thread's spare Collision while a world uses it; back to the spare when the world is gone.
struct CollisionLease {
  std::unique_ptr<Collision> c = spare_collision ? std::move(spare_collision) : std::make_unique<Collision>();
  ~CollisionLease() {
    if (c->dispatcher.getNumManifolds() == 0) spare_collision = std::move(c);
  }
  CollisionLease() = default;
  CollisionLease(const CollisionLease&) = delete;
  CollisionLease& operator=(const CollisionLease&) = delete;
};

}  // namespace

// Everything Bullet, owned here; destroyed in reverse order of construction (the lease last).
struct BulletPlant::World {
  CollisionLease collision;
  btDbvtBroadphase broadphase;
  btSequentialImpulseConstraintSolver solver;
  // With a joint: a tilted rod couples the joint's three rows through an effective-mass matrix of condition
  // 1 + ℓ²/(0.4 r²) (1563 for the shipped sphere), on which sequential impulses leave most of the force unsolved
  // after 10 iterations (and 20 % after 200); a direct (Dantzig) solve of the rows is exact.
  btDantzigSolver dantzig;
  btMLCPSolver direct{&dantzig};
  ContactFreeWorld world{&collision.c->dispatcher, &broadphase, &solver, &collision.c->config};
  btEmptyShape shape;  // no contacts: the body only needs mass and inertia
  std::unique_ptr<btRigidBody> body;
  // Joined bodies (AddBody), their joints to `body` and the joints' force feedback; deques keep addresses.
  std::deque<btRigidBody> extra;
  std::deque<btPoint2PointConstraint> joints;
  std::deque<btJointFeedback> feedback;

  ~World() {
    for (btPoint2PointConstraint& j : joints) world.removeConstraint(&j);
    for (btRigidBody& b : extra) world.removeRigidBody(&b);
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

void BulletPlant::Reset(const RigidState& airframe) {
  // Bullet's body is the composite, in its principal frame at its centre of mass; the airframe's own state is given.
  const RigidState s = composite_ ? ToComposite(airframe) : airframe;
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
  for (size_t i = 0; i < bodies_.size(); ++i) PlaceBody(static_cast<int>(i));
}

void BulletPlant::Step(const PlantInput& in, double dt_s) {
  btRigidBody& body = *world_->body;
  // The airframe's axes, and its points from the centre of mass (both Bullet's own frame without a payload).
  const btMatrix3x3 R_WB = composite_ ? body.getWorldTransform().getBasis() * ToBtMatrix(axes_.R_BP).transpose()
                                      : body.getWorldTransform().getBasis();
  const btVector3 p_BC_B = ToBt(p_BC_B_);  // zero without a payload: p − 0 is p, bit for bit

  // Rotors: thrust along body +z at each arm position; drag torque about body z. applyForce wants
  // the force and the offset from the centre of mass both in world axes.
  double q_drag_B = 0.0;
  for (int i = 0; i < rotors_.count; ++i) {
    const btVector3 F_B(0.0, 0.0, RotorThrustN(rotors_[i], in.w_radps[i]));
    body.applyForce(R_WB * F_B, R_WB * (ToBt(rotors_[i].p_BR_B) - p_BC_B));
    q_drag_B += RotorDragTorqueNm(rotors_[i], in.w_radps[i]);
  }
  body.applyTorque(R_WB * btVector3(0.0, 0.0, q_drag_B));

  // Disturbances: each force at its own point, in the order they were added; the engine takes r × F.
  for (int i = 0; i < in.loads.force_count; ++i) {
    const PointForce& f = in.loads.force[static_cast<size_t>(i)];
    const btVector3 fd_W = f.frame == ForceFrame::kWorld ? ToBt(f.f) : R_WB * ToBt(f.f);
    body.applyForce(fd_W, R_WB * (ToBt(f.p_B) - p_BC_B));
  }
  for (int i = 0; i < in.loads.torque_count; ++i) {
    const BodyTorque& t = in.loads.torque[static_cast<size_t>(i)];
    body.applyTorque(t.frame == ForceFrame::kWorld ? ToBt(t.tau) : R_WB * ToBt(t.tau));
  }

  for (btJointFeedback& fb : world_->feedback) fb = btJointFeedback();  // the solver adds to it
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

void BulletPlant::ReadState() {
  const btRigidBody& body = *world_->body;
  const btTransform& tr = body.getWorldTransform();
  const btQuaternion q = tr.getRotation();
  state_.p_WB_W = FromBt(tr.getOrigin());
  state_.v_WB_W = FromBt(body.getLinearVelocity());
  state_.q_WB = Eigen::Quaterniond(q.w(), q.x(), q.y(), q.z());
  // Bullet keeps ω in world axes; body rates are R_WBᵀ ω_W.
  state_.w_WB_B = FromBt(tr.getBasis().transpose() * body.getAngularVelocity());
  if (composite_) state_ = ToAirframe(state_);
}

}  // namespace xquad

namespace xquad {

// The composite body (centre of mass C, principal frame P) from the airframe's state; ToAirframe inverts it.
RigidState BulletPlant::ToComposite(const RigidState& airframe) const {
  RigidState c = CentreOfMassState(airframe, p_BC_B_);
  if (translation_ == Translation::kLocked) c.v_WB_W.setZero();  // the centre of mass is what stays put
  c.q_WB = Eigen::Quaterniond(airframe.q_WB.toRotationMatrix() * axes_.R_BP).normalized();
  c.w_WB_B = axes_.R_BP.transpose() * airframe.w_WB_B;
  return c;
}

RigidState BulletPlant::ToAirframe(const RigidState& composite) const {
  RigidState b = composite;
  b.q_WB = Eigen::Quaterniond(composite.q_WB.toRotationMatrix() * axes_.R_BP.transpose()).normalized();
  b.w_WB_B = axes_.R_BP * composite.w_WB_B;
  return AirframeState(b, p_BC_B_);
}

void BulletPlant::SetMassProperties(const MassProperties& m) {
  btRigidBody& body = *world_->body;
  const bool composite = !IsCentredAndDiagonal(m);
  if (!composite && !composite_) {  // the airframe's own kind before and after: the frames stay
    body.setMassProps(m.mass_kg, ToBt(m.I_C_B.diagonal()));
    body.updateInertiaTensor();  // the world-frame inverse inertia, at the current attitude
    return;
  }
  // The airframe keeps its pose and motion; Bullet's body moves to the new centre of mass and principal frame,
  // its velocity that of the new centre (v += ω × Δc).
  const RigidState airframe = state_;
  composite_ = composite;
  axes_ = Principal(m.I_C_B);
  p_BC_B_ = m.p_BC_B;
  body.setMassProps(m.mass_kg, ToBt(axes_.moments_kgm2));
  const std::vector<ExtraBody> bodies = bodies_;
  bodies_.clear();  // Reset would re-place them; their joints are kept and re-anchored below
  RigidState placed = airframe;
  // Locked and the airframe's own again: B is the point that stays put, so no velocity is left from turning about C.
  if (!composite_ && translation_ == Translation::kLocked) placed.v_WB_W.setZero();
  Reset(placed);
  bodies_ = bodies;
  // With locked translation Reset has made the new centre of mass the point that stays put.
  for (size_t i = 0; i < bodies_.size(); ++i) world_->joints[i].setPivotA(ToBt(PivotInBody(bodies_[i])));
}

Eigen::Vector3d BulletPlant::PivotInBody(const ExtraBody& b) const {
  return axes_.R_BP.transpose() * (b.p_BA_B - p_BC_B_);
}

int BulletPlant::AddBody(const ExtraBody& b) {
  XQ_DEMAND(b.mass_kg > 0.0 && b.radius_m > 0.0, "a joined body needs a mass and a radius");
  const double I = 0.4 * b.mass_kg * b.radius_m * b.radius_m;  // solid sphere [kg m²]
  btRigidBody::btRigidBodyConstructionInfo info(b.mass_kg, nullptr, &world_->shape, btVector3(I, I, I));
  info.m_linearSleepingThreshold = 0.0;
  info.m_angularSleepingThreshold = 0.0;
  btRigidBody& sphere = world_->extra.emplace_back(info);
  sphere.setActivationState(DISABLE_DEACTIVATION);
  world_->world.addRigidBody(&sphere);
  bodies_.push_back(b);
  const int i = static_cast<int>(bodies_.size()) - 1;
  PlaceBody(i);
  if (world_->joints.empty())
    world_->world.setConstraintSolver(&world_->direct);  // a world without joints keeps its own
  btPoint2PointConstraint& joint =
      world_->joints.emplace_back(*world_->body, sphere, ToBt(PivotInBody(b)), ToBt(b.p_SA_S));
  joint.setJointFeedback(&world_->feedback.emplace_back());
  world_->world.addConstraint(&joint, true);  // the joined pair never collides
  return i;
}

void BulletPlant::PlaceBody(int i) {
  const ExtraBody& b = bodies_[static_cast<size_t>(i)];
  btRigidBody& sphere = world_->extra[static_cast<size_t>(i)];
  const Eigen::Matrix3d R_WB = state_.q_WB.toRotationMatrix();
  const Eigen::Vector3d r_BA_W = R_WB * b.p_BA_B;
  const Eigen::Vector3d p_WA_W = state_.p_WB_W + r_BA_W;
  btTransform tr;
  tr.setRotation(btQuaternion(b.q_WS.x(), b.q_WS.y(), b.q_WS.z(), b.q_WS.w()));
  tr.setOrigin(ToBt(p_WA_W - b.q_WS.toRotationMatrix() * b.p_SA_S));
  sphere.setCenterOfMassTransform(tr);
  // It starts with the velocity of the joint's point, not turning.
  sphere.setLinearVelocity(ToBt(state_.v_WB_W + (R_WB * state_.w_WB_B).cross(r_BA_W)));
  sphere.setAngularVelocity(btVector3(0.0, 0.0, 0.0));
  sphere.clearForces();
}

ExtraBodyState BulletPlant::body_state(int i) const {
  const ExtraBody& b = bodies_[static_cast<size_t>(i)];
  const btRigidBody& sphere = world_->extra[static_cast<size_t>(i)];
  ExtraBodyState s;
  s.p_WS_W = FromBt(sphere.getWorldTransform().getOrigin());
  s.v_WS_W = FromBt(sphere.getLinearVelocity());
  s.p_WA_W = state_.p_WB_W + state_.q_WB.toRotationMatrix() * b.p_BA_B;
  s.f_A_W = FromBt(world_->feedback[static_cast<size_t>(i)].m_appliedForceBodyA);
  return s;
}

void BulletPlant::Pin() {
  btRigidBody& body = *world_->body;
  body.setMassProps(0.0, btVector3(0.0, 0.0, 0.0));  // mass 0: a static body that no force or joint moves
  body.updateInertiaTensor();
  body.setLinearVelocity(btVector3(0.0, 0.0, 0.0));
  body.setAngularVelocity(btVector3(0.0, 0.0, 0.0));
  ReadState();
}

}  // namespace xquad
