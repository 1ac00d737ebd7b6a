#pragma once
// Pipeline stage 1, sense: what the controller measures. The gyro adds a constant bias and seeded white noise
// to the true body rates; attitude, position and velocity are exact.

#include <Eigen/Core>
#include <cstdint>
#include <random>

#include "control/controller.h"
#include "model/state.h"
#include "scenario/scenario.h"

namespace xquad {

class Sensors {
 public:
  /// `seed`: the gyro noise's stream (the scenario's seed).
  Sensors(const SensorsConfig& c, std::uint64_t seed);
  /// Writes into `m` the measurement of true state `x`, whose attitude is `att` (in place: the step loop keeps
  /// one ControlInput, and no copy of the measurement is made per update).
  void Measure(const RigidState& x, const Euler& att, Measurement* m);

 private:
  double noise_radps_;
  Eigen::Vector3d bias_radps_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> unit_normal_{0.0, 1.0};
};

}  // namespace xquad
