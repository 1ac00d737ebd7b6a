#pragma once
// A Bullet dynamics world for bodies that never touch anything. Include only from src/plant/.

#include "config/demand.h"
#include "plant/bullet_common.h"

namespace xquad {

/// btDiscreteDynamicsWorld without its two contact phases, for a world whose every body has an empty shape
/// and no continuous collision detection (both demanded when a body is added). The stock step spends about a
/// quarter of its work there (broadphase bounding boxes, pair dispatch, and a third integration of each body
/// to predict contacts), and for such a world they produce nothing: no pair has a contact, no body sweeps. So
/// the step computes what the stock world computes, bit for bit (a test checks it, with and without a joint).
/// The joints, islands, solver and integration are Bullet's own, untouched. Two differences remain, neither seen
/// by the plant: the broadphase's pairs stay those made when the bodies were added (Bullet also unites islands
/// over them), which gives the same islands while every body is joined to one moving airframe, as in the plant;
/// and a body whose position is no longer finite is not switched off (the run has diverged by then).
class ContactFreeWorld final : public btDiscreteDynamicsWorld {
 public:
  using btDiscreteDynamicsWorld::btDiscreteDynamicsWorld;

  void addRigidBody(btRigidBody* body) override {
    DemandContactFree(*body);
    btDiscreteDynamicsWorld::addRigidBody(body);
  }
  void addRigidBody(btRigidBody* body, int group, int mask) override {
    DemandContactFree(*body);
    btDiscreteDynamicsWorld::addRigidBody(body, group, mask);
  }

  // Empty shapes: no pair can have a contact point, so there is nothing to detect.
  void performDiscreteCollisionDetection() override {}

 protected:
  // No body has a swept sphere (CCD threshold 0): the stock phase only integrates each body once more and
  // discards the result. The hit fraction it resets is reset again before the integration reads it.
  void createPredictiveContacts(btScalar /*dt_s*/) override {}

 private:
  static void DemandContactFree(const btRigidBody& body) {
    XQ_DEMAND(body.getCollisionShape() != nullptr &&
                  body.getCollisionShape()->getShapeType() == EMPTY_SHAPE_PROXYTYPE,
              "a contact-free world's bodies have empty shapes");
    XQ_DEMAND(body.getCcdMotionThreshold() == 0.0, "a contact-free world's bodies have no swept collision (CCD)");
  }
};

}  // namespace xquad
