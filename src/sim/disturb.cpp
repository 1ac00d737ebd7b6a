#include "sim/disturb.h"

#include <algorithm>

#include "config/demand.h"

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
  if (body_states_.empty()) {
    for (size_t i = 0; i < sources_.size(); ++i) sources_[i]->AddLoads(in, loads, channels + first_channel_[i]);
    return;
  }
  size_t next_body = 0;  // the entries with a body, in list order
  for (size_t i = 0; i < sources_.size(); ++i) {
    DisturbanceInput own = in;
    own.body = body_of_[i] >= 0 ? &body_states_[next_body++] : nullptr;
    sources_[i]->AddLoads(own, loads, channels + first_channel_[i]);
  }
}

void Disturbances::JoinBodies(Plant* plant) {
  body_of_.assign(sources_.size(), -1);
  for (size_t i = 0; i < sources_.size(); ++i) {
    const std::optional<ExtraBody> b = sources_[i]->body();
    if (!b) continue;
    body_of_[i] = plant->AddBody(*b);
    XQ_DEMAND(body_of_[i] >= 0, "a plant that models one body was given an entry that joins a second");
    body_states_.push_back(plant->body_state(body_of_[i]));
  }
}

void Disturbances::ReadBodies(const Plant& plant) {
  if (body_states_.empty()) return;  // the common case: no entry joins a body
  size_t next_body = 0;
  for (int b : body_of_) {
    if (b >= 0) body_states_[next_body++] = plant.body_state(b);
  }
}

bool Disturbances::UpdateMassProperties(double t_s, MassProperties* m) {
  bool changed = false;
  for (auto& s : sources_) changed = s->UpdateMassProperties(t_s, m) || changed;
  return changed;
}

}  // namespace xquad
