#pragma once
// The steps of a scenario load: its YAML tree (the file, the model file grafted in, the overrides), the sections
// decoded from the tree, the whole checked. LoadScenario takes them in one go; ScenarioVariants
// (scenario_variants.h) builds one tree for many loads and decodes its sections in two passes.

#include <functional>
#include <string>
#include <vector>

#include "config/yaml_tree.h"
#include "scenario/scenario.h"

namespace xquad {

/// The tree of a load: the file at `path` (the embedded default when empty), the overrides that pick a model file,
/// the model file grafted in, then the other overrides in order. `files` (may be null) parses each file once.
/// *model_file: the model file's path, "" when the model is inline. Throws InputError.
YamlTree LoadScenarioTree(const std::string& path, const std::vector<Override>& overrides, ScenarioFiles* files,
                          std::string* model_file);

/// Whether an override picks the model file (`model` set to a name; a map merges into the model instead).
bool PicksModelFile(const Override& o);

/// Whether a pass decodes the top-level section `key`.
using SectionFilter = std::function<bool(const std::string& key)>;

/// Decodes `tree` into *s: each plain section (a key of Scenario::Fields) that the tree holds, the others keeping
/// *s's values; and those of `plugins` (then loaded), `controller` (for s->model as it is by then), `plant_scale`
/// and `disturbance`/`disturbances` that `decodes` names, which take their defaults when the tree lacks them.
/// Throws InputError; warnings go to s->warnings.
void DecodeScenarioSections(const YamlTree& tree, const SectionFilter& decodes, Scenario* s);

/// Checks the decoded scenario as a whole and warns (into s->warnings) about settings that defeat themselves;
/// an error names where in `tree` its value came from.
void CheckScenario(const YamlTree& tree, Scenario* s);

}  // namespace xquad
