#include "plant/rotor_wrench.h"

namespace xquad {

BodyLoads TotalLoads(const RotorSet& rotors, const PlantInput& in, const Eigen::Matrix3d& R_WB) {
  Eigen::Vector3d f_B = Eigen::Vector3d::Zero();
  Eigen::Vector3d tau_B = Eigen::Vector3d::Zero();
  for (int i = 0; i < rotors.count; ++i) {
    const Eigen::Vector3d F_B(0.0, 0.0, RotorThrustN(rotors[i], in.w_radps[i]));
    f_B += F_B;
    tau_B += rotors[i].p_BR_B.cross(F_B);
    tau_B.z() += RotorDragTorqueNm(rotors[i], in.w_radps[i]);
  }
  Eigen::Vector3d f_W = R_WB * f_B;
  for (int i = 0; i < in.loads.force_count; ++i) {
    const PointForce& f = in.loads.force[static_cast<size_t>(i)];
    const Eigen::Vector3d fd_W = Force_W(f, R_WB);
    tau_B += f.p_B.cross(R_WB.transpose() * fd_W);
    f_W += fd_W;
  }
  for (int i = 0; i < in.loads.torque_count; ++i) tau_B += Torque_B(in.loads.torque[static_cast<size_t>(i)], R_WB);
  return {f_W, tau_B};
}

}  // namespace xquad
