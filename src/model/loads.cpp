#include "model/loads.h"

#include "config/demand.h"

namespace xquad {

void Loads::AddForce(const PointForce& f) {
  XQ_DEMAND(force_count < kMaxLoads, "more than kMaxLoads disturbance forces in one step");
  force[static_cast<size_t>(force_count++)] = f;
}

void Loads::AddTorque(const BodyTorque& t) {
  XQ_DEMAND(torque_count < kMaxLoads, "more than kMaxLoads disturbance torques in one step");
  torque[static_cast<size_t>(torque_count++)] = t;
}

Eigen::Vector3d LoadTorque_B(const Loads& loads, const Eigen::Matrix3d& R_WB) {
  // The sum starts at the first term, not at +0: a lone -0 stays -0, as a single load's torque always logged.
  Eigen::Vector3d tau_B = Eigen::Vector3d::Zero();
  bool first = true;
  auto add = [&](const Eigen::Vector3d& t) {
    tau_B = first ? t : Eigen::Vector3d(tau_B + t);
    first = false;
  };
  for (int i = 0; i < loads.force_count; ++i) {
    const PointForce& f = loads.force[static_cast<size_t>(i)];
    add(f.p_B.cross(R_WB.transpose() * Force_W(f, R_WB)));
  }
  for (int i = 0; i < loads.torque_count; ++i) add(Torque_B(loads.torque[static_cast<size_t>(i)], R_WB));
  return tau_B;
}

}  // namespace xquad
