#pragma once
// The aerodynamic loads on the airframe in a uniform wind: linear rotor drag at each hub (the "rotor drag" of
// Faessler, Franchi, Scaramuzza 2018, IEEE RA-L 3(2), as RotorPy models it) and quadratic body drag at a centre of
// pressure. Both act on the air-relative velocity of their point, which includes the body's rotation.

#include <Eigen/Core>

#include "model/airframe.h"
#include "model/loads.h"
#include "model/rotor_speeds.h"
#include "model/state.h"

namespace xquad {

/// The aerodynamic load of one step, summed, for the log.
struct AeroWrench {
  Eigen::Vector3d f_W{0.0, 0.0, 0.0};    ///< total aerodynamic force, world frame [N]
  Eigen::Vector3d tau_B{0.0, 0.0, 0.0};  ///< its moment about the centre of mass, body axes [N m]
};

/// Adds the aerodynamic forces, as world-frame forces at their body points, for the true state `x` at attitude
/// R_WB, applied rotor speeds `w_radps` and the wind v_wind_W (world frame, m/s) to `loads`; returns their sum.
/// Rotor i: v_rel = v_hub − v_wind with v_hub = v_WB + R_WB (w_WB_B × p_hub_B), F_B = −k_D w_i (v_rel_B)_⊥
/// (the part in the rotor plane), at p_hub_B = p_BR_B + (0, 0, hub_height_m). Body: F = −½ rho C_d A |v_rel| v_rel
/// at the centre of pressure.
AeroWrench AddAeroLoads(const AeroConfig& aero, const RotorSet& rotors, const RigidState& x,
                        const Eigen::Matrix3d& R_WB, const RotorSpeeds& w_radps, const Eigen::Vector3d& v_wind_W,
                        Loads* loads);

}  // namespace xquad
