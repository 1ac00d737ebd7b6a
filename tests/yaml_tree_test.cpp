#include "config/yaml_tree.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>

#include "config/input_error.h"

namespace xquad {
namespace {

using ::testing::HasSubstr;
using ::testing::StartsWith;

std::string ParseError(const std::string& text, const std::string& source) {
  try {
    YamlTree::Parse(text, source);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

std::string SetError(YamlTree* t, const std::string& key_path, const std::string& value) {
  try {
    t->Set(key_path, value);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(YamlTree, ParseErrorCarriesOneBasedFileLineCol) {
  // Line 3 is indented under the scalar `b: 2`; its ':' is the 4th character of line 3.
  EXPECT_THAT(ParseError("a: 1\nb: 2\n  c: 3\n", "bad.yaml"), StartsWith("error: bad.yaml:3:4: "));
}

TEST(YamlTree, ParseRejectsANonMapTopLevel) {
  EXPECT_THAT(ParseError("- 1\n- 2\n", "list.yaml"), HasSubstr("expected a map of keys at the top level"));
}

TEST(YamlTree, SetCreatesNestedMaps) {
  YamlTree t = YamlTree::Parse("", "empty.yaml");
  t.Set("a.b.c", "3");
  ASSERT_TRUE(t.root()["a"].IsMap());
  ASSERT_TRUE(t.root()["a"]["b"].IsMap());
  EXPECT_EQ(t.root()["a"]["b"]["c"].as<int>(), 3);
}

TEST(YamlTree, SetReplacesAnExistingValue) {
  YamlTree t = YamlTree::Parse("a: {b: 1, keep: 7}\n", "f.yaml");
  t.Set("a.b", "[2, 3]");
  ASSERT_TRUE(t.root()["a"]["b"].IsSequence());
  EXPECT_EQ(t.root()["a"]["b"][1].as<int>(), 3);
  EXPECT_EQ(t.root()["a"]["keep"].as<int>(), 7);
}

TEST(YamlTree, SetOfAMapMergesIntoAMapRecursively) {
  YamlTree t = YamlTree::Parse("a: {b: 1, keep: 7, c: {d: 1, e: 2}}\n", "f.yaml");
  t.Set("a", "{b: 2, c: {d: 3}, new: [1]}");
  EXPECT_EQ(t.root()["a"]["b"].as<int>(), 2);
  EXPECT_EQ(t.root()["a"]["keep"].as<int>(), 7);
  EXPECT_EQ(t.root()["a"]["c"]["d"].as<int>(), 3);
  EXPECT_EQ(t.root()["a"]["c"]["e"].as<int>(), 2);
  EXPECT_EQ(t.root()["a"]["new"][0].as<int>(), 1);
  // Each merged key names its own source; the kept ones still point at the file ("a: {b: 1, keep: " is 16).
  EXPECT_EQ(t.Where("a.b"), "--set");
  EXPECT_EQ(t.Where("a.keep"), "f.yaml:1:17");
}

TEST(YamlTree, SetOfAMapReplacesAScalarAndNullRemovesAMap) {
  YamlTree t = YamlTree::Parse("a: {b: 1}\nm: file.yaml\n", "f.yaml");
  t.Set("m", "{x: 1}");
  EXPECT_EQ(t.root()["m"].size(), 1u);
  t.Set("a", "null");
  EXPECT_FALSE(t.Find("a").IsDefined());
  EXPECT_EQ(t.root().size(), 1u);
  // After null, a map starts afresh.
  t.Set("a", "{c: 2}");
  EXPECT_EQ(t.root()["a"].size(), 1u);
  EXPECT_EQ(t.root()["a"]["c"].as<int>(), 2);
}

// null removes a key of a map, so the decoder gives it its default: at the end of a path, inside a merged
// map, and where the path does not exist yet (the maps on the way are made, so a misspelt one is still seen).
TEST(YamlTree, NullRemovesAKeyOfAMap) {
  YamlTree t = YamlTree::Parse("a: {b: 1, c: 2, d: {e: 3, f: 4}}\nl: [1, 2]\n", "f.yaml");
  t.Set("a.b", "null");
  EXPECT_FALSE(t.Find("a.b").IsDefined());
  EXPECT_EQ(t.Find("a.c").as<int>(), 2);
  t.Set("a", "{d: {e: ~}}");
  EXPECT_FALSE(t.Find("a.d.e").IsDefined());
  EXPECT_EQ(t.Find("a.d.f").as<int>(), 4);
  t.Set("x.y", "null");
  EXPECT_TRUE(t.Find("x").IsMap());
  EXPECT_EQ(t.Find("x").size(), 0u);
  // A list keeps its length: null replaces an entry.
  t.Set("l.0", "null");
  EXPECT_EQ(t.Find("l").size(), 2u);
  EXPECT_TRUE(t.Find("l.0").IsNull());
}

// A merge walks the given map's keys as names: a list or map as a key is bad input, located, not a crash.
TEST(YamlTree, SetOfAMapWithAComplexKeyIsAnInputError) {
  YamlTree t = YamlTree::Parse("a: {b: 1}\n", "f.yaml");
  EXPECT_EQ(SetError(&t, "a", "{[x]: 1}"), "error: --set: a: a key must be a plain name, not a list or map");
  EXPECT_EQ(SetError(&t, "a", "{{x: 1}: 1}"), "error: --set: a: a key must be a plain name, not a list or map");
  EXPECT_EQ(t.root()["a"]["b"].as<int>(), 1);
}

TEST(YamlTree, SetUnderAScalarNamesTheOffendingPrefix) {
  YamlTree t = YamlTree::Parse("a: {b: 5}\n", "f.yaml");
  EXPECT_THAT(SetError(&t, "a.b.c.d", "1"), HasSubstr("a.b holds a value, not a map of keys"));
  EXPECT_EQ(t.root()["a"]["b"].as<int>(), 5);
}

TEST(YamlTree, WhereOfAFileValueIsItsLineAndColumn) {
  const YamlTree t = YamlTree::Parse("name: x\nmodel:\n  mass_kg: 1.0\n", "f.yaml");
  // "  mass_kg: " is 11 characters, so the value starts at column 12 of line 3.
  EXPECT_EQ(t.Where("model.mass_kg"), "f.yaml:3:12");
}

TEST(YamlTree, WhereOfASetValueIsSet) {
  YamlTree t = YamlTree::Parse("model:\n  mass_kg: 1.0\n", "f.yaml");
  t.Set("model.mass_kg", "2.0");
  EXPECT_EQ(t.Where("model.mass_kg"), "--set");
}

TEST(YamlTree, WhereOfAValueSetWithACustomSourceIsThatSource) {
  YamlTree t = YamlTree::Parse("name: x\n", "f.yaml");
  t.Set("controller.roll.kp", "0.1", "sweep.yaml:4:7");
  EXPECT_EQ(t.Where("controller.roll.kp"), "sweep.yaml:4:7");
  // The maps the override created point at it too.
  EXPECT_EQ(t.Where("controller"), "sweep.yaml:4:7");
}

TEST(YamlTree, WhereOfAListElementIsTheList) {
  const YamlTree t = YamlTree::Parse("a:\n  b: [1, 2, 3]\n", "f.yaml");
  // "  b: " is 5 characters: the list opens at column 6 of line 2.
  EXPECT_EQ(t.Where("a.b[2]"), "f.yaml:2:6");
}

TEST(YamlTree, GraftKeepsTheGraftedFileAsSourceOfItsKeys) {
  YamlTree main = YamlTree::Parse("name: x\n", "main.yaml");
  main.Graft("model", YamlTree::Parse("mass_kg: 1.0\narm_m: 0.3\n", "model.yaml"));
  // "arm_m: " is 7 characters: its value is at line 2, column 8 of model.yaml.
  EXPECT_EQ(main.Where("model.arm_m"), "model.yaml:2:8");
  EXPECT_EQ(main.FileOf("model.arm_m"), "model.yaml");
  EXPECT_EQ(main.Where("name"), "main.yaml:1:7");
}

TEST(YamlTree, SetUnderAGraftedKeyWins) {
  YamlTree main = YamlTree::Parse("name: x\n", "main.yaml");
  main.Graft("model", YamlTree::Parse("mass_kg: 1.0\narm_m: 0.3\n", "model.yaml"));
  main.Set("model.arm_m", "0.2");
  EXPECT_EQ(main.root()["model"]["arm_m"].as<double>(), 0.2);
  EXPECT_EQ(main.Where("model.arm_m"), "--set");
  EXPECT_TRUE(main.FromOverride("model.arm_m"));
  // The sibling still comes from the grafted file ("mass_kg: " is 9 characters).
  EXPECT_EQ(main.Where("model.mass_kg"), "model.yaml:1:10");
}

TEST(YamlTree, FindNeverInsertsKeys) {
  const YamlTree t = YamlTree::Parse("a: {b: 1}\n", "f.yaml");
  EXPECT_FALSE(t.Find("a.c").IsDefined());
  EXPECT_FALSE(t.Find("x.y.z").IsDefined());
  EXPECT_FALSE(t.Find("a.b.c").IsDefined());  // under a scalar
  EXPECT_EQ(t.root().size(), 1u);
  EXPECT_EQ(t.root()["a"].size(), 1u);
  EXPECT_EQ(YAML::Dump(t.root()), "a: {b: 1}");
}

// A copy changed leaves the original as it was (the copy's root is its own, not the original's root pointed at it).
TEST(YamlTree, ChangingACloneLeavesTheOriginal) {
  const YamlTree t = YamlTree::Parse("a: {b: 1, c: {d: 2}}\n", "f.yaml");
  YamlTree copy = t.Clone();
  copy.Set("a.b", "5");
  copy.Set("a.c", "{e: 3}");
  copy.Set("x", "4");
  EXPECT_EQ(YAML::Dump(t.root()), "a: {b: 1, c: {d: 2}}");
  EXPECT_EQ(YAML::Dump(t.Clone().root()), "a: {b: 1, c: {d: 2}}");
  EXPECT_EQ(YAML::Dump(copy.root()), "a: {b: 5, c: {d: 2, e: 3}}\nx: 4");
}

TEST(YamlTree, SubsetCopiesTheKeptTopLevelKeysWithTheirSources) {
  YamlTree t = YamlTree::Parse("a: {b: 1}\nc: 2\nd: [3]\n", "f.yaml");
  t.Set("d", "[4]");
  YamlTree sub = t.Subset([](const std::string& key) { return key != "c"; });
  EXPECT_EQ(YAML::Dump(sub.root()), "a: {b: 1}\nd: [4]");
  EXPECT_EQ(sub.Where("d"), "--set");
  EXPECT_TRUE(sub.FromOverride("d"));
  EXPECT_EQ(sub.FileOf("a.b"), "f.yaml");
  sub.Set("a.b", "7");
  EXPECT_EQ(t.root()["a"]["b"].as<int>(), 1);  // a copy
}

// In place: the same node, now the new text, tagged as the parser tags a plain scalar; only over a scalar.
TEST(YamlTree, SetScalarChangesTheScalarInPlace) {
  YamlTree t = YamlTree::Parse("a: {b: '1', c: [2]}\n", "f.yaml");
  const YAML::Node b = t.Find("a.b");
  ASSERT_TRUE(t.SetScalar("a.b", "0.5", "sweep.yaml:3:4"));
  EXPECT_EQ(b.Scalar(), "0.5");
  EXPECT_EQ(b.Tag(), YAML::Load("0.5").Tag());
  EXPECT_EQ(t.Where("a.b"), "sweep.yaml:3:4");
  EXPECT_TRUE(t.SetScalar("a.c.0", "3", "--set"));
  EXPECT_FALSE(t.SetScalar("a.c", "3", "--set"));  // a list
  EXPECT_FALSE(t.SetScalar("a.x", "3", "--set"));  // absent
  EXPECT_EQ(YAML::Dump(t.root()), "a: {b: 0.5, c: [3]}");
}

}  // namespace
}  // namespace xquad
