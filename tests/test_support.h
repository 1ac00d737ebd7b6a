#pragma once
// Small helpers shared by the tests: scenarios from the repository, a sink that keeps rows, test airframes.

#include <string>
#include <vector>

#include "plant/plant.h"
#include "scenario/scenario.h"
#include "sim/simulation.h"

namespace xquad::test {

/// The repository's root, for shipped scenarios and models.
inline const std::string kSourceDir = XQUAD_SOURCE_DIR;

/// scenarios/paper/<name>.yaml with overrides applied.
inline Scenario PaperScenario(const std::string& name, const std::vector<Override>& sets = {}) {
  return LoadScenario(kSourceDir + "/scenarios/paper/" + name + ".yaml", sets);
}

/// Keeps every logged row.
class RecordingSink final : public LogSink {
 public:
  void Write(const LogRow& row) override { rows.push_back(row); }
  std::vector<LogRow> rows;
};

/// An airframe with three distinct principal moments, Ixx < Iyy < Izz [kg m²].
inline Airframe AsymmetricAirframe() {
  Airframe a;
  a.inertia_kgm2 = {0.01, 0.02, 0.03};
  return a;
}

/// Rotors stopped, no disturbance: no load at all.
inline PlantInput NoLoads() {
  PlantInput in;
  in.w_radps.fill(0.0);
  return in;
}

}  // namespace xquad::test
