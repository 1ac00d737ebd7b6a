#include "disturbance/wind.h"

#include <algorithm>
#include <cmath>

#include "config/demand.h"
#include "model/aero.h"

namespace xquad {
namespace {

bool Given(const std::vector<std::string>& keys, const char* key) {
  return std::find(keys.begin(), keys.end(), key) != keys.end();
}

Eigen::Vector3d Vec(const std::array<double, 3>& a) { return {a[0], a[1], a[2]}; }

// The u axis: the mean wind's horizontal direction, world +x when it has none.
Eigen::Vector3d UAxis_W(const std::array<double, 3>& mean_mps) {
  const Eigen::Vector3d h(mean_mps[0], mean_mps[1], 0.0);
  return h.norm() > 0.0 ? Eigen::Vector3d(h / h.norm()) : Eigen::Vector3d::UnitX();
}

// A unit vector to rounding of the digits a user writes (1e-9 admits [0.7071067812, 0.7071067812, 0]).
bool IsUnit(const std::array<double, 3>& a) { return std::abs(Vec(a).norm() - 1.0) <= 1e-9; }

void CheckTurbulence(const Decoder& d, const std::string& path, const TurbulenceConfig& t,
                     const std::vector<std::string>& given) {
  const auto at = [&](const char* key) { return JoinPath(path, key); };
  const char* intensity[] = {"severity", "w20_mps", "sigma_mps"};
  std::vector<const char*> sources;
  for (const char* k : intensity)
    if (Given(given, k)) sources.push_back(k);
  if (sources.empty()) d.Fail(path, "give the intensity: one of severity (light|moderate|severe), w20_mps, sigma_mps");
  if (sources.size() > 1)
    d.Fail(at(sources[1]), fmt::format("give one of severity, w20_mps, sigma_mps (also {} given)", sources[0]));
  if (Given(given, "w20_mps") && !(t.w20_mps > 0.0))
    d.Fail(at("w20_mps"), fmt::format("must be > 0 (got {})", t.w20_mps));
  for (int i = 0; i < 3; ++i) {
    if (Given(given, "sigma_mps") && !(t.sigma_mps[i] >= 0.0))
      d.Fail(at("sigma_mps"), fmt::format("each must be >= 0 (got {})", t.sigma_mps[i]));
    if (Given(given, "length_m") && !(t.length_m[i] > 0.0))
      d.Fail(at("length_m"), fmt::format("each must be > 0 (got {})", t.length_m[i]));
  }
  const bool needs_altitude = !Given(given, "sigma_mps") || !Given(given, "length_m");
  if (needs_altitude && !Given(given, "altitude_m"))
    d.Fail(path, "missing altitude_m (the scales and intensities below 1000 ft depend on it)");
  if (!needs_altitude && Given(given, "altitude_m"))
    d.Fail(at("altitude_m"), "not used when sigma_mps and length_m are both given");
  if (Given(given, "altitude_m") && !(t.altitude_m >= kDrydenMinAltitudeM && t.altitude_m <= kDrydenMaxAltitudeM))
    d.Fail(at("altitude_m"),
           fmt::format("must lie in [{}, {}] m, the standard's low-altitude range of 10 to 1000 ft (got {})",
                       kDrydenMinAltitudeM, kDrydenMaxAltitudeM, t.altitude_m));
  if (Given(given, "airspeed_mps") && !(t.airspeed_mps > 0.0))
    d.Fail(at("airspeed_mps"), fmt::format("must be > 0 (got {})", t.airspeed_mps));
  if (Given(given, "airspeed_mps") && Given(given, "min_airspeed_mps"))
    d.Fail(at("min_airspeed_mps"), "not used when airspeed_mps is given");
  if (!(t.min_airspeed_mps > 0.0))
    d.Fail(at("min_airspeed_mps"), fmt::format("must be > 0 (got {})", t.min_airspeed_mps));
}

void CheckGust(const Decoder& d, const std::string& path, const GustConfig& g, const std::array<double, 3>& mean) {
  const auto at = [&](const char* key) { return JoinPath(path, key); };
  if (!(g.length_m > 0.0)) d.Fail(at("length_m"), fmt::format("must be > 0 (got {})", g.length_m));
  if (!(g.start_s >= 0.0)) d.Fail(at("start_s"), fmt::format("must be >= 0 (got {})", g.start_s));
  if (!(g.speed_mps >= 0.0)) d.Fail(at("speed_mps"), fmt::format("must be >= 0 (got {})", g.speed_mps));
  const bool along_u = g.direction[0] == 0.0 && g.direction[1] == 0.0 && g.direction[2] == 0.0;
  if (!along_u && !IsUnit(g.direction))
    d.Fail(at("direction"), fmt::format("must be a unit vector, or [0, 0, 0] for the mean wind's direction "
                                        "(|direction| = {})",
                                        Vec(g.direction).norm()));
  if (g.speed_mps == 0.0 && Vec(mean).norm() == 0.0)
    d.Fail(at("speed_mps"), "the gust travels at the mean wind speed, which is 0: give speed_mps > 0");
}

class WindParams final : public DisturbanceParams {
 public:
  explicit WindParams(const WindConfig& c) : config_(c) {}
  Json ToJson() const override {
    Json j = {{"mean_mps", config_.mean_mps}};
    if (config_.turbulence) {
      const Json all = Encode(*config_.turbulence);
      Json t = Json::object();
      for (auto& [key, value] : all.items())
        if (Given(config_.turbulence_keys, key.c_str())) t[key] = value;
      j["turbulence"] = t;
    }
    if (config_.gust) j["gust"] = Encode(*config_.gust);
    return j;
  }
  std::unique_ptr<LoadSource> Make(const DisturbanceContext& c) const override {
    return std::make_unique<WindSource>(config_, c);
  }

 private:
  WindConfig config_;
};

std::shared_ptr<const DisturbanceParams> Decode(const Decoder& d, const YAML::Node& n, const std::string& path) {
  d.CheckKeys(n, path, {"mean_mps", "turbulence", "gust"});
  WindConfig c;
  if (n["mean_mps"]) d.Decode(n["mean_mps"], JoinPath(path, "mean_mps"), c.mean_mps);
  if (const YAML::Node t = n["turbulence"]) {
    const std::string tp = JoinPath(path, "turbulence");
    if (!t.IsMap()) d.Fail(tp, "expected a map of keys");
    TurbulenceConfig tc;
    d.Decode(t, tp, tc);
    TurbulenceConfig::Fields(tc, [&](const char* key, auto&) {
      if (t[key]) c.turbulence_keys.emplace_back(key);
    });
    CheckTurbulence(d, tp, tc, c.turbulence_keys);
    c.turbulence = tc;
  }
  if (const YAML::Node g = n["gust"]) {
    const std::string gp = JoinPath(path, "gust");
    if (!g.IsMap()) d.Fail(gp, "expected a map of keys");
    GustConfig gc;
    d.Decode(g, gp, gc);
    CheckGust(d, gp, gc, c.mean_mps);
    c.gust = gc;
  }
  return std::make_shared<WindParams>(c);
}

}  // namespace

ResolvedTurbulence Resolve(const TurbulenceConfig& t, const std::vector<std::string>& given,
                           const std::array<double, 3>& mean_mps) {
  ResolvedTurbulence r;
  if (Given(given, "altitude_m")) {
    const double w20 = Given(given, "w20_mps") ? t.w20_mps : SeverityW20Mps(static_cast<int>(t.severity));
    r.scales = LowAltitudeScales(t.altitude_m, w20);
  }
  if (Given(given, "sigma_mps")) r.scales.sigma_mps = t.sigma_mps;
  if (Given(given, "length_m")) r.scales.length_m = t.length_m;
  // Taylor's frozen field turns lengths into times through V; at hover (V → 0) it would freeze the field, so V
  // has a floor.
  r.airspeed_mps = Given(given, "airspeed_mps") ? t.airspeed_mps : std::max(Vec(mean_mps).norm(), t.min_airspeed_mps);
  return r;
}

WindSource::WindSource(const WindConfig& c, const DisturbanceContext& ctx)
    : config_(c), aero_(ctx.airframe.aero), rotors_(Rotors(ctx.airframe)) {
  const Eigen::Vector3d u = UAxis_W(c.mean_mps);
  R_W_uvw_.col(0) = u;
  R_W_uvw_.col(1) = Eigen::Vector3d::UnitZ().cross(u);
  R_W_uvw_.col(2) = Eigen::Vector3d::UnitZ();
  if (c.turbulence) {
    const ResolvedTurbulence r = Resolve(*c.turbulence, c.turbulence_keys, c.mean_mps);
    turbulence_ = std::make_unique<DrydenTurbulence>(r.scales, r.airspeed_mps, ctx.dt_s, ctx.seed);
  }
  if (c.gust) {
    const bool along_u = Vec(c.gust->direction).norm() == 0.0;
    gust_dir_W_ = along_u ? u : Vec(c.gust->direction);
    gust_speed_mps_ = c.gust->speed_mps > 0.0 ? c.gust->speed_mps : Vec(c.mean_mps).norm();
  }
}

std::vector<std::string> WindSource::channel_names() const {
  return {"wind_x_mps", "wind_y_mps", "wind_z_mps", "aero_fx_N", "aero_fy_N",
          "aero_fz_N",  "aero_mx_Nm", "aero_my_Nm", "aero_mz_Nm"};
}

void WindSource::AddLoads(const DisturbanceInput& in, Loads* loads, double* channels) {
  XQ_DEMAND(in.state != nullptr && in.w_applied_radps != nullptr, "wind needs the state and the applied speeds");
  Eigen::Vector3d v_wind_W = Vec(config_.mean_mps);
  if (turbulence_) v_wind_W += R_W_uvw_ * turbulence_->Step();
  if (config_.gust) {
    const GustConfig& g = *config_.gust;
    v_wind_W += OneMinusCosineGust(g.amplitude_mps, g.length_m, gust_speed_mps_, g.start_s, in.t_s) * gust_dir_W_;
  }
  const AeroWrench w = AddAeroLoads(aero_, rotors_, *in.state, in.R_WB, *in.w_applied_radps, v_wind_W, loads);
  for (int i = 0; i < 3; ++i) {
    channels[i] = v_wind_W[i];
    channels[3 + i] = w.f_W[i];
    channels[6 + i] = w.tau_B[i];
  }
}

DisturbanceRow WindRow() {
  return {"wind",
          "steady wind plus Dryden turbulence (MIL-F-8785C) and a 1-cosine gust, through the airframe's aero model",
          Decode};
}

}  // namespace xquad
