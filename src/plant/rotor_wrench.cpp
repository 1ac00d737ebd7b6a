#include "plant/rotor_wrench.h"

namespace xquad {

RotorLoads SumRotorLoads(const RotorSet& rotors, const RotorSpeeds& w_radps) {
  RotorLoads r;
  // Thrust F_B = (0, 0, T): its torque p × F_B is (p_y T, -p_x T, 0). Written out, this is the same sum as the full
  // cross product: the terms it leaves out are zeros, and a sum that starts at +0 is never -0, so adding a zero of
  // either sign changes no bit.
  for (int i = 0; i < rotors.count; ++i) {
    const Eigen::Vector3d& p_B = rotors[i].p_BR_B;
    const double T_N = RotorThrustN(rotors[i], w_radps[i]);
    r.f_B.z() += T_N;
    r.tau_B.x() += p_B.y() * T_N;
    r.tau_B.y() -= p_B.x() * T_N;
    r.tau_B.z() += RotorDragTorqueNm(rotors[i], w_radps[i]);
  }
  return r;
}

BodyLoads TotalLoads(const RotorSet& rotors, const PlantInput& in, const Eigen::Matrix3d& R_WB) {
  return TotalLoads(SumRotorLoads(rotors, in.w_radps), in.loads, R_WB);
}

}  // namespace xquad
