#pragma once
// Rotor speeds of one airframe, in its rotor order.

#include <algorithm>
#include <array>

#include "model/airframe.h"

namespace xquad {

/// Speeds of the airframe's rotors, w1 ... wN in its rotor order [rad/s]. Fixed capacity: no allocation.
struct RotorSpeeds {
  std::array<double, kMaxRotors> w{};
  int count = 0;

  RotorSpeeds() = default;
  /// `n` rotors at `w_radps` each.
  RotorSpeeds(int n, double w_radps) : count(n) { std::fill(begin(), end(), w_radps); }
  double& operator[](int i) { return w[static_cast<size_t>(i)]; }
  double operator[](int i) const { return w[static_cast<size_t>(i)]; }
  double* begin() { return w.data(); }
  double* end() { return w.data() + count; }
  const double* begin() const { return w.data(); }
  const double* end() const { return w.data() + count; }
  int size() const { return count; }
  bool operator==(const RotorSpeeds& o) const { return count == o.count && std::equal(begin(), end(), o.begin()); }
};

}  // namespace xquad
