#include "io/run_log.h"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "config/decode.h"
#include "config/input_error.h"
#include "control/reference.h"
#include "model/airframe.h"

namespace xquad {

namespace fs = std::filesystem;

namespace {

// timeseries.csv can be long (a minute at 1 kHz with every column is ~20 MB); beyond this it is not a log.
constexpr std::uintmax_t kMaxTimeseriesBytes = std::uintmax_t{4} << 30;

std::string ReadWholeFile(const std::string& path, std::uintmax_t max_bytes) {
  std::ifstream in(path, std::ios::binary);
  std::error_code ec;
  if (!in || fs::is_directory(path, ec))
    throw InputError(fmt::format("error: {}: cannot read (is this a run folder of `xquad run`?)", path));
  const std::uintmax_t size = fs::file_size(path, ec);
  if (!ec && size > max_bytes) {
    throw InputError(
        fmt::format("error: {}: {} bytes, more than the limit of {} bytes for this file", path, size, max_bytes));
  }
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::vector<std::string_view> Split(std::string_view line, char sep) {
  std::vector<std::string_view> out;
  size_t start = 0;
  while (true) {
    const size_t end = line.find(sep, start);
    out.push_back(line.substr(start, end == std::string_view::npos ? std::string_view::npos : end - start));
    if (end == std::string_view::npos) break;
    start = end + 1;
  }
  return out;
}

bool ParseDouble(std::string_view s, double* v) {
  while (!s.empty() && (s.back() == '\r' || s.back() == ' ')) s.remove_suffix(1);
  if (s.empty()) return false;
  if (s == "nan" || s == "-nan") return *v = std::nan(""), true;
  if (s == "inf") return *v = HUGE_VAL, true;
  if (s == "-inf") return *v = -HUGE_VAL, true;
  const auto r = std::from_chars(s.data(), s.data() + s.size(), *v);
  return r.ec == std::errc() && r.ptr == s.data() + s.size();
}

// The string at `key` of `obj`; "" when obj is no map or the value is absent or no string (what names a thing the
// reader draws: an unknown name draws nothing).
std::string StringAt(const Json& obj, const char* key) {
  return obj.is_object() && obj.contains(key) && obj[key].is_string() ? obj[key].get<std::string>() : "";
}

// A number at `key` of `obj`, or a located error naming the file and the key path.
double NumberAt(const Json& obj, const char* key, const std::string& path, const std::string& key_path) {
  if (!obj.contains(key)) throw InputError(fmt::format("error: {}: {}: missing", path, key_path));
  if (!obj[key].is_number()) throw InputError(fmt::format("error: {}: {}: not a number", path, key_path));
  return obj[key].get<double>();
}

// A list of `n` numbers at `obj[key]`.
std::vector<double> NumbersAt(const Json& obj, const char* key, size_t n, const std::string& path,
                              const std::string& key_path) {
  if (!obj.contains(key)) throw InputError(fmt::format("error: {}: {}: missing", path, key_path));
  const Json& v = obj[key];
  bool ok = v.is_array() && v.size() == n;
  for (size_t i = 0; ok && i < n; ++i) ok = v[i].is_number() && std::isfinite(v[i].get<double>());
  if (!ok) throw InputError(fmt::format("error: {}: {}: want a list of {} numbers", path, key_path, n));
  return v.get<std::vector<double>>();
}

// The rotors as simulated (`rotors`); older summaries have none: the x4 layout from scenario.model.arm_m.
std::vector<RenderRotor> RotorsOf(const Json& j, const std::string& path) {
  if (!j.contains("rotors")) {
    const Json& model = j["scenario"]["model"];
    const double arm_m = NumberAt(model, "arm_m", path, "scenario.model.arm_m");
    if (!(arm_m > 0.0) || !std::isfinite(arm_m)) {
      throw InputError(fmt::format("error: {}: scenario.model.arm_m: must be a positive number", path));
    }
    return X4RenderRotors(arm_m);
  }
  const Json& list = j["rotors"];
  if (!list.is_array() || list.empty()) throw InputError(fmt::format("error: {}: rotors: want a non-empty list", path));
  std::vector<RenderRotor> rotors;
  for (size_t i = 0; i < list.size(); ++i) {
    const std::string at = fmt::format("rotors.{}", i);
    if (!list[i].is_object()) throw InputError(fmt::format("error: {}: {}: want a map", path, at));
    const std::vector<double> p = NumbersAt(list[i], "position_m", 3, path, at + ".position_m");
    const Json& spin = list[i].contains("spin") ? list[i]["spin"] : Json();
    if (spin != "ccw" && spin != "cw") throw InputError(fmt::format("error: {}: {}.spin: want ccw or cw", path, at));
    rotors.push_back({Eigen::Vector3d(p[0], p[1], p[2]), spin == "ccw"});
  }
  return rotors;
}

// The first point force: the `disturbance:` map (the shorthand), or the first `disturbances:` entry of type
// point_force. None: no arrow.
void PointForceOf(const Json& scenario, const std::string& path, RenderScene* scene) {
  const Json* force = nullptr;
  std::string at;
  if (scenario.contains("disturbance")) {
    force = &scenario["disturbance"];
    at = "scenario.disturbance";
  } else if (scenario.contains("disturbances") && scenario["disturbances"].is_array()) {
    const Json& list = scenario["disturbances"];
    for (size_t i = 0; i < list.size() && force == nullptr; ++i) {
      if (list[i].is_object() && list[i].contains("type") && list[i]["type"] == "point_force") {
        force = &list[i];
        at = fmt::format("scenario.disturbances.{}", i);
      }
    }
  }
  scene->has_point_force = force != nullptr;
  if (force == nullptr) return;
  if (!force->is_object()) throw InputError(fmt::format("error: {}: {}: want a map", path, at));
  const std::vector<double> offset = NumbersAt(*force, "offset_m", 2, path, at + ".offset_m");
  scene->offset_m = {offset[0], offset[1]};
  scene->force_in_body_frame = force->contains("frame") && (*force)["frame"] == "body";
}

// metrics.hover_speed_radps; older summaries: sqrt(m g / (4 kt)) from the x4 model; 0 when neither is there.
double HoverSpeedOf(const Json& j) {
  if (j.contains("metrics") && j["metrics"].contains("hover_speed_radps") &&
      j["metrics"]["hover_speed_radps"].is_number()) {
    return j["metrics"]["hover_speed_radps"].get<double>();
  }
  const Json& m = j["scenario"]["model"];
  const auto number = [&](const char* key) { return m.contains(key) && m[key].is_number(); };
  if (number("mass_kg") && number("gravity_mps2") && number("kt_Ns2") && m["kt_Ns2"].get<double>() > 0) {
    return std::sqrt(m["mass_kg"].get<double>() * m["gravity_mps2"].get<double>() / (4.0 * m["kt_Ns2"].get<double>()));
  }
  return 0.0;
}

// What flew the run, for the HUD: "pd", "pd_afc (paper, Csens 0.18)", "position around indi".
std::string ControllerName(const Json& c) {
  if (!c.is_object() || !c.contains("type") || !c["type"].is_string()) return "?";
  const std::string type = c["type"].get<std::string>();
  if (type == "position" && c.contains("inner")) return "position around " + ControllerName(c["inner"]);
  if (type == "pd_afc" && c.contains("afc") && c["afc"].is_object()) {
    const Json& afc = c["afc"];
    const std::string form = StringAt(afc, "form");
    if (form == "paper" && afc.contains("csens") && afc["csens"].is_number()) {
      return fmt::format("pd_afc (paper, Csens {:g})", afc["csens"].get<double>());
    }
    if (form == "torque" && afc.contains("gain") && afc["gain"].is_number()) {
      return fmt::format("pd_afc (torque, gain {:g})", afc["gain"].get<double>());
    }
  }
  return type;
}

// The summary's `reference` block, which Encode wrote from the scenario's ReferenceConfig, read back through the
// same key list; absent keys keep their defaults, as the scenario loader's do.
ReferenceConfig ReferenceOf(const Json& scenario, const std::string& path) {
  ReferenceConfig c;
  if (scenario.contains("reference")) JsonDecoder(path).Decode(scenario["reference"], "scenario.reference", c);
  return c;
}

// The first `payload` entry's attach point (body frame); false when there is none.
bool PayloadOf(const Json& scenario, const std::string& path, std::array<double, 3>* offset_m) {
  if (!scenario.contains("disturbances") || !scenario["disturbances"].is_array()) return false;
  const Json& list = scenario["disturbances"];
  for (size_t i = 0; i < list.size(); ++i) {
    if (list[i].is_object() && StringAt(list[i], "type") == "payload") {
      const std::vector<double> p =
          NumbersAt(list[i], "offset_m", 3, path, fmt::format("scenario.disturbances.{}.offset_m", i));
      *offset_m = {p[0], p[1], p[2]};
      return true;
    }
  }
  return false;
}

// The first `slung` entry's joint (body frame), sphere radius and how far it reaches from B; false when there is
// none.
bool SlungOf(const Json& scenario, const std::string& path, RenderScene* scene) {
  if (!scenario.contains("disturbances") || !scenario["disturbances"].is_array()) return false;
  const Json& list = scenario["disturbances"];
  for (size_t i = 0; i < list.size(); ++i) {
    if (!list[i].is_object() || StringAt(list[i], "type") != "slung") continue;
    const std::string at = fmt::format("scenario.disturbances.{}", i);
    const std::vector<double> a = NumbersAt(list[i], "attach_m", 3, path, at + ".attach_m");
    const auto positive = [&](const char* key) {
      const double v = NumberAt(list[i], key, path, at + "." + key);
      if (!(v > 0.0) || !std::isfinite(v))
        throw InputError(fmt::format("error: {}: {}.{}: must be > 0", path, at, key));
      return v;
    };
    scene->slung_attach_m = {a[0], a[1], a[2]};
    scene->slung_radius_m = positive("radius_m");
    scene->slung_reach_m = Eigen::Vector3d(a[0], a[1], a[2]).norm() + positive("rod_m") + scene->slung_radius_m;
    return true;
  }
  return false;
}

}  // namespace

SummaryFacts ParseRunSummary(const std::string& json_text, const std::string& path, RunLog* log) {
  Json j;
  try {
    j = Json::parse(json_text);
  } catch (const Json::exception& e) {
    throw InputError(fmt::format("error: {}: not JSON: {}", path, e.what()));
  }
  if (!j.is_object() || !j.contains("scenario") || !j["scenario"].is_object()) {
    throw InputError(fmt::format("error: {}: scenario: missing", path));
  }
  if (!j["scenario"].contains("model") || !j["scenario"]["model"].is_object()) {
    throw InputError(fmt::format("error: {}: scenario.model: missing", path));
  }
  const Json& scenario = j["scenario"];
  log->scene.rotors = RotorsOf(j, path);
  PointForceOf(scenario, path, &log->scene);
  log->scene.hover_radps = HoverSpeedOf(j);
  log->controller = ControllerName(scenario.value("controller", Json()));
  log->plant = scenario.contains("physics") ? StringAt(scenario["physics"], "plant") : "";
  SummaryFacts facts;
  facts.reference = ReferenceOf(scenario, path);
  facts.payload = PayloadOf(scenario, path, &log->scene.payload_offset_m);
  facts.slung = SlungOf(scenario, path, &log->scene);
  return facts;
}

RunLog LoadRun(const std::string& run_dir) {
  RunLog log;
  log.csv_path = (fs::path(run_dir) / "timeseries.csv").string();
  log.summary_path = (fs::path(run_dir) / "summary.json").string();
  const std::string text = ReadWholeFile(log.csv_path, kMaxTimeseriesBytes);
  const SummaryFacts facts = ParseRunSummary(ReadWholeFile(log.summary_path, kMaxSummaryBytes), log.summary_path, &log);
  ParseRunTimeseries(text, facts, &log);
  return log;
}

void ParseRunTimeseries(const std::string& text, const SummaryFacts& facts, RunLog* out) {
  RunLog& log = *out;
  const std::string& csv_path = log.csv_path;
  std::vector<std::string_view> lines = Split(text, '\n');
  while (!lines.empty() && (lines.back().empty() || lines.back() == "\r")) lines.pop_back();
  if (lines.empty()) throw InputError(fmt::format("error: {}: empty (no header)", csv_path));

  // Columns: the state, one speed per rotor of the summary, and Dis(t) when there is a point force; then the
  // optional ones, read when the header has them.
  std::vector<std::string> names = {"t_s", "roll_rad", "pitch_rad", "yaw_rad", "x_m", "y_m", "z_m"};
  constexpr size_t kFirstRotor = 7;
  const size_t rotor_count = log.scene.rotors.size();
  for (size_t i = 0; i < rotor_count; ++i) names.push_back(fmt::format("w{}_radps", i + 1));
  if (log.scene.has_point_force) names.push_back("dist_N");
  const size_t required = names.size();
  const size_t kWind = names.size(), kPayload = kWind + 3, kRollDes = kPayload + 1, kPitchDes = kRollDes + 1,
               kSlung = kPitchDes + 1;
  for (const char* n : {"wind_x_mps", "wind_y_mps", "wind_z_mps", "payload_mass_kg", "roll_des_rad", "pitch_des_rad",
                        "slung_dx_m", "slung_dy_m", "slung_dz_m"})
    names.emplace_back(n);
  std::vector<std::string_view> header = Split(lines[0], ',');
  for (auto& h : header) {
    while (!h.empty() && (h.back() == '\r' || h.back() == ' ')) h.remove_suffix(1);
  }
  constexpr size_t kAbsent = static_cast<size_t>(-1);
  std::vector<size_t> col(names.size(), kAbsent);
  for (size_t k = 0; k < names.size(); ++k) {
    const auto it = std::find(header.begin(), header.end(), names[k]);
    if (it != header.end()) col[k] = static_cast<size_t>(it - header.begin());
    if (it == header.end() && k < required) {
      throw InputError(fmt::format("error: {}: missing column '{}'", csv_path, names[k]));
    }
  }
  const std::string extra = fmt::format("w{}_radps", rotor_count + 1);
  if (std::find(header.begin(), header.end(), extra) != header.end()) {
    throw InputError(
        fmt::format("error: {}: column '{}', but summary.json has {} rotors", csv_path, extra, rotor_count));
  }
  // Columns that xquad writes together: all of them, or none (a log without them); some of them is a damaged log.
  const auto all_or_none = [&](size_t first, size_t count) {
    size_t present = kAbsent, absent = kAbsent;  // one of each, if any
    for (size_t k = first; k < first + count; ++k) {
      if (col[k] != kAbsent)
        present = k;
      else
        absent = k;
    }
    if (present != kAbsent && absent != kAbsent) {
      throw InputError(fmt::format("error: {}: missing column '{}' (the header has '{}', which is written with it)",
                                   csv_path, names[absent], names[present]));
    }
    return present != kAbsent;
  };
  log.scene.has_wind = all_or_none(kWind, 3);
  log.scene.has_payload = facts.payload && col[kPayload] != kAbsent;
  const bool has_des = all_or_none(kRollDes, 2);
  log.scene.has_slung = all_or_none(kSlung, 3) && facts.slung;

  std::vector<double> v(names.size(), 0.0);
  for (size_t li = 1; li < lines.size(); ++li) {
    const std::vector<std::string_view> cells = Split(lines[li], ',');
    if (cells.size() != header.size()) {
      throw InputError(
          fmt::format("error: {}:{}: {} values, the header has {}", csv_path, li + 1, cells.size(), header.size()));
    }
    size_t non_finite = kAbsent;  // the first column read that is not finite
    for (size_t k = 0; k < names.size(); ++k) {
      if (col[k] == kAbsent) continue;
      if (!ParseDouble(cells[col[k]], &v[k])) {
        throw InputError(fmt::format("error: {}:{}: {}: not a number: '{}'", csv_path, li + 1, names[k],
                                     std::string(cells[col[k]])));
      }
      if (non_finite == kAbsent && !std::isfinite(v[k])) non_finite = k;
    }
    if (non_finite != kAbsent) {
      // A diverged run: xquad stops at its first non-finite row, so that row is the last; the states before it
      // are what there is to show. A non-finite value with rows after it is not a log xquad wrote.
      if (li + 1 < lines.size()) {
        throw InputError(
            fmt::format("error: {}:{}: {}: not finite ('{}') before the last row (a diverged run's "
                        "log ends at its first non-finite row)",
                        csv_path, li + 1, names[non_finite], std::string(cells[col[non_finite]])));
      }
      break;
    }
    if (!log.t_s.empty() && v[0] < log.t_s.back()) {
      throw InputError(
          fmt::format("error: {}:{}: t_s goes back in time ({} after {})", csv_path, li + 1, v[0], log.t_s.back()));
    }
    RenderPose p;
    p.attitude = {v[1], v[2], v[3]};
    p.p_W = Eigen::Vector3d(v[4], v[5], v[6]);
    p.w_radps.assign(v.begin() + kFirstRotor, v.begin() + static_cast<std::ptrdiff_t>(kFirstRotor + rotor_count));
    p.dist_N = log.scene.has_point_force ? v[required - 1] : 0.0;
    p.wind_W_mps = Eigen::Vector3d(v[kWind], v[kWind + 1], v[kWind + 2]);
    p.payload_kg = v[kPayload];
    if (log.scene.has_slung) p.p_BS_W = Eigen::Vector3d(v[kSlung], v[kSlung + 1], v[kSlung + 2]);
    // e = reference − state: the outer loop's commanded attitude when it logged one, else the scenario's.
    const Euler ref = has_des ? Euler{v[kRollDes], v[kPitchDes], 0.0} : ReferenceAt(facts.reference, v[0]).attitude;
    log.roll_error_rad.push_back(ref.roll_rad - p.attitude.roll_rad);
    log.pitch_error_rad.push_back(ref.pitch_rad - p.attitude.pitch_rad);
    log.t_s.push_back(v[0]);
    log.poses.push_back(std::move(p));
  }
  if (log.poses.empty()) throw InputError(fmt::format("error: {}: no rows with finite states", csv_path));

  // No hover speed in the summary: the mean rotor speed of the first row.
  double hover = log.scene.hover_radps;
  if (!(hover > 0.0)) {
    hover = 0.0;
    for (double w : log.poses.front().w_radps) hover += w / static_cast<double>(rotor_count);
  }
  log.scene.hover_radps = hover > 0.0 && std::isfinite(hover) ? hover : 0.0;
  // Arrow scales: round numbers, such that the run's largest force arrow is at most 0.3 m and its largest wind
  // arrow at most 0.4 m, both inside the chase camera's view of about ±0.5 m about the airframe.
  double max_dist = 0.0, max_wind = 0.0, min_z = 0.0;
  for (const RenderPose& p : log.poses) {
    max_dist = std::max(max_dist, std::abs(p.dist_N));
    max_wind = std::max(max_wind, p.wind_W_mps.norm());
    min_z = std::min(min_z, p.p_W.z());
    if (log.scene.has_slung) min_z = std::min(min_z, p.p_W.z() + p.p_BS_W.z() - log.scene.slung_radius_m);
  }
  log.scene.arrow_m_per_N = max_dist > 0.3 ? RoundScaleDown(0.3 / max_dist) : 1.0;
  log.scene.wind_m_per_mps = max_wind > 0.0 ? std::min(0.1, RoundScaleDown(0.4 / max_wind)) : 0.1;
  log.scene.ground_z_m = min_z - 0.35;  // below the lowest point flown (or swung through)
  const double t0 = log.t_s.front(), span = log.t_s.back() - t0;
  for (size_t i = 0; i < log.poses.size(); ++i) log.poses[i].progress = span > 0 ? (log.t_s[i] - t0) / span : 1.0;
}

void CheckGhost(const RunLog& main, const RunLog& ghost) {
  if (ghost.scene.rotors.size() != main.scene.rotors.size()) {
    throw InputError(fmt::format("error: --ghost: {}: {} rotors, but {} has {}", ghost.summary_path,
                                 ghost.scene.rotors.size(), main.summary_path, main.scene.rotors.size()));
  }
  // Frames are matched by time: the two logs must cover the same span (to a thousandth of it, for rounding).
  const double t0 = main.t_s.front(), t1 = main.t_s.back();
  const double tol = 1e-3 * std::max(1e-3, t1 - t0);
  if (std::abs(ghost.t_s.front() - t0) > tol || std::abs(ghost.t_s.back() - t1) > tol) {
    throw InputError(fmt::format("error: --ghost: {}: logs t = {:g} .. {:g} s, but {} logs {:g} .. {:g} s",
                                 ghost.csv_path, ghost.t_s.front(), ghost.t_s.back(), main.csv_path, t0, t1));
  }
}

double RoundScaleDown(double x) {
  const double decade = std::pow(10.0, std::floor(std::log10(x)));
  for (double m : {5.0, 2.0, 1.0}) {
    if (m * decade <= x * (1.0 + 1e-12)) return m * decade;
  }
  return decade;
}

std::vector<RenderRotor> X4RenderRotors(double arm_m) {
  Airframe a;
  a.arm_m = arm_m;
  a.layout = Layout::kX4;
  std::vector<RenderRotor> out;
  for (const Rotor& r : Rotors(a)) out.push_back({r.p_BR_B, r.spin > 0.0});
  return out;
}

}  // namespace xquad
