// Golden outputs: the bytes of timeseries.csv and the metric values of summary.json of the paper's runs, and of
// a few runs that reach the other paths of the step loop (plants, free translation, sensor noise, motor lag,
// control rate). A change to the step loop, a plant, a controller or the log must leave these exactly as they
// are. Metrics are compared by key name: a new metric key does not trip the test, a changed value does.
//
// Sweeps: the results.csv of two small sweeps over the paper's cases, compared column by column by name (a new
// metric column does not trip the test, a changed value in an existing one does; every cell exactly).
//
// To refresh on purpose (a deliberate change of results, explained in its commit):
//   XQUAD_GOLDEN_REFRESH=1 ./build/tests/golden_test
// rewrites tests/golden/golden.json from the current binary; commit it with the change that moved the numbers.
//   XQUAD_GOLDEN_REFRESH=new ./build/tests/golden_test
// adds the entries that are not in the file yet (a new golden case) and leaves every existing entry as it is.

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

const std::string kSourceDir = XQUAD_SOURCE_DIR;
const std::string kBinary = XQUAD_BINARY;
const std::string kGoldenFile = kSourceDir + "/tests/golden/golden.json";

struct GoldenCase {
  std::string name;
  std::string scenario;           // relative to the source tree; empty: the embedded default
  std::vector<std::string> sets;  // --set overrides
};

std::vector<GoldenCase> Cases() {
  std::vector<GoldenCase> cases = {{"default", "", {}}};
  for (const char* d : {"constant", "sine", "sawtooth", "square"}) {
    const std::string file = std::string("scenarios/paper/") + d + ".yaml";
    const std::string base = std::string(d) + "_";
    cases.push_back({base + "pd", file, {}});
    for (const char* cs : {"0.13", "0.15", "0.18"}) {
      cases.push_back(
          {base + "pd_afc_paper_" + cs,
           file,
           {"controller.type=pd_afc", "controller.afc.form=paper", std::string("controller.afc.csens=") + cs}});
    }
    cases.push_back({base + "pd_afc_torque_1",
                     file,
                     {"controller.type=pd_afc", "controller.afc.form=torque", "controller.afc.gain=1"}});
  }
  const std::string sine = "scenarios/paper/sine.yaml";
  cases.push_back({"sine_rigid_pd", sine, {"physics.plant=rigid"}});
  cases.push_back({"sine_paper_plant_pd", sine, {"physics.plant=paper"}});
  cases.push_back(
      {"sine_rigid_torque", sine, {"physics.plant=rigid", "controller.type=pd_afc", "controller.afc.form=torque"}});
  cases.push_back({"sine_free_pd", sine, {"physics.translation=free", "initial.pitch_rad=0.05"}});
  cases.push_back(
      {"sine_rigid_free_pd", sine, {"physics.plant=rigid", "physics.translation=free", "initial.pitch_rad=0.05"}});
  // A composite body (the payload's offset mass) on the rigid plant, free and locked, released at 5 s.
  const std::string dropped = "scenarios/payload/dropped.yaml";
  cases.push_back({"payload_dropped_rigid_free", dropped, {"physics.plant=rigid", "duration_s=8"}});
  cases.push_back({"payload_dropped_rigid_locked",
                   dropped,
                   {"physics.plant=rigid", "physics.translation=locked", "duration_s=8"}});
  cases.push_back(
      {"sine_noisy_paper_afc",
       sine,
       {"controller.type=pd_afc", "sensors.gyro_noise_radps=0.01", "sensors.gyro_bias_radps=[0.001,0,0]", "seed=7"}});
  cases.push_back({"square_lag_wmax_rate",
                   "scenarios/paper/square.yaml",
                   {"model.tau_motor_s=0.02", "model.w_max_radps=950", "controller.rate_Hz=250", "initial.yaw_rad=0.3",
                    "output.log_every=3"}});
  return cases;
}

// A sweep file's text, its base given relative to the source tree, and the options it is run with.
struct GoldenSweep {
  std::string name;
  std::string yaml;  // "@BASE@" stands for the source tree
  std::vector<std::string> options;
};

std::vector<GoldenSweep> Sweeps() {
  return {
      {"sweep_csens_waveform",
       "base: @BASE@/scenarios/paper/constant.yaml\n"
       "set: {controller.type: pd_afc, controller.afc.form: paper, duration_s: 2}\n"
       "grid:\n  disturbance.waveform: [constant, sine, sawtooth, square]\n  controller.afc.csens: [0, 0.15, 0.18]\n",
       {}},
      {"sweep_torque_gain_plant",
       "base: @BASE@/scenarios/paper/sine.yaml\n"
       "set: {controller.type: pd_afc, controller.afc.form: torque, duration_s: 2}\n"
       "grid:\n  controller.afc.gain: {from: 0, to: 1, step: 0.5}\n  physics.plant: [bullet, rigid]\n",
       {"-j", "2"}},
  };
}

std::string Quote(const std::string& s) { return "'" + s + "'"; }

std::string Sha256(const std::string& path) {
  std::FILE* p = ::popen(("sha256sum " + Quote(path)).c_str(), "r");
  if (p == nullptr) return "";
  char buf[65] = {};
  const size_t n = std::fread(buf, 1, 64, p);
  ::pclose(p);
  return std::string(buf, n);
}

// "metrics" flattened to dotted key paths, leaves only.
void Flatten(const Json& j, const std::string& prefix, Json* out) {
  if (j.is_object()) {
    for (auto it = j.begin(); it != j.end(); ++it)
      Flatten(it.value(), prefix.empty() ? it.key() : prefix + "." + it.key(), out);
  } else {
    (*out)[prefix] = j;
  }
}

// Runs one case with the binary; returns {"timeseries_sha256", "status", "steps", "metrics": {key: value}}.
Json RunCase(const GoldenCase& c, const fs::path& out) {
  std::string cmd = Quote(kBinary) + " run";
  if (!c.scenario.empty()) cmd += " " + Quote(kSourceDir + "/" + c.scenario);
  for (const std::string& s : c.sets) cmd += " --set " + Quote(s);
  cmd += " --out " + Quote(out.string()) + " -q";
  const int rc = std::system(cmd.c_str());
  EXPECT_EQ(rc, 0) << cmd;
  std::ifstream in(out / "summary.json");
  const Json summary = Json::parse(in);
  Json metrics = Json::object();
  Flatten(summary.at("metrics"), "", &metrics);
  return {{"timeseries_sha256", Sha256((out / "timeseries.csv").string())},
          {"status", summary.at("status")},
          {"steps", summary.at("steps")},
          {"metrics", metrics}};
}

// Splits one results.csv line at its commas (our rows quote no field: grid values here are names and numbers).
std::vector<std::string> Fields(const std::string& line) {
  std::vector<std::string> f;
  size_t start = 0;
  for (size_t i = 0; i <= line.size(); ++i) {
    if (i == line.size() || line[i] == ',') {
      f.push_back(line.substr(start, i - start));
      start = i + 1;
    }
  }
  return f;
}

// Runs one sweep with the binary; returns {"rows": N, "columns": {name: [cell of each row, as text]}}.
Json RunSweep(const GoldenSweep& g, const fs::path& dir) {
  fs::create_directories(dir);
  std::string yaml = g.yaml;
  for (size_t at; (at = yaml.find("@BASE@")) != std::string::npos;) yaml.replace(at, 6, kSourceDir);
  std::ofstream((dir / (g.name + ".yaml")).string()) << yaml;
  std::string cmd = Quote(kBinary) + " sweep " + Quote((dir / (g.name + ".yaml")).string());
  for (const std::string& o : g.options) cmd += " " + o;
  cmd += " --out " + Quote((dir / "out").string()) + " 2>/dev/null";
  const int rc = std::system(cmd.c_str());
  EXPECT_EQ(rc, 0) << cmd;
  std::ifstream in(dir / "out" / "results.csv");
  std::string line;
  std::getline(in, line);
  const std::vector<std::string> names = Fields(line);
  Json columns = Json::object();
  for (const std::string& n : names) columns[n] = Json::array();
  long rows = 0;
  while (std::getline(in, line)) {
    const std::vector<std::string> f = Fields(line);
    EXPECT_EQ(f.size(), names.size()) << g.name << ": row " << rows;
    for (size_t i = 0; i < names.size() && i < f.size(); ++i) columns[names[i]].push_back(f[i]);
    ++rows;
  }
  return {{"rows", rows}, {"columns", columns}};
}

// Every golden column of a sweep is still there with exactly its cells; columns added since are not checked.
void ExpectSweepUnchanged(const std::string& name, const Json& want, const Json& got) {
  EXPECT_EQ(got.at("rows"), want.at("rows")) << name << ": number of rows";
  for (auto c = want.at("columns").begin(); c != want.at("columns").end(); ++c) {
    ASSERT_TRUE(got.at("columns").contains(c.key())) << name << ": column " << c.key() << " is gone";
    const Json& cells = got.at("columns").at(c.key());
    for (size_t r = 0; r < c.value().size(); ++r) {
      EXPECT_EQ(r < cells.size() ? cells[r] : Json(), c.value()[r]) << name << ": column " << c.key() << ", row " << r;
    }
  }
}

TEST(Golden, OutputsAreUnchanged) {
  const fs::path tmp = fs::temp_directory_path() / ("xquad_golden_" + std::to_string(::getpid()));
  fs::remove_all(tmp);
  Json actual = Json::object();
  for (const GoldenCase& c : Cases()) actual[c.name] = RunCase(c, tmp / c.name);
  for (const GoldenSweep& g : Sweeps()) actual[g.name] = RunSweep(g, tmp / g.name);
  fs::remove_all(tmp);

  const char* refresh = std::getenv("XQUAD_GOLDEN_REFRESH");
  if (refresh != nullptr && std::string(refresh) != "new") {
    std::ofstream(kGoldenFile) << actual.dump(2) << '\n';
    GTEST_SKIP() << "refreshed " << kGoldenFile;
  }
  std::ifstream in(kGoldenFile);
  ASSERT_TRUE(in) << "no " << kGoldenFile << "; make it with XQUAD_GOLDEN_REFRESH=1";
  Json golden = Json::parse(in);
  if (refresh != nullptr) {  // "new": add the missing entries, keep the others as they are
    for (auto it = actual.begin(); it != actual.end(); ++it) {
      if (!golden.contains(it.key())) golden[it.key()] = it.value();
    }
    std::ofstream(kGoldenFile) << golden.dump(2) << '\n';
    GTEST_SKIP() << "added the new entries to " << kGoldenFile;
  }
  for (auto it = golden.begin(); it != golden.end(); ++it) {
    const std::string& name = it.key();
    ASSERT_TRUE(actual.contains(name)) << "golden case " << name << " is no longer run";
    const Json& want = it.value();
    const Json& got = actual.at(name);
    if (want.contains("columns")) {
      ExpectSweepUnchanged(name, want, got);
      continue;
    }
    EXPECT_EQ(got.at("timeseries_sha256"), want.at("timeseries_sha256")) << name << ": timeseries.csv changed";
    EXPECT_EQ(got.at("status"), want.at("status")) << name;
    EXPECT_EQ(got.at("steps"), want.at("steps")) << name;
    // Every golden metric must still be there with exactly its value (exact: the same bytes in, the same
    // doubles out). Keys added since are not checked.
    for (auto m = want.at("metrics").begin(); m != want.at("metrics").end(); ++m) {
      ASSERT_TRUE(got.at("metrics").contains(m.key())) << name << ": metric " << m.key() << " is gone";
      EXPECT_EQ(got.at("metrics").at(m.key()), m.value()) << name << ": metric " << m.key();
    }
  }
}

}  // namespace
