#pragma once
// A scenario's YAML tree with the source of every part (file:line:col or --set), so that an error
// anywhere can say where the offending value came from.

#include <yaml-cpp/yaml.h>

#include <functional>
#include <map>
#include <string>

namespace xquad {

class YamlTree {
 public:
  /// Parses `text`; `source` names it in errors (a file path, or "<embedded default>").
  static YamlTree Parse(const std::string& text, const std::string& source);
  /// Reads and parses a file.
  static YamlTree LoadFile(const std::string& path);
  /// A deep copy, which Set and Graft may change without touching this tree. yaml-cpp does not copy the nodes'
  /// marks: errors about the copy's parsed values name their file but not the line and column.
  YamlTree Clone() const;

  /// Sets the value at a dotted key path, parsed as YAML, creating maps on the way. A map given where the tree
  /// holds a map merges into it key by key (recursively); `null` removes a key of a map (it takes its default);
  /// anything else, and null for a list entry, replaces the value.
  /// `source` names it in errors about that value ("--set", or FILE:LINE:COL where the override was written).
  void Set(const std::string& key_path, const std::string& yaml_value, const std::string& source = "--set");
  /// Set with the value already parsed; the tree takes `value` itself (give it a copy that nothing else changes).
  void Set(const std::string& key_path, const YAML::Node& value, const std::string& source);
  /// Set of `text`, which the caller knows YAML reads as a plain scalar of that same text, over the scalar that
  /// key_path holds, in place (a tree set again and again does not grow); false, changing nothing, when key_path
  /// holds no scalar.
  bool SetScalar(const std::string& key_path, const std::string& text, const std::string& source);
  /// A deep copy of the top-level keys for which `keep(key)` holds, the others left out, with their sources.
  /// A key that is not a scalar is left out.
  YamlTree Subset(const std::function<bool(const std::string& key)>& keep) const;
  /// Replaces the subtree at a top-level key with `other`'s root, keeping other's source for it.
  void Graft(const std::string& key, const YamlTree& other);

  const YAML::Node& root() const { return root_; }
  /// The node at a dotted key path, or an invalid node.
  YAML::Node Find(const std::string& key_path) const;
  /// "FILE:LINE:COL" of the value at key_path (or of its nearest present parent), or "--set".
  std::string Where(const std::string& key_path) const;
  /// Like Where, but at `mark` (a node of the subtree at key_path, e.g. a key rather than its value).
  std::string WhereAt(const std::string& key_path, const YAML::Mark& mark) const;
  /// The file a key path's value came from, "" for an override or embedded text.
  std::string FileOf(const std::string& key_path) const;
  /// Whether a key path's value was given by an override (Set) rather than read from a file.
  bool FromOverride(const std::string& key_path) const { return !SourceOf(key_path).parsed; }

 private:
  struct Source {
    std::string name;  // a file path, "<embedded default>", "--set", or FILE:LINE:COL of an override
    bool parsed;       // the nodes were parsed from that source, so their marks locate them in it
  };
  const Source& SourceOf(const std::string& key_path) const;
  // Set, with the path split and the value parsed.
  void SetNode(const std::string& key_path, const YAML::Node& value, const std::string& source);

  YAML::Node root_;
  Source source_;                          // source of the whole tree
  std::map<std::string, Source> sources_;  // key path prefix -> source of that subtree
};

}  // namespace xquad
