// The controller registry: every row decodes and builds; unknown types and keys are located errors; a
// resolved scenario loads back as it was.

#include "control/controller_registry.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>

#include "config/input_error.h"
#include "test_support.h"

namespace xquad {
namespace {

using test::PaperScenario;
using ::testing::HasSubstr;

std::string ErrorOf(const std::vector<Override>& sets) {
  try {
    PaperScenario("sine", sets);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(ControllerRegistry, EveryRowBuildsAControllerThatHovers) {
  for (const ControllerRow& row : ControllerTypes()) {
    // Free translation, at the origin and at rest: the position loop (which needs it) asks for hover too.
    const Scenario s = PaperScenario("sine", {{"controller.type", row.type}, {"physics.translation", "free"}});
    const std::unique_ptr<Controller> c = MakeController(s);
    ControlInput in;
    in.w_applied_prev_radps = RotorSpeeds(4, HoverSpeedRadps(s.model));
    in.dt_s = s.physics.dt_s;
    const ControlOutput& out = c->Update(in);
    // Level, at rest, no error: every rotor at hover speed (the mixer inverts the allocation to 1e-12).
    ASSERT_EQ(out.w_radps.count, 4) << row.type;
    for (double w : out.w_radps) EXPECT_NEAR(w, HoverSpeedRadps(s.model), 1e-9) << row.type;
  }
}

TEST(ControllerRegistry, UnknownTypeNamesTheRegisteredOnes) {
  EXPECT_THAT(ErrorOf({{"controller.type", "lqr"}}),
              HasSubstr("unknown controller type 'lqr' (registered: pd, pd_afc"));
  EXPECT_THAT(ErrorOf({{"controller.rol.kp", "1"}}), HasSubstr("controller.rol: unknown key"));
}

TEST(ControllerRegistry, ResolvedScenarioLoadsBackTheSame) {
  for (const char* type : {"pd", "pd_afc", "indi", "pid", "position"}) {
    const bool cascade = std::string(type) == "position";
    const Scenario s = PaperScenario("sine", {{"controller.type", type},
                                              {cascade ? "controller.inner.roll.kp" : "controller.roll.kp", "0.2"},
                                              {"physics.translation", cascade ? "free" : "locked"},
                                              {"controller.delay_s", "0.003"},
                                              {"plant_scale.inertia", "[1.1, 1, 1]"}});
    const std::string path =
        (std::filesystem::temp_directory_path() / ("xquad_reg_" + std::to_string(::getpid()) + "_" + type + ".yaml"))
            .string();
    std::ofstream(path) << test::Resolved(s).dump();  // JSON is YAML
    const Scenario back = LoadScenario(path, {});
    EXPECT_EQ(test::Resolved(back), test::Resolved(s)) << type;
    EXPECT_TRUE(back.warnings.empty()) << type;
  }
}

TEST(PaperAfcController, IsRefusedOnOtherLayouts) {
  EXPECT_THAT(ErrorOf({{"controller.type", "pd_afc"}, {"model.layout", "hex6"}}),
              HasSubstr("controller.afc.form: the paper form is defined for the x4 layout only"));
  // The torque form works on any layout.
  EXPECT_EQ(ErrorOf({{"controller.type", "pd_afc"}, {"controller.afc.form", "torque"}, {"model.layout", "hex6"}}),
            "no error");
}

TEST(ControllerRegistry, ATypoInsideAnotherTypesSectionIsStillAnError) {
  EXPECT_THAT(ErrorOf({{"controller.afc.csen", "1"}}),
              HasSubstr("controller.afc.csen: unknown key (did you mean 'csens'?)"));
  EXPECT_EQ(ErrorOf({{"controller.afc.csens", "0.1"}}), "no error");  // a real pd_afc key: a warning only
}

}  // namespace
}  // namespace xquad
