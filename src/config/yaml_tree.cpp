#include "config/yaml_tree.h"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <vector>

#include "config/input_error.h"
#include "config/yaml_bounds.h"

namespace xquad {
namespace {

// "a.b.c" -> {a, b, c}; "a..b" keeps its empty part; a trailing '.' adds none (as std::getline splits).
std::vector<std::string> SplitPath(const std::string& key_path) {
  std::vector<std::string> parts;
  for (size_t start = 0; start < key_path.size();) {
    const size_t dot = std::min(key_path.find('.', start), key_path.size());
    parts.emplace_back(key_path, start, dot - start);
    start = dot + 1;
  }
  return parts;
}

// True when `path` is `prefix` or lies under it ("a.b" is under "a"; so is "a[1]").
bool IsPrefix(const std::string& prefix, const std::string& path) {
  return path == prefix || (path.size() > prefix.size() && path.compare(0, prefix.size(), prefix) == 0 &&
                            (path[prefix.size()] == '.' || path[prefix.size()] == '['));
}

// A list index: digits only, no sign, no leading zeros but "0".
bool ParseIndex(const std::string& part, size_t* index) {
  if (part.empty() || part.size() > 9 || !std::all_of(part.begin(), part.end(), ::isdigit)) return false;
  if (part.size() > 1 && part[0] == '0') return false;
  *index = std::stoul(part);
  return true;
}

std::string Location(const std::string& source, const YAML::Mark& mark) {
  if (mark.is_null()) return source;
  return fmt::format("{}:{}:{}", source, mark.line + 1, mark.column + 1);
}

}  // namespace

YamlTree YamlTree::Parse(const std::string& text, const std::string& source) {
  YamlTree t;
  t.source_ = {source, true};
  t.root_ = LoadBoundedYaml(text, source);
  if (t.root_.IsNull()) t.root_ = YAML::Node(YAML::NodeType::Map);
  if (!t.root_.IsMap()) {
    throw InputError(
        fmt::format("error: {}: expected a map of keys at the top level", Location(source, t.root_.Mark())));
  }
  return t;
}

YamlTree YamlTree::Clone() const {
  YamlTree t = *this;
  // reset, not operator=: assigning into the shared root would make this tree's root refer to the copy.
  t.root_.reset(YAML::Clone(root_));
  return t;
}

YamlTree YamlTree::LoadFile(const std::string& path) { return Parse(ReadYamlFile(path), path); }

void YamlTree::Set(const std::string& key_path, const std::string& yaml_value, const std::string& source) {
  const std::vector<std::string> parts = SplitPath(key_path);
  for (const std::string& p : parts) {
    if (p.empty()) throw InputError(fmt::format("error: {}: '{}': empty part in the key path", source, key_path));
  }
  if (parts.empty()) throw InputError(fmt::format("error: {}: expected key.path=value", source));
  const YAML::Node value = LoadBoundedYaml(yaml_value, fmt::format("{}: {}", source, key_path), false);
  SetNode(key_path, value, source);
}

void YamlTree::Set(const std::string& key_path, const YAML::Node& value, const std::string& source) {
  const std::vector<std::string> parts = SplitPath(key_path);
  for (const std::string& p : parts) {
    if (p.empty()) throw InputError(fmt::format("error: {}: '{}': empty part in the key path", source, key_path));
  }
  if (parts.empty()) throw InputError(fmt::format("error: {}: expected key.path=value", source));
  SetNode(key_path, value, source);
}

bool YamlTree::SetScalar(const std::string& key_path, const std::string& text, const std::string& source) {
  YAML::Node node = Find(key_path);
  if (!node.IsScalar()) return false;
  node = text;  // the node's own data: Node's operator= of a string sets its scalar
  node.SetTag("?");  // as the parser tags a plain scalar
  for (auto it = sources_.begin(); it != sources_.end();) {
    it = IsPrefix(key_path, it->first) ? sources_.erase(it) : std::next(it);
  }
  sources_[key_path] = {source, false};
  return true;
}

YamlTree YamlTree::Subset(const std::function<bool(const std::string& key)>& keep) const {
  YamlTree t;
  t.source_ = source_;
  t.sources_ = sources_;
  t.root_ = YAML::Node(YAML::NodeType::Map);
  for (const auto& kv : root_) {
    if (kv.first.IsScalar() && keep(kv.first.Scalar())) t.root_[kv.first.Scalar()] = YAML::Clone(kv.second);
  }
  return t;
}

void YamlTree::SetNode(const std::string& key_path, const YAML::Node& value, const std::string& source) {
  // A map given where a map is merges into it key by key, so `controller.roll={kp: 0.1}` keeps roll's kd.
  if (value.IsMap() && Find(key_path).IsMap()) {
    for (const auto& kv : value) {
      if (!kv.first.IsScalar()) {
        throw InputError(fmt::format("error: {}: {}: a key must be a plain name, not a list or map", source, key_path));
      }
      const std::string key = kv.first.as<std::string>();
      if (key.empty()) throw InputError(fmt::format("error: {}: {}: a key of the map is empty", source, key_path));
      SetNode(key_path + "." + key, kv.second, source);
    }
    return;
  }
  const std::vector<std::string> parts = SplitPath(key_path);
  for (const std::string& p : parts) {
    if (p.empty()) throw InputError(fmt::format("error: {}: '{}': empty part in the key path", source, key_path));
  }
  YAML::Node node = root_;
  std::string walked;
  // An entry of a list is addressed by its 0-based index: disturbances.1.amplitude_N.
  auto entry = [&](const std::string& part, const std::string& at) {
    size_t index = 0;
    if (!ParseIndex(part, &index)) {
      throw InputError(
          fmt::format("error: {}: {}: {} is a list: expected an entry's index, got '{}'", source, key_path, at, part));
    }
    if (index >= node.size()) {
      throw InputError(fmt::format("error: {}: {}: index {} is past the end of {} ({} entries)", source, key_path,
                                   index, at, node.size()));
    }
    return index;
  };
  for (size_t i = 0; i + 1 < parts.size(); ++i) {
    const std::string parent = walked;
    walked += (i ? "." : "") + parts[i];
    YAML::Node next;  // bound with reset: Node's operator= would copy into the node, not rebind it
    if (node.IsSequence()) {
      next.reset(node[entry(parts[i], parent)]);
      if (!next.IsMap()) {
        throw InputError(fmt::format("error: {}: {}: {} holds a value, not a map of keys", source, key_path, walked));
      }
    } else {
      next.reset(node[parts[i]]);
      if (!next || next.IsNull()) {
        node[parts[i]] = YAML::Node(YAML::NodeType::Map);
        next.reset(node[parts[i]]);
        sources_[walked] = {source, false};  // a map the override created: errors about it point at the override
      } else if (!next.IsMap() && !next.IsSequence()) {
        throw InputError(fmt::format("error: {}: {}: {} holds a value, not a map of keys", source, key_path, walked));
      }
    }
    node.reset(next);
  }
  if (node.IsSequence()) {
    node[entry(parts.back(), walked)] = value;
  } else if (value.IsNull()) {
    // null in a map removes the key, so the decoder gives it its default (as a JSON merge patch does; the maps
    // on the way stay, so a misspelt section is still reported).
    node.remove(parts.back());
  } else {
    node[parts.back()] = value;
  }
  for (auto it = sources_.begin(); it != sources_.end();) {
    it = IsPrefix(key_path, it->first) ? sources_.erase(it) : std::next(it);
  }
  sources_[key_path] = {source, false};
}

void YamlTree::Graft(const std::string& key, const YamlTree& other) {
  root_[key] = other.root_;
  for (auto it = sources_.begin(); it != sources_.end();) {
    it = IsPrefix(key, it->first) ? sources_.erase(it) : std::next(it);
  }
  sources_[key] = other.source_;
}

YAML::Node YamlTree::Find(const std::string& key_path) const {
  // Lookups go through const nodes: a non-const operator[] would insert the key.
  YAML::Node cur;
  cur.reset(root_);
  for (const std::string& p : SplitPath(key_path)) {
    const YAML::Node& c = cur;
    size_t index = 0;
    const bool entry = cur.IsSequence() && ParseIndex(p, &index) && index < cur.size();
    if (!entry && !cur.IsMap()) return YAML::Node(YAML::NodeType::Undefined);
    const YAML::Node next = entry ? c[index] : c[p];  // a missing key gives an invalid node
    if (!next) return YAML::Node(YAML::NodeType::Undefined);
    cur.reset(next);
  }
  return cur;
}

const YamlTree::Source& YamlTree::SourceOf(const std::string& key_path) const {
  const Source* best = &source_;
  size_t best_len = 0;
  for (const auto& [prefix, src] : sources_) {
    if (IsPrefix(prefix, key_path) && prefix.size() >= best_len) {
      best = &src;
      best_len = prefix.size();
    }
  }
  return *best;
}

std::string YamlTree::Where(const std::string& key_path) const {
  const Source& src = SourceOf(key_path);
  if (!src.parsed) return src.name;
  // "a.b[2]" is located at the list a.b.
  std::string path = key_path.substr(0, key_path.find('['));
  while (true) {
    const YAML::Node n = Find(path);
    if (n.IsDefined()) return Location(src.name, n.Mark());
    const size_t dot = path.rfind('.');
    if (dot == std::string::npos) return src.name;
    path.resize(dot);
  }
}

std::string YamlTree::WhereAt(const std::string& key_path, const YAML::Mark& mark) const {
  const Source& src = SourceOf(key_path);
  return src.parsed ? Location(src.name, mark) : src.name;
}

std::string YamlTree::FileOf(const std::string& key_path) const {
  const Source& src = SourceOf(key_path);
  return (!src.parsed || (!src.name.empty() && src.name.front() == '<')) ? std::string() : src.name;
}

}  // namespace xquad
