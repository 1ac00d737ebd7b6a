#include "plant/rotor_wrench.h"

namespace xquad {

RotorLoads SumRotorLoads(const RotorSet& rotors, const RotorSpeeds& w_radps) {
  RotorLoads r;
  for (int i = 0; i < rotors.count; ++i) {
    const Eigen::Vector3d F_B(0.0, 0.0, RotorThrustN(rotors[i], w_radps[i]));
    r.f_B += F_B;
    r.tau_B += rotors[i].p_BR_B.cross(F_B);
    r.tau_B.z() += RotorDragTorqueNm(rotors[i], w_radps[i]);
  }
  return r;
}

BodyLoads TotalLoads(const RotorSet& rotors, const PlantInput& in, const Eigen::Matrix3d& R_WB) {
  return TotalLoads(SumRotorLoads(rotors, in.w_radps), in.loads, R_WB);
}

}  // namespace xquad
