// Growth rate of the paper's PD loop under the sine point force, from the Floquet multipliers of its
// pitch-yaw dynamics (src/analysis/floquet.h), over disturbance amplitude and yaw gains, and the thresholds
// where the largest multiplier crosses 1. Built and run by scripts/floquet_map.sh [--rate].

#include <cstdio>
#include <initializer_list>
#include <string>

#include "analysis/floquet.h"

namespace {

using xquad::PitchYawFloquet;
using xquad::PitchYawLoop;

double Rate(const PitchYawLoop& m) { return PitchYawFloquet(m, 5000).growth_rate_per_s; }

// The x in [lo, hi] where Rate crosses 0 (rate(lo) and rate(hi) of opposite signs), by bisection in log x.
template <class Set>
double Threshold(PitchYawLoop m, Set set, double lo, double hi) {
  for (int i = 0; i < 40; ++i) {
    const double mid = std::sqrt(lo * hi);
    set(m, lo);
    const double r_lo = Rate(m);
    set(m, mid);
    ((Rate(m) > 0) == (r_lo > 0) ? lo : hi) = mid;
  }
  return std::sqrt(lo * hi);
}

}  // namespace

int main(int argc, char** argv) {
  // `--rate`: only the growth rate of the paper's case on the rigid body [1/s], for the figure's line.
  if (argc > 1 && std::string(argv[1]) == "--rate") {
    std::printf("%.6f\n", PitchYawFloquet(PitchYawLoop{}).growth_rate_per_s);
    return 0;
  }
  const auto set_amplitude = [](PitchYawLoop& m, double a) { m.amplitude_N = a; };
  const auto set_kd = [](PitchYawLoop& m, double kd) { m.gains.yaw.kd = kd; };
  const auto set_kp = [](PitchYawLoop& m, double kp) { m.gains.yaw.kp = kp; };

  std::printf("# growth rate [1/s] of the largest Floquet multiplier, rigid body (ZYX kinematics)\n");
  std::printf("amplitude_N,yaw_kp,yaw_kd,growth_rate_per_s,abs_mu_max\n");
  for (double a : {0.01, 0.02, 0.03, 0.05, 0.1, 0.2, 0.3})
    for (double kp : {1.368e-4, 1.368e-3})
      for (double kd : {6.84e-5, 1e-3, 3e-3, 1e-2, 3e-2}) {
        PitchYawLoop m;
        m.amplitude_N = a, m.gains.yaw.kp = kp, m.gains.yaw.kd = kd;
        const xquad::FloquetResult f = PitchYawFloquet(m, 5000);
        std::printf("%g,%g,%g,%.6f,%.6f\n", a, kp, kd, f.growth_rate_per_s, std::abs(f.multipliers[0]));
      }

  for (bool kinematics : {true, false}) {
    PitchYawLoop m;
    m.euler_kinematics = kinematics;
    std::printf(
        "# %s: rate at Table 2 %.6f /s; unstable above amplitude %.5f N (Table 2 yaw gains); "
        "stable above yaw kd %.4g N m s/rad at 0.2 N (yaw kp 1.368e-4)\n",
        kinematics ? "rigid" : "eq. 10", Rate(m), Threshold(m, set_amplitude, 1e-3, 0.2),
        Threshold(m, set_kd, 6.84e-5, 0.1));
  }
  PitchYawLoop m;
  m.gains.yaw.kd = 1e-3;
  std::printf("# rigid, yaw kd 1e-3: stable above yaw kp %.4g (0.2 N)\n", Threshold(m, set_kp, 1.368e-4, 1.0));
}
