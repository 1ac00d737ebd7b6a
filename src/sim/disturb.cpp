#include "sim/disturb.h"

#include <algorithm>

namespace xquad {
namespace {

// "stem_unit" -> "stem<index>_unit": how a second entry's channel of the same name is told apart.
std::string Numbered(const std::string& name, int index) {
  const size_t unit = name.rfind('_');
  if (unit == std::string::npos) return name + std::to_string(index);
  return name.substr(0, unit) + std::to_string(index) + name.substr(unit);
}

}  // namespace

Disturbances::Disturbances(const Scenario& s) {
  for (size_t i = 0; i < s.disturbances.size(); ++i) {
    DisturbanceContext c;
    c.airframe = PlantAirframe(s);  // the simulated airframe (plant_scale applied)
    c.dt_s = s.physics.dt_s;
    c.index = static_cast<int>(i);
    c.seed = DisturbanceSeed(s.seed, c.index);
    sources_.push_back(s.disturbances[i].params->Make(c));
    first_channel_.push_back(static_cast<int>(names_.size()));
    for (const std::string& name : sources_.back()->channel_names()) {
      const bool taken = std::find(names_.begin(), names_.end(), name) != names_.end();
      names_.push_back(taken ? Numbered(name, c.index) : name);
    }
  }
}

void Disturbances::Apply(const DisturbanceInput& in, Loads* loads, double* channels) {
  loads->Clear();
  for (size_t i = 0; i < sources_.size(); ++i) sources_[i]->AddLoads(in, loads, channels + first_channel_[i]);
}

bool Disturbances::UpdateMassProperties(double t_s, MassProperties* m) {
  bool changed = false;
  for (auto& s : sources_) changed = s->UpdateMassProperties(t_s, m) || changed;
  return changed;
}

}  // namespace xquad
