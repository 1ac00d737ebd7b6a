#include "model/aero.h"

namespace xquad {
namespace {

// Velocity of the air past the body point p_B, world frame: the point's velocity minus the wind's [m/s].
Eigen::Vector3d AirRelative_W(const RigidState& x, const Eigen::Matrix3d& R_WB, const Eigen::Vector3d& p_B,
                              const Eigen::Vector3d& v_wind_W) {
  return x.v_WB_W + R_WB * x.w_WB_B.cross(p_B) - v_wind_W;
}

}  // namespace

AeroWrench AddAeroLoads(const AeroConfig& aero, const RotorSet& rotors, const RigidState& x,
                        const Eigen::Matrix3d& R_WB, const RotorSpeeds& w_radps, const Eigen::Vector3d& v_wind_W,
                        Loads* loads) {
  AeroWrench sum;
  auto add = [&](const Eigen::Vector3d& f_W, const Eigen::Vector3d& p_B) {
    loads->AddForce({f_W, ForceFrame::kWorld, p_B});
    sum.f_W += f_W;
    sum.tau_B += p_B.cross(R_WB.transpose() * f_W);
  };
  for (int i = 0; i < rotors.count; ++i) {
    const Eigen::Vector3d p_hub_B = rotors[i].p_BR_B + Eigen::Vector3d(0.0, 0.0, aero.hub_height_m);
    const Eigen::Vector3d v_rel_B = R_WB.transpose() * AirRelative_W(x, R_WB, p_hub_B, v_wind_W);
    // The in-plane part: the rotor disc is normal to body z.
    const Eigen::Vector3d v_perp_B(v_rel_B.x(), v_rel_B.y(), 0.0);
    add(R_WB * (-aero.rotor_drag_kg_per_rad * w_radps[i] * v_perp_B), p_hub_B);
  }
  const Eigen::Vector3d p_cp_B(aero.center_of_pressure_m[0], aero.center_of_pressure_m[1],
                               aero.center_of_pressure_m[2]);
  const Eigen::Vector3d v_rel_W = AirRelative_W(x, R_WB, p_cp_B, v_wind_W);
  const double half_rho_cd_a = 0.5 * aero.air_density_kg_per_m3 * aero.body_drag_coefficient * aero.body_area_m2;
  add(-half_rho_cd_a * v_rel_W.norm() * v_rel_W, p_cp_B);
  return sum;
}

}  // namespace xquad
