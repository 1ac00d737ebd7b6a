#include "scenario/scenario_variants.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "config/input_error.h"
#include "test_support.h"

namespace xquad {
namespace {

using test::TempDir;
const std::string kSource = XQUAD_SOURCE_DIR;
const std::string kConstant = kSource + "/scenarios/paper/constant.yaml";

// One family of loads: a base, its fixed overrides, the varying keys, and each load's values of them.
struct Family {
  std::string name;
  std::string base;
  std::vector<Override> fixed;
  std::vector<std::string> keys;
  std::vector<std::vector<std::string>> loads;  // one value per key
  bool shared = true;                           // whether the loads share the unvarying sections
};

std::vector<Override> Varying(const Family& f, const std::vector<std::string>& values) {
  std::vector<Override> o;
  for (size_t j = 0; j < f.keys.size(); ++j) o.push_back({f.keys[j], values[j], "load value"});
  return o;
}

// What a fresh load gives: the scenario's JSON text, or the error's message; and the warnings.
struct Outcome {
  std::string json_or_error;
  std::vector<std::string> warnings;
  std::string model_file;
};

template <class Load>
Outcome Try(Load&& load) {
  try {
    const Scenario s = load();
    return {ScenarioToJson(s).dump(), s.warnings, s.model_file};
  } catch (const InputError& e) {
    return {e.what(), {}, {}};
  }
}

// Every load of the family, in order through one ScenarioVariants, against a fresh LoadScenario of the same
// overrides: the same scenario to the byte of its JSON (also as JsonText writes it), the same warnings, or the same
// located error.
void ExpectFreshLoads(const Family& f) {
  ScenarioVariants variants(f.base, f.fixed, f.keys);
  EXPECT_EQ(variants.shared(), f.shared) << f.name;
  for (size_t i = 0; i < f.loads.size(); ++i) {
    const std::vector<Override> varying = Varying(f, f.loads[i]);
    std::vector<Override> all = f.fixed;
    all.insert(all.end(), varying.begin(), varying.end());
    const Outcome fresh = Try([&] { return LoadScenario(f.base, all); });
    std::string text;
    const Outcome shared = Try([&] {
      Scenario s = variants.Load(varying);
      text = variants.JsonText(s);
      return s;
    });
    EXPECT_EQ(shared.json_or_error, fresh.json_or_error) << f.name << ", load " << i;
    EXPECT_EQ(shared.warnings, fresh.warnings) << f.name << ", load " << i;
    EXPECT_EQ(shared.model_file, fresh.model_file) << f.name << ", load " << i;
    if (!text.empty()) {
      EXPECT_EQ(text, fresh.json_or_error) << f.name << ", load " << i;
    }
  }
}

// Plain scalars over scalars (set in place, load after load), both sections of the Csens sweep.
TEST(ScenarioVariants, ScalarValuesGiveTheFreshLoads) {
  ExpectFreshLoads({"csens",
                    kConstant,
                    {{"controller.type", "pd_afc"}, {"controller.afc.form", "paper"}},
                    {"disturbance.waveform", "controller.afc.csens"},
                    {{"constant", "0"}, {"sine", "0.18"}, {"square", "0.3"}, {"constant", "0.01"}}});
}

// A map merges into the section and null removes it: a later load keeps nothing of an earlier one (the copy of the
// section each such load changes is its own).
TEST(ScenarioVariants, MapsAndNullsGiveTheFreshLoads) {
  ExpectFreshLoads({"merge",
                    kConstant,
                    {},
                    {"disturbance"},
                    {{"{waveform: sine, amplitude_N: 0.1}"}, {"{amplitude_N: 0.3}"}, {"null"}, {"{frame: body}"}}});
  ExpectFreshLoads({"null leaf", kConstant, {}, {"controller.roll.kd"}, {{"0.05"}, {"null"}, {"0.02"}}});
}

// A value that is not a plain scalar (quoted, a list) between plain ones: in a copy, then in place again.
TEST(ScenarioVariants, LoadsInACopyAndInPlaceMix) {
  ExpectFreshLoads({"quoted", kConstant, {}, {"controller.roll.kp"}, {{"0.1"}, {"'0.2'"}, {"0.3"}, {"\"0.4\""}}});
  ExpectFreshLoads({"list", kConstant, {}, {"disturbance.offset_m"}, {{"[0.0, 0.1]"}, {"[0.0, 0.2]"}}});
}

// The model's keys vary: the controller, decoded for the model, is decoded again each load.
TEST(ScenarioVariants, ModelKeysDecodeTheControllerAgain) {
  ExpectFreshLoads({"model",
                    kConstant,
                    {{"controller.type", "pd_afc"}},
                    {"model.mass_kg", "model.inertia_kgm2"},
                    {{"1.05", "[0.012, 0.012, 0.048]"}, {"2", "[0.02, 0.02, 0.05]"}, {"1.5", "[0.012, 0.012, 0.048]"}}});
  // pd_afc's decoded config does not depend on the model; indi's does (indi.tau_motor_s defaults to the model's), so
  // a controller decoded once, for the model as it was before the loads, would show in the JSON.
  ExpectFreshLoads({"model for indi",
                    kConstant,
                    {{"controller.type", "indi"}},
                    {"model.tau_motor_s"},
                    {{"0.02"}, {"0.05"}, {"0.03"}}});
}

// Sections absent from the base (made by the override), top-level keys, a list's entries by index.
TEST(ScenarioVariants, NewSectionsTopLevelKeysAndListEntries) {
  ExpectFreshLoads({"new section", kConstant, {}, {"sensors.gyro_noise_radps", "seed"}, {{"0", "1"}, {"0.01", "2"}}});
  ExpectFreshLoads({"top level", kConstant, {}, {"duration_s", "name"}, {{"0.5", "a"}, {"1", "b"}}});
  ExpectFreshLoads({"list entry",
                    kSource + "/scenarios/payload/slung.yaml",
                    {{"duration_s", "1"}},
                    {"disturbances.0.rod_m"},
                    {{"0.5"}, {"0.3"}}});
}

// A load that warns or fails is made whole: its warning and its error name the line and column of a fresh load.
TEST(ScenarioVariants, WarningsAndErrorsAreTheFreshLoads) {
  ExpectFreshLoads({"warn", kConstant, {}, {"model.w_max_radps"}, {{"1000"}, {"800"}, {"0"}}});
  ExpectFreshLoads({"error", kConstant, {}, {"physics.dt_s"}, {{"0.001"}, {"-1"}, {"x"}, {"0.002"}}});
  ExpectFreshLoads({"unknown key", kConstant, {}, {"controler.roll.kp"}, {{"0.1"}}});
  ExpectFreshLoads({"bad fixed", kConstant, {{"physics.plant", "nope"}}, {"controller.roll.kp"}, {{"0.1"}}, false});
}

// An alias is one node in two sections: a fresh load that sets duration_s sets metrics.band_rad with it, which
// separate copies of the sections would not. Such a file is loaded whole.
TEST(ScenarioVariants, AFileWithAliasesGivesTheFreshLoads) {
  const TempDir dir;
  const std::string base = dir.Write("alias.yaml", "model: " + kSource +
                                                       "/models/tamami2014.yaml\n"
                                                       "duration_s: &t 2\n"
                                                       "metrics: {band_rad: *t}\n");
  ExpectFreshLoads({"alias", base, {}, {"duration_s"}, {{"1"}, {"3"}}, false});
  EXPECT_EQ(LoadScenario(base, {{"duration_s", "3"}}).metrics.band_rad, 3.0);  // what the alias does
}

// A varying model file changes what every section means: each load is made whole.
TEST(ScenarioVariants, AVaryingModelFileGivesTheFreshLoads) {
  ExpectFreshLoads({"model file",
                    kConstant,
                    {},
                    {"model", "duration_s"},
                    {{"tamami2014.yaml", "1"}, {"{mass_kg: 2}", "2"}},
                    false});
}

}  // namespace
}  // namespace xquad
