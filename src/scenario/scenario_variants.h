#pragma once
// Many loads of one scenario file that differ only in the values of a few keys: a sweep's cases (its `set`
// overrides fixed, its grid's varying). The file is parsed and the fixed overrides applied once, the top-level
// sections that no varying key reaches are decoded once, and each load decodes only the sections its keys reach
// into a copy of those. Each load is the scenario LoadScenario(path, fixed + varying) gives (tests compare the two).

#include <map>
#include <set>
#include <string>
#include <vector>

#include "config/yaml_tree.h"
#include "scenario/scenario.h"

namespace xquad {

class ScenarioVariants {
 public:
  /// `varying_keys`: the key paths the varying overrides of the loads set. Bad input is not reported here: the loads
  /// it would share are made whole instead, and LoadScenario reports it there.
  ScenarioVariants(std::string path, std::vector<Override> fixed, const std::vector<std::string>& varying_keys);

  /// LoadScenario(path, fixed followed by `varying`); throws its InputError, located, on bad input.
  /// Not safe to call from two threads at once.
  Scenario Load(const std::vector<Override>& varying);

  /// ScenarioToJson(s).dump() of a scenario these loads gave, the text of the unvarying sections made once.
  std::string JsonText(const Scenario& s) const;

  /// Whether the loads share the unvarying sections (false: each is made whole: the varying keys name the model file
  /// or plug-ins, the file holds an alias, or the fixed part is bad input or warns).
  bool shared() const { return shared_; }

 private:
  bool Varies(const std::string& section) const { return varying_.count(section) != 0; }
  // The value of `o` parsed, a node of its own.
  YAML::Node Value(const Override& o);

  std::string path_;
  std::vector<Override> fixed_;
  ScenarioFiles files_;                              // for the loads made whole
  bool shared_ = false;                              // whether the loads share the parts below
  std::set<std::string> varying_;                    // top-level sections a varying key reaches, or that depend on one
  YamlTree varying_tree_;                            // those sections, with the fixed overrides applied
  std::vector<std::string> varying_keys_;
  bool in_place_ = false;                            // whether every varying key holds a scalar, or nothing, there
  YamlTree scratch_tree_;                            // a copy with a scalar at each varying key, set load by load
  Scenario common_;                                  // the other sections, decoded
  std::vector<std::string> common_keys_;             // ScenarioJsonKeys of those
  std::map<std::string, std::string> common_json_;   // their ScenarioToJson text, by top-level key
  size_t common_json_size_ = 0;
  std::map<std::string, YAML::Node> values_;         // the varying values parsed, by their text (but plain scalars)
};

}  // namespace xquad
