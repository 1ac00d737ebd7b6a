#include "plant/contact_free_world.h"

#include <gtest/gtest.h>

#include <BulletDynamics/MLCPSolvers/btDantzigSolver.h>
#include <BulletDynamics/MLCPSolvers/btMLCPSolver.h>

#include <cmath>
#include <cstring>
#include <deque>
#include <vector>

namespace xquad {
namespace {

constexpr double kDt = 0.001;
constexpr int kSteps = 3000;

// A world of type W as the Bullet plant builds one: an airframe-like body, and `spheres` spheres hung from it by
// point-to-point joints `rod_m` below its centre (all at the same place, so their bounding boxes overlap each
// other's and, for a short rod, the airframe's: the stock world pairs them in its broadphase).
template <class W>
struct Setup {
  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher{&config};
  btDbvtBroadphase broadphase;
  btSequentialImpulseConstraintSolver solver;
  btDantzigSolver dantzig;
  btMLCPSolver direct{&dantzig};
  W world{&dispatcher, &broadphase, &solver, &config};
  btEmptyShape shape;
  std::deque<btRigidBody> bodies;
  std::deque<btPoint2PointConstraint> joints;
  std::deque<btJointFeedback> feedback;  // the joints' forces, which the plant logs

  Setup(int spheres, double rod_m) {
    world.setGravity(btVector3(0.0, 0.0, -9.81));
    btRigidBody::btRigidBodyConstructionInfo info(1.05, nullptr, &shape, btVector3(0.012, 0.012, 0.048));
    info.m_linearSleepingThreshold = 0.0;
    info.m_angularSleepingThreshold = 0.0;
    btRigidBody& airframe = bodies.emplace_back(info);
    airframe.setActivationState(DISABLE_DEACTIVATION);
    airframe.setFlags(airframe.getFlags() | BT_ENABLE_GYROSCOPIC_FORCE_IMPLICIT_BODY);
    airframe.setAngularVelocity(btVector3(0.3, -2.0, 5.0));  // tumbling: the gyroscopic term matters
    world.addRigidBody(&airframe);
    for (int i = 0; i < spheres; ++i) {
      btRigidBody::btRigidBodyConstructionInfo s(0.1, nullptr, &shape, btVector3(4e-5, 4e-5, 4e-5));
      s.m_linearSleepingThreshold = 0.0;
      s.m_angularSleepingThreshold = 0.0;
      btRigidBody& sphere = bodies.emplace_back(s);
      sphere.setActivationState(DISABLE_DEACTIVATION);
      sphere.setCenterOfMassTransform(btTransform(btQuaternion::getIdentity(), btVector3(0.0, 0.0, -rod_m)));
      world.addRigidBody(&sphere);
      btPoint2PointConstraint& joint =
          joints.emplace_back(airframe, sphere, btVector3(0.0, 0.0, 0.0), btVector3(0.0, 0.0, rod_m));
      joint.setJointFeedback(&feedback.emplace_back());
      world.addConstraint(&joint, true);
    }
    if (spheres > 0) world.setConstraintSolver(&direct);
  }
  ~Setup() {
    for (btPoint2PointConstraint& j : joints) world.removeConstraint(&j);
    for (btRigidBody& b : bodies) world.removeRigidBody(&b);
  }

  // One step with the plant's kind of loads: an off-centre force in body axes, and a torque; half-way, the
  // airframe's mass and inertia change (a payload dropped), as SetMassProperties does.
  void Step(int k) {
    btRigidBody& airframe = bodies.front();
    if (k == kSteps / 2) {
      airframe.setMassProps(0.9, btVector3(0.010, 0.011, 0.040));
      airframe.updateInertiaTensor();
    }
    for (btJointFeedback& fb : feedback) fb = btJointFeedback();  // the solver adds to it
    const btMatrix3x3& R_WB = airframe.getWorldTransform().getBasis();
    const double f = 10.4 + 0.5 * std::sin(0.01 * k);
    airframe.applyForce(R_WB * btVector3(0.0, 0.0, f), R_WB * btVector3(0.19, 0.19, 0.0));
    airframe.applyTorque(R_WB * btVector3(0.0, 0.0, 1e-3));
    world.stepSimulation(kDt, 0, kDt);
  }

  // Every body's pose and velocities, as raw doubles.
  std::vector<double> State() const {
    std::vector<double> x;
    for (const btRigidBody& b : bodies) {
      const btTransform& tr = b.getWorldTransform();
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) x.push_back(tr.getBasis()[r][c]);
      for (int i = 0; i < 3; ++i) {
        x.push_back(tr.getOrigin()[i]);
        x.push_back(b.getLinearVelocity()[i]);
        x.push_back(b.getAngularVelocity()[i]);
      }
    }
    for (const btJointFeedback& fb : feedback)
      for (int i = 0; i < 3; ++i) x.push_back(fb.m_appliedForceBodyA[i]);
    return x;
  }
};

// Same bits, step by step: the phases it leaves out produce nothing in a contact-free world (exact equality,
// compared as bytes so that even a changed sign of zero or NaN payload would show).
// Returns the stock world's broadphase pairs at the end.
int ExpectSameBitsAsStock(int spheres, double rod_m) {
  Setup<btDiscreteDynamicsWorld> stock(spheres, rod_m);
  Setup<ContactFreeWorld> lean(spheres, rod_m);
  for (int k = 0; k < kSteps; ++k) {
    stock.Step(k);
    lean.Step(k);
    const std::vector<double> a = stock.State(), b = lean.State();
    if (std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) != 0) {
      ADD_FAILURE() << "the states differ after step " << k;
      return -1;
    }
  }
  // The run went somewhere: the airframe turned and fell (so the comparison was not of a body at rest).
  EXPECT_GT(std::abs(stock.State()[0] - 1.0), 1e-3);
  return stock.world.getPairCache()->getNumOverlappingPairs();
}

TEST(ContactFreeWorld, OneBodyStepsLikeTheStockWorldBitForBit) { ExpectSameBitsAsStock(0, 0.0); }

TEST(ContactFreeWorld, JointedBodiesStepLikeTheStockWorldBitForBit) { ExpectSameBitsAsStock(1, 0.5); }

// A 2 cm rod and two spheres in one place: Bullet pads each bounding box by its 2 cm contact threshold, so the
// stock broadphase pairs the bodies (checked), which still gives no contact between empty shapes.
TEST(ContactFreeWorld, OverlappingBodiesStepLikeTheStockWorldBitForBit) {
  EXPECT_GT(ExpectSameBitsAsStock(2, 0.02), 0);
}

TEST(ContactFreeWorldDeathTest, ABodyThatCouldTouchSomethingIsABug) {
  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher(&config);
  btDbvtBroadphase broadphase;
  btSequentialImpulseConstraintSolver solver;
  ContactFreeWorld world(&dispatcher, &broadphase, &solver, &config);
  btSphereShape sphere(0.1);
  btRigidBody body(1.0, nullptr, &sphere, btVector3(1.0, 1.0, 1.0));
  EXPECT_DEATH(world.addRigidBody(&body), "empty shapes");
  btEmptyShape empty;
  btRigidBody swept(1.0, nullptr, &empty, btVector3(1.0, 1.0, 1.0));
  swept.setCcdMotionThreshold(0.01);
  EXPECT_DEATH(world.addRigidBody(&swept), "CCD");
}

}  // namespace
}  // namespace xquad
