#pragma once
// `type: wind` — the airframe in moving air: a steady wind (world frame) plus, optionally, Dryden turbulence and a
// 1-cosine gust. At the start of each step it computes the wind at the vehicle and, from the true state and the
// applied rotor speeds, the aerodynamic forces of the airframe's `aero` model (model/aero.h), added as
// world-frame forces at their body points. Logs the wind at the centre of mass (wind_{x,y,z}_mps, world) and
// the aerodynamic force (aero_f{x,y,z}_N, world) and moment about the centre of mass (aero_m{x,y,z}_Nm, body).

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "disturbance/disturbance_registry.h"
#include "disturbance/dryden.h"
#include "disturbance/gust.h"
#include "model/airframe.h"

namespace xquad {

/// The standard's turbulence levels, by the wind speed at 20 ft: 15, 30, 45 kt.
enum class Severity { kLight = 1, kModerate = 2, kSevere = 3 };
inline constexpr std::pair<Severity, const char*> kSeverityNames[] = {
    {Severity::kLight, "light"}, {Severity::kModerate, "moderate"}, {Severity::kSevere, "severe"}};
constexpr const auto& EnumNames(Severity) { return kSeverityNames; }

/// Dryden turbulence of a wind entry. The intensities come from one of `severity`, `w20_mps` (with
/// `altitude_m`) or `sigma_mps`; the scale lengths from `length_m` or `altitude_m`. u is along the mean wind's
/// horizontal direction (world +x when it has none), v to its left, w up.
struct TurbulenceConfig {
  Severity severity = Severity::kLight;
  double w20_mps = 0.0;                      ///< wind speed at 20 ft [m/s]
  double altitude_m = 0.0;                   ///< h, 3.048 to 304.8 m (10 to 1000 ft) [m]
  std::array<double, 3> sigma_mps{0, 0, 0};  ///< σ_u, σ_v, σ_w given directly [m/s]
  std::array<double, 3> length_m{0, 0, 0};   ///< L_u, L_v, L_w given directly [m]
  double airspeed_mps = 0.0;                 ///< V; not given: |mean wind|, at least min_airspeed_mps [m/s]
  double min_airspeed_mps = 1.0;             ///< the floor of V at hover [m/s]

  template <class Self, class F>
  static void Fields(Self& s, F&& f) {
    f("severity", s.severity);
    f("w20_mps", s.w20_mps);
    f("altitude_m", s.altitude_m);
    f("sigma_mps", s.sigma_mps);
    f("length_m", s.length_m);
    f("airspeed_mps", s.airspeed_mps);
    f("min_airspeed_mps", s.min_airspeed_mps);
  }
};

/// A wind entry's decoded config; the optional sections are present when given.
struct WindConfig {
  std::array<double, 3> mean_mps{0, 0, 0};  ///< steady wind, world frame [m/s]
  std::optional<TurbulenceConfig> turbulence;
  std::vector<std::string> turbulence_keys;  ///< the keys given, for writing back exactly those
  std::optional<GustConfig> gust;
};

/// What a wind entry's turbulence resolves to.
struct ResolvedTurbulence {
  DrydenScales scales;
  double airspeed_mps = 0.0;  ///< V [m/s]
};
ResolvedTurbulence Resolve(const TurbulenceConfig& t, const std::vector<std::string>& given,
                           const std::array<double, 3>& mean_mps);

class WindSource final : public LoadSource {
 public:
  WindSource(const WindConfig& c, const DisturbanceContext& ctx);
  std::vector<std::string> channel_names() const override;
  void AddLoads(const DisturbanceInput& in, Loads* loads, double* channels) override;

 private:
  WindConfig config_;
  AeroConfig aero_;
  RotorSet rotors_;
  Eigen::Matrix3d R_W_uvw_;  // columns: the u, v, w axes in world
  std::unique_ptr<DrydenTurbulence> turbulence_;
  Eigen::Vector3d gust_dir_W_{0.0, 0.0, 0.0};
  double gust_speed_mps_ = 0.0;  // U
};

/// The registry row of `wind`.
DisturbanceRow WindRow();

}  // namespace xquad
