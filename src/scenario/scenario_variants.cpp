#include "scenario/scenario_variants.h"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cstring>
#include <utility>

#include "config/data_dir.h"
#include "config/demand.h"
#include "config/input_error.h"
#include "config/yaml_bounds.h"
#include "scenario/scenario_steps.h"

namespace xquad {
namespace {

// The top-level key a key path lies under.
std::string Section(const std::string& key_path) { return key_path.substr(0, key_path.find('.')); }

// Whether YAML text may hold an alias (`*name`, one node in two places: a change through one place shows in the
// other, which separate copies of the sections would not keep). A `*` in a comment or a string only costs the sharing.
bool MayAlias(const std::string& text) { return text.find('*') != std::string::npos; }

// Whether every top-level key is a plain name, given once (anything else is an error that a whole load reports).
bool PlainKeys(const YAML::Node& root) {
  std::set<std::string> seen;
  for (const auto& kv : root) {
    if (!kv.first.IsScalar() || !seen.insert(kv.first.Scalar()).second) return false;
  }
  return true;
}

// A value yaml-cpp parses into a plain scalar of the same text: a number (`-`, a digit, then digits, `.`, `e`, `+`,
// `-`) or a name (a letter or `_`, then letters, digits, `_`) other than null. Made directly, it is the parsed node
// but for its mark, which no one reads on a value given as an override.
bool IsPlainScalarText(const std::string& text) {
  if (text.empty() || text.size() > 64) return false;
  const auto is = [&](const char* set, char c) { return std::strchr(set, c) != nullptr && c != '\0'; };
  const size_t first = text[0] == '-' ? 1 : 0;
  if (first < text.size() && std::isdigit(static_cast<unsigned char>(text[first]))) {
    return std::all_of(text.begin() + static_cast<long>(first), text.end(), [&](char c) {
      return std::isdigit(static_cast<unsigned char>(c)) || is(".eE+-", c);
    });
  }
  const auto name_char = [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; };
  return (std::isalpha(static_cast<unsigned char>(text[0])) || text[0] == '_') &&
         std::all_of(text.begin(), text.end(), name_char) && text != "null" && text != "Null" && text != "NULL";
}

}  // namespace

ScenarioVariants::ScenarioVariants(std::string path, std::vector<Override> fixed,
                                   const std::vector<std::string>& varying_keys)
    : path_(std::move(path)), fixed_(std::move(fixed)) {
  for (const std::string& key : varying_keys) {
    // A varying model file, or plug-ins (which add registry rows), change what every section means.
    if (key == "model" || Section(key) == "plugins") return;
    varying_.insert(Section(key));
  }
  // Sections decoded together, or from another: the two forms of the disturbances; the controller for the model.
  if (Varies("disturbance") || Varies("disturbances")) varying_.insert({"disturbance", "disturbances"});
  if (Varies("model")) varying_.insert("controller");
  try {
    Scenario s;
    const YamlTree base = LoadScenarioTree(path_, fixed_, nullptr, &s.model_file);
    if (!PlainKeys(base.root())) return;
    if (MayAlias(path_.empty() ? DefaultScenarioYaml() : ReadYamlFile(ResolveDataFile(path_))) ||
        (!s.model_file.empty() && MayAlias(ReadYamlFile(s.model_file))) ||
        std::any_of(fixed_.begin(), fixed_.end(), [](const Override& o) { return MayAlias(o.yaml_value); })) {
      return;
    }
    const auto fixed_section = [this](const std::string& key) { return !Varies(key); };
    DecodeScenarioSections(base.Subset(fixed_section), fixed_section, &s);
    if (!s.warnings.empty()) return;  // every load would warn: each is made whole, so that its warning is located
    common_keys_ = ScenarioJsonKeys(s);
    for (const std::string& key : common_keys_) {
      if (!Varies(key)) common_json_size_ += (common_json_[key] = ScenarioJsonSection(s, key).dump()).size();
    }
    varying_tree_ = base.Subset([this](const std::string& key) { return Varies(key); });
    // When each key holds a scalar, or is absent from a map (a scalar is put there first, where the load's own would
    // go), a load that gives every key a plain scalar sets them in place, in a tree kept for that.
    scratch_tree_ = varying_tree_.Clone();
    in_place_ = true;
    for (const std::string& key : varying_keys) {
      const YAML::Node n = varying_tree_.Find(key);
      const size_t dot = key.rfind('.');
      if (n.IsDefined()) {
        in_place_ = in_place_ && n.IsScalar();
      } else if (dot == std::string::npos || varying_tree_.Find(key.substr(0, dot)).IsMap()) {
        scratch_tree_.Set(key, "0", "sweep grid");
      } else {
        in_place_ = false;  // a load would make the maps on the way: in a copy
      }
    }
    varying_keys_ = varying_keys;
    common_ = std::move(s);
    shared_ = true;
  } catch (const InputError&) {
    // Every load is made whole, and the first reports it.
  }
}

YAML::Node ScenarioVariants::Value(const Override& o) {
  if (IsPlainScalarText(o.yaml_value)) {
    YAML::Node n(o.yaml_value);
    n.SetTag("?");  // as the parser tags a plain scalar
    return n;
  }
  auto it = values_.find(o.yaml_value);
  if (it == values_.end()) {
    const YAML::Node value = LoadBoundedYaml(o.yaml_value, fmt::format("{}: {}", o.source, o.key_path), false);
    it = values_.emplace(o.yaml_value, value).first;
  }
  return YAML::Clone(it->second);  // the tree takes the node: a copy of its own
}

Scenario ScenarioVariants::Load(const std::vector<Override>& varying) {
  const bool shares = shared_ && std::all_of(varying.begin(), varying.end(), [this](const Override& o) {
                        return Varies(Section(o.key_path)) && !PicksModelFile(o);
                      });
  if (shares) {
    try {
      // In place when every varying key is set, each to a plain scalar, over the scalar it holds; else in a copy.
      const bool in_place =
          in_place_ && varying.size() == varying_keys_.size() &&
          std::equal(varying.begin(), varying.end(), varying_keys_.begin(),
                     [](const Override& o, const std::string& key) { return o.key_path == key; }) &&
          std::all_of(varying.begin(), varying.end(), [](const Override& o) { return IsPlainScalarText(o.yaml_value); });
      YamlTree copy;
      if (in_place) {
        for (const Override& o : varying) {
          XQ_DEMAND(scratch_tree_.SetScalar(o.key_path, o.yaml_value, o.source), "a varying key lost its scalar");
        }
      } else {
        copy = varying_tree_.Clone();
        for (const Override& o : varying) copy.Set(o.key_path, Value(o), o.source);
      }
      const YamlTree& tree = in_place ? scratch_tree_ : copy;
      Scenario s = common_;
      DecodeScenarioSections(tree, [this](const std::string& key) { return Varies(key); }, &s);
      CheckScenario(tree, &s);
      if (s.warnings.empty()) return s;
    } catch (const InputError&) {
      // Made again whole below, which says where.
    }
  }
  std::vector<Override> all = fixed_;
  all.insert(all.end(), varying.begin(), varying.end());
  return LoadScenario(path_, all, &files_);
}

std::string ScenarioVariants::JsonText(const Scenario& s) const {
  if (!shared_) return ScenarioToJson(s).dump();
  // What dump() writes for an object: {"key":value,...}, no spaces; the keys are plain names, which it leaves as they
  // are. The unvarying sections' text is every load's; the keys differ only in how the disturbances are written.
  const std::vector<std::string> own = Varies("disturbance") ? ScenarioJsonKeys(s) : std::vector<std::string>();
  std::string text = "{";
  text.reserve(2 * common_json_size_);
  for (const std::string& key : Varies("disturbance") ? own : common_keys_) {
    if (text.size() > 1) text += ',';
    text += '"';
    text += key;
    text += "\":";
    const auto it = common_json_.find(key);
    text += it != common_json_.end() ? it->second : ScenarioJsonSection(s, key).dump();
  }
  return text + "}";
}

}  // namespace xquad
