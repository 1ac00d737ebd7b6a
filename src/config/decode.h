#pragma once
// Plain config structs from YAML and back to JSON. A struct lists its keys once, in a static
// `Fields(self, f)` that calls f(key, member) per key; Decoder and Encode walk that list, so a key is named in
// one place. Every error names where the value came from (FILE:LINE:COL or --set) and its key path.

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <system_error>
#include <type_traits>
#include <utility>
#include <vector>

#include "config/input_error.h"
#include "config/suggest.h"
#include "config/yaml_tree.h"

namespace xquad {

/// Whether T lists its keys with a static Fields(self, f).
struct AnyField {
  template <class U>
  void operator()(const char*, U&) const {}
};
template <class T, class = void>
struct HasFields : std::false_type {};
template <class T>
struct HasFields<T, std::void_t<decltype(T::Fields(std::declval<T&>(), AnyField{}))>> : std::true_type {};

/// A plain decimal number (`-`, digits, `.`, an exponent) as std::from_chars reads it: what yaml-cpp's
/// stream conversion reads from the same text (both round correctly), without building a stream. False for any
/// other text (hex, a leading `+`, .inf, out of range), which the caller leaves to yaml-cpp.
inline bool ParsePlainNumber(const std::string& text, double* out) {
  const char* b = text.data();
  const char* e = b + text.size();
  const char* p = b + (b != e && *b == '-');
  if (p == e || !(std::isdigit(static_cast<unsigned char>(*p)) || *p == '.')) return false;
  for (const char* c = p; c != e; ++c) {
    if (!std::isdigit(static_cast<unsigned char>(*c)) && *c != '.' && *c != 'e' && *c != 'E' && *c != '-' && *c != '+')
      return false;
  }
  const auto r = std::from_chars(b, e, *out);
  return r.ec == std::errc() && r.ptr == e;
}

/// A plain decimal integer (`-`, digits without a leading zero), as yaml-cpp reads it; false otherwise (yaml-cpp
/// reads "010" as octal and "0x10" as hex: those are left to it).
inline bool ParsePlainInteger(const std::string& text, long long* out) {
  const char* b = text.data();
  const char* e = b + text.size();
  const char* p = b + (b != e && *b == '-');
  if (p == e || (*p == '0' && p + 1 != e)) return false;
  for (const char* c = p; c != e; ++c) {
    if (!std::isdigit(static_cast<unsigned char>(*c))) return false;
  }
  const auto r = std::from_chars(b, e, *out);
  return r.ec == std::errc() && r.ptr == e;
}

/// `prefix.key`, or `key` at the top.
inline std::string JoinPath(const std::string& prefix, const std::string& key) {
  return prefix.empty() ? key : prefix + "." + key;
}

/// Decodes YAML nodes of a YamlTree into config structs, located errors on bad input.
class Decoder {
 public:
  /// `warnings` (optional) collects messages about keys accepted but not used.
  explicit Decoder(const YamlTree& tree, std::vector<std::string>* warnings = nullptr)
      : tree_(tree), warnings_(warnings) {}

  /// Keys that are not this struct's but are known elsewhere are accepted instead of being errors:
  /// `tolerated(path)` returns nullopt for an unknown key, "" for a key read by someone else (accepted
  /// silently), or a name (accepted with a warning that it is used by that name and ignored here).
  void SetTolerated(std::function<std::optional<std::string>(const std::string& path)> tolerated) {
    tolerated_ = std::move(tolerated);
  }

  /// Keys decoded elsewhere that an unknown key's suggestion may still name (e.g. `controller` at the top).
  void SetAlsoKnown(std::vector<std::string> keys) { also_known_ = std::move(keys); }

  [[noreturn]] void Fail(const std::string& path, const std::string& what) const {
    throw InputError(fmt::format("error: {}: {}: {}", tree_.Where(path), path, what));
  }
  [[noreturn]] void FailAt(const YAML::Node& n, const std::string& path, const std::string& what) const {
    throw InputError(fmt::format("error: {}: {}: {}", tree_.WhereAt(path, n.Mark()), path, what));
  }
  std::string Where(const std::string& path) const { return tree_.Where(path); }
  const YamlTree& tree() const { return tree_; }
  void Warn(const std::string& path, const std::string& what) const {
    if (warnings_ != nullptr) warnings_->push_back(fmt::format("{}: {}: {}", tree_.Where(path), path, what));
  }

  void Decode(const YAML::Node& n, const std::string& path, double& out) const {
    if (!n.IsScalar()) Fail(path, "expected a number");
    if (ParsePlainNumber(n.Scalar(), &out)) return;  // finite: from_chars refuses what would overflow
    try {
      out = n.as<double>();
    } catch (const YAML::Exception&) {
      Fail(path, fmt::format("expected a number, got '{}'", n.Scalar()));
    }
    if (!std::isfinite(out)) Fail(path, "expected a finite number");
  }

  void Decode(const YAML::Node& n, const std::string& path, int& out) const {
    const long long v = DecodeInteger(n, path);
    if (v < std::numeric_limits<int>::min() || v > std::numeric_limits<int>::max()) Fail(path, "out of range");
    out = static_cast<int>(v);
  }

  void Decode(const YAML::Node& n, const std::string& path, std::uint64_t& out) const {
    const long long v = DecodeInteger(n, path);
    if (v < 0) Fail(path, "expected a non-negative integer");
    out = static_cast<std::uint64_t>(v);
  }

  void Decode(const YAML::Node& n, const std::string& path, std::string& out) const {
    if (!n.IsScalar()) Fail(path, "expected a string");
    out = n.Scalar();
  }

  template <size_t N>
  void Decode(const YAML::Node& n, const std::string& path, std::array<double, N>& out) const {
    if (!n.IsSequence() || n.size() != N) Fail(path, fmt::format("expected a list of {} numbers", N));
    for (size_t i = 0; i < N; ++i)
      Decode(n[i], JoinPath(path, std::to_string(i)), out[i]);  // path.i, as --set addresses it
  }

  /// A list of config structs; entry i is addressed as `path.i`.
  template <class T>
  void Decode(const YAML::Node& n, const std::string& path, std::vector<T>& out) const {
    if (!n.IsSequence()) Fail(path, "expected a list");
    out.assign(n.size(), T{});
    for (size_t i = 0; i < n.size(); ++i) Decode(n[i], JoinPath(path, std::to_string(i)), out[i]);
  }

  template <class E, std::enable_if_t<std::is_enum_v<E>, int> = 0>
  void Decode(const YAML::Node& n, const std::string& path, E& out) const {
    std::vector<std::string> allowed;
    for (const auto& [value, name] : EnumNames(E{})) {
      if (n.IsScalar() && n.Scalar() == name) {
        out = value;
        return;
      }
      allowed.emplace_back(name);
    }
    Fail(path, fmt::format("expected one of {}{}", fmt::join(allowed, ", "),
                           n.IsScalar() ? fmt::format(", got '{}'", n.Scalar()) : std::string()));
  }

  template <class S, std::enable_if_t<std::is_class_v<S>, int> = 0>
  void Decode(const YAML::Node& n, const std::string& path, S& out) const {
    if (n.IsNull()) return;  // an empty section keeps its defaults
    static const std::vector<std::string> known = [&] {
      std::vector<std::string> keys;
      S::Fields(out, [&](const char* key, auto&) { keys.emplace_back(key); });
      return keys;
    }();
    CheckKeys(n, path, known);
    // The map's entries once (each lookup by key would walk them all; yaml-cpp's also formats the missing key), then
    // each field's value in Fields order. CheckKeys made every key a scalar, given once.
    std::vector<std::pair<const std::string*, YAML::Node>> entries;
    for (const auto& kv : n) entries.emplace_back(&kv.first.Scalar(), kv.second);
    S::Fields(out, [&](const char* key, auto& field) {
      for (const auto& [k, v] : entries) {
        if (*k == key) return Decode(v, JoinPath(path, key), field);
      }
    });
  }

  /// Checks that `n` is a map whose keys are plain, distinct and in `known` (or tolerated, with a warning).
  void CheckKeys(const YAML::Node& n, const std::string& path, const std::vector<std::string>& known) const {
    if (!n.IsMap()) Fail(path, "expected a map of keys");
    std::vector<const std::string*> seen;  // the keys' own text, in the nodes
    for (const auto& kv : n) {
      if (!kv.first.IsScalar()) FailAt(kv.first, path, "a key must be a plain name, not a list or map");
      const std::string& key = kv.first.Scalar();
      // yaml-cpp keeps the first of two equal keys; a silent pick is worse than an error.
      if (std::any_of(seen.begin(), seen.end(), [&](const std::string* k) { return *k == key; })) {
        FailAt(kv.first, JoinPath(path, key), "the key is given twice");
      }
      seen.push_back(&key);
      if (std::find(known.begin(), known.end(), key) != known.end()) continue;
      const std::string sub = JoinPath(path, key);
      const std::optional<std::string> user = tolerated_ ? tolerated_(sub) : std::nullopt;
      if (!user) {
        std::vector<std::string> suggest = known;
        if (path.empty()) suggest.insert(suggest.end(), also_known_.begin(), also_known_.end());
        Fail(sub, UnknownKeyMessage(key, suggest));
      }
      if (!user->empty()) Warn(sub, fmt::format("used by {}, ignored here", *user));
    }
  }

 private:
  long long DecodeInteger(const YAML::Node& n, const std::string& path) const {
    if (!n.IsScalar()) Fail(path, "expected an integer");
    long long v = 0;
    if (ParsePlainInteger(n.Scalar(), &v)) return v;
    try {
      return n.as<long long>();
    } catch (const YAML::Exception&) {
      Fail(path, fmt::format("expected an integer, got '{}'", n.Scalar()));
    }
  }

  const YamlTree& tree_;
  std::vector<std::string>* warnings_;
  std::function<std::optional<std::string>(const std::string&)> tolerated_;
  std::vector<std::string> also_known_;
};

// ---- Encoding: the same Fields lists, to JSON. ----

using Json = nlohmann::ordered_json;

inline Json Encode(double v) { return v; }
inline Json Encode(int v) { return v; }
inline Json Encode(std::uint64_t v) { return v; }
inline Json Encode(const std::string& v) { return v; }
template <size_t N>
Json Encode(const std::array<double, N>& v) {
  return Json(v);
}
template <class E, std::enable_if_t<std::is_enum_v<E>, int> = 0>
Json Encode(E v) {
  for (const auto& [value, name] : EnumNames(E{}))
    if (value == v) return name;
  return nullptr;
}
template <class S, std::enable_if_t<std::is_class_v<S>, int> = 0>
Json Encode(const S& s);
template <class T>
Json Encode(const std::vector<T>& v) {
  Json j = Json::array();
  for (const T& x : v) j.push_back(Encode(x));
  return j;
}
template <class S, std::enable_if_t<std::is_class_v<S>, int>>
Json Encode(const S& s) {
  Json j = Json::object();
  S::Fields(s, [&](const char* key, const auto& field) { j[key] = Encode(field); });
  return j;
}

// ---- Decoding what Encode wrote: the same Fields lists, from JSON (a result's resolved config read back). ----

/// Reads JSON that Encode wrote (a run's summary.json) back into config structs. A key S does not list is
/// skipped (a summary of another version may have more); an absent key keeps its default; a value of the wrong
/// kind is an InputError naming `file` and the key path.
class JsonDecoder {
 public:
  explicit JsonDecoder(std::string file) : file_(std::move(file)) {}

  [[noreturn]] void Fail(const std::string& path, const std::string& what) const {
    throw InputError(fmt::format("error: {}: {}: {}", file_, path, what));
  }

  template <class J>
  void Decode(const J& j, const std::string& path, double& out) const {
    if (!j.is_number() || !std::isfinite(j.template get<double>())) Fail(path, "expected a finite number");
    out = j.template get<double>();
  }
  template <class J>
  void Decode(const J& j, const std::string& path, std::string& out) const {
    if (!j.is_string()) Fail(path, "expected a string");
    out = j.template get<std::string>();
  }
  template <class J, size_t N>
  void Decode(const J& j, const std::string& path, std::array<double, N>& out) const {
    if (!j.is_array() || j.size() != N) Fail(path, fmt::format("expected a list of {} numbers", N));
    for (size_t i = 0; i < N; ++i) Decode(j[i], JoinPath(path, std::to_string(i)), out[i]);
  }
  template <class J, class T>
  void Decode(const J& j, const std::string& path, std::vector<T>& out) const {
    if (!j.is_array()) Fail(path, "expected a list");
    out.assign(j.size(), T{});
    for (size_t i = 0; i < j.size(); ++i) Decode(j[i], JoinPath(path, std::to_string(i)), out[i]);
  }
  template <class J, class E, std::enable_if_t<std::is_enum_v<E>, int> = 0>
  void Decode(const J& j, const std::string& path, E& out) const {
    std::vector<std::string> allowed;
    for (const auto& [value, name] : EnumNames(E{})) {
      if (j.is_string() && j.template get<std::string>() == name) {
        out = value;
        return;
      }
      allowed.emplace_back(name);
    }
    Fail(path, fmt::format("expected one of {}", fmt::join(allowed, ", ")));
  }
  template <class J, class S, std::enable_if_t<std::is_class_v<S> && HasFields<S>::value, int> = 0>
  void Decode(const J& j, const std::string& path, S& out) const {
    if (j.is_null()) return;  // as Decoder: an empty section keeps its defaults
    if (!j.is_object()) Fail(path, "expected a map of keys");
    S::Fields(out, [&](const char* key, auto& field) {
      const auto it = j.find(key);
      if (it != j.end()) Decode(*it, JoinPath(path, key), field);
    });
  }

 private:
  std::string file_;
};

/// Every key path of S's Fields (maps and leaves), under `prefix`; for telling a known key from a typo.
template <class S>
void CollectKeyPaths(const std::string& prefix, std::vector<std::string>* out) {
  S s{};
  S::Fields(s, [&](const char* key, auto& field) {
    using T = std::decay_t<decltype(field)>;
    const std::string path = JoinPath(prefix, key);
    out->push_back(path);
    if constexpr (HasFields<T>::value) CollectKeyPaths<T>(path, out);
  });
}

}  // namespace xquad
