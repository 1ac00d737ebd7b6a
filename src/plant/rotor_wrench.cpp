#include "plant/rotor_wrench.h"

namespace xquad {

double RotorThrustN(const Airframe& a, double w) { return a.kt_Ns2 * w * w; }

double RotorDragTorqueNm(const Airframe& a, int i, double w) { return -RotorSpinSign(i) * a.kd_Nms2 * w * w; }

Eigen::Vector3d DisturbanceForce_W(const PlantInput& in, const Eigen::Matrix3d& R_WB) {
  return in.dist_frame == ForceFrame::kWorld ? in.f_dist : Eigen::Vector3d(R_WB * in.f_dist);
}

BodyLoads TotalLoads(const Airframe& a, const PlantInput& in, const Eigen::Matrix3d& R_WB) {
  Eigen::Vector3d f_B = Eigen::Vector3d::Zero();
  Eigen::Vector3d tau_B = Eigen::Vector3d::Zero();
  for (int i = 0; i < kRotorCount; ++i) {
    const Eigen::Vector3d F_B(0.0, 0.0, RotorThrustN(a, in.w_radps[i]));
    f_B += F_B;
    tau_B += RotorPosition_B(a, i).cross(F_B);
    tau_B.z() += RotorDragTorqueNm(a, i, in.w_radps[i]);
  }
  const Eigen::Vector3d fd_W = DisturbanceForce_W(in, R_WB);
  tau_B += in.p_dist_B.cross(R_WB.transpose() * fd_W);
  return {R_WB * f_B + fd_W, tau_B};
}

}  // namespace xquad
