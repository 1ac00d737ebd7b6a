#include "plant/rigid_plant.h"

#include "model/mass_properties.h"
#include "plant/rk4.h"
#include "plant/rotor_wrench.h"

namespace xquad {
namespace {

// Time derivative of a RigidState; the quaternion's as raw coefficients (x, y, z, w).
struct Derivative {
  Eigen::Vector3d p_dot{0.0, 0.0, 0.0};       // [m/s]
  Eigen::Vector3d v_dot{0.0, 0.0, 0.0};       // [m/s²]
  Eigen::Vector4d q_dot{0.0, 0.0, 0.0, 0.0};  // [1/s]
  Eigen::Vector3d w_dot{0.0, 0.0, 0.0};       // [rad/s²]
};

// x + h·d, the quaternion left unnormalised (RK4 stages are not rotations). Locked, ṗ and v̇ are zero and no stage
// reads p or v: they are left at zero, and Step puts back the step's start plus the zero once (x + h·0 is x, but
// -0 becomes +0). Inlined, so that a chain of advances keeps its values in registers.
template <bool kLocked>
[[gnu::always_inline]] inline RigidState Advance(const RigidState& x, const Derivative& d, double h) {
  RigidState y;
  if constexpr (!kLocked) {
    y.p_WB_W = x.p_WB_W + h * d.p_dot;
    y.v_WB_W = x.v_WB_W + h * d.v_dot;
  }
  y.q_WB.coeffs() = x.q_WB.coeffs() + h * d.q_dot;
  y.w_WB_B = x.w_WB_B + h * d.w_dot;
  return y;
}

// Advance as a type of its own: passed as a function pointer, it was not inlined.
template <bool kLocked>
struct Advancer {
  RigidState operator()(const RigidState& x, const Derivative& d, double h) const { return Advance<kLocked>(x, d, h); }
};

// Newton-Euler of a composite body about its centre of mass C, with the full inertia tensor, in the airframe's
// axes: the loads (about B) are moved to C, and the weight acts at C.
Derivative EvaluateComposite(const RigidPlant::Composite& c, double g_mps2, bool locked, const BodyLoads& loads,
                             const RigidState& x) {
  const Eigen::Matrix3d R_WB = x.q_WB.normalized().toRotationMatrix();
  const Eigen::Vector3d& w = x.w_WB_B;
  const Eigen::Vector3d tau_C_B = loads.tau_B - c.p_BC_B.cross(R_WB.transpose() * loads.f_W);
  Derivative d;
  if (!locked) {
    d.p_dot = x.v_WB_W;
    d.v_dot = loads.f_W / c.mass_kg + Eigen::Vector3d(0.0, 0.0, -g_mps2);
  }
  d.q_dot = 0.5 * (x.q_WB * Eigen::Quaterniond(0.0, w.x(), w.y(), w.z())).coeffs();
  d.w_dot = c.I_C_B_inv * (tau_C_B - w.cross(c.I_C_B * w));
  return d;
}

// Locked, the airframe's own body needs only the loads' torque.
template <bool kLocked>
Derivative Evaluate(const Airframe& a, const RotorLoads& rotor, const Loads& dist, const RigidState& x,
                    const RigidPlant::Composite* composite) {
  const Eigen::Matrix3d R_WB = x.q_WB.normalized().toRotationMatrix();
  if (composite != nullptr)
    return EvaluateComposite(*composite, a.gravity_mps2, kLocked, TotalLoads(rotor, dist, R_WB), x);
  const Eigen::Vector3d I(a.inertia_kgm2[0], a.inertia_kgm2[1], a.inertia_kgm2[2]);  // principal [kg m²]
  const Eigen::Vector3d& w = x.w_WB_B;

  Derivative d;
  if constexpr (!kLocked) {
    d.p_dot = x.v_WB_W;
    d.v_dot = TotalForce_W(rotor, dist, R_WB) / a.mass_kg + Eigen::Vector3d(0.0, 0.0, -a.gravity_mps2);
  }
  d.q_dot = 0.5 * (x.q_WB * Eigen::Quaterniond(0.0, w.x(), w.y(), w.z())).coeffs();
  // Euler's equations in the principal body frame.
  d.w_dot = (TotalTorque_B(rotor, dist, R_WB) - w.cross(I.cwiseProduct(w))).cwiseQuotient(I);
  return d;
}

}  // namespace

RigidPlant::RigidPlant(const Airframe& a, Translation translation)
    : airframe_(a), rotors_(Rotors(a)), translation_(translation) {}

void RigidPlant::Reset(const RigidState& s) {
  state_ = s;
  state_.q_WB.normalize();
  if (composite_) ResetComposite();
}

void RigidPlant::Step(const PlantInput& in, double dt_s) {
  const RotorLoads rotor = SumRotorLoads(rotors_, in.w_radps);  // the speeds are held over the step
  const Composite* composite = composite_ ? &body_ : nullptr;
  if (translation_ == Translation::kLocked) {
    const auto f = [&](const RigidState& x) { return Evaluate<true>(airframe_, rotor, in.loads, x, composite); };
    const Eigen::Vector3d p_WB_W = state_.p_WB_W, v_WB_W = state_.v_WB_W;
    state_ = Rk4Step(state_, dt_s, f, Advancer<true>{});
    state_.p_WB_W = p_WB_W.array() + 0.0;  // what four advances by h·0 give: the same value, -0 as +0
    state_.v_WB_W = v_WB_W.array() + 0.0;
  } else {
    const auto f = [&](const RigidState& x) { return Evaluate<false>(airframe_, rotor, in.loads, x, composite); };
    state_ = Rk4Step(state_, dt_s, f, Advancer<false>{});
  }
  state_.q_WB.normalize();
  if (composite_) airframe_state_ = AirframeState(state_, body_.p_BC_B);
}

}  // namespace xquad

namespace xquad {

void RigidPlant::SetMassProperties(const MassProperties& m) {
  const RigidState airframe = state();  // kept: the airframe's motion is continuous
  airframe_.mass_kg = m.mass_kg;
  airframe_.inertia_kgm2 = {m.I_C_B(0, 0), m.I_C_B(1, 1), m.I_C_B(2, 2)};
  const bool was_composite = composite_;
  composite_ = !IsCentredAndDiagonal(m);
  body_.mass_kg = m.mass_kg;
  body_.I_C_B = m.I_C_B;
  body_.I_C_B_inv = m.I_C_B.inverse();
  body_.p_BC_B = m.p_BC_B;
  if (composite_ || was_composite) Reset(airframe);
  // Locked and the airframe's own again: B is the point that stays put, so no velocity is left from turning about C.
  if (!composite_ && translation_ == Translation::kLocked) state_.v_WB_W.setZero();
}

// The integrated state becomes the centre of mass's (the airframe's kept for state()).
void RigidPlant::ResetComposite() {
  airframe_state_ = state_;
  state_ = CentreOfMassState(airframe_state_, body_.p_BC_B);
  if (translation_ == Translation::kLocked) {  // the centre of mass is what stays put
    state_.v_WB_W.setZero();
    airframe_state_ = AirframeState(state_, body_.p_BC_B);
  }
}

}  // namespace xquad
