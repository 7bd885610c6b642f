#include "hsm/core/config.h"

#include <gtest/gtest.h>

#include <map>
#include <string>
#include <vector>

#include "common/test_util.h"
#include "hsm/core/error.h"
#include "hsm/core/file.h"

namespace hsm {
namespace {

using testing::TempDir;
using testing::ThrowsWith;

TEST(Config, GetReadsValuesAndKeepsDefaultsForAbsentKeys) {
  const Config c = Config::Parse("a: 2.5\nname: office\nlist: [1, 2, 3]\n", "test.yaml");
  double a = 0, missing = 7;
  std::string name;
  std::vector<int> list;
  EXPECT_TRUE(c.Get("a", &a));
  EXPECT_TRUE(c.Get("name", &name));
  EXPECT_TRUE(c.Get("list", &list));
  EXPECT_FALSE(c.Get("missing", &missing));
  EXPECT_EQ(a, 2.5);
  EXPECT_EQ(name, "office");
  EXPECT_EQ(list, (std::vector<int>{1, 2, 3}));
  EXPECT_EQ(missing, 7);
  EXPECT_TRUE(c.Has("a"));
  EXPECT_FALSE(c.Has("missing"));
  EXPECT_NO_THROW(c.Finish());
}

TEST(Config, UnknownKeyNamesTheKeyPathAndTheFile) {
  // A typo of transition.stay_probability.
  const Config c =
      Config::Parse("transition:\n  stay_probabilty: 0.8\n  boost: 0.1\n", "configs/office.yaml");
  const Config t = c.Child("transition");
  double p = 0.9, boost = 0;
  EXPECT_FALSE(t.Get("stay_probability", &p));
  EXPECT_TRUE(t.Get("boost", &boost));
  EXPECT_EQ(p, 0.9);
  EXPECT_TRUE(ThrowsWith<ConfigError>(
      [&] { c.Finish(); }, {"configs/office.yaml: transition.stay_probabilty: unknown key",
                            "known here: boost, stay_probability"}));
}

TEST(Config, UnknownTopLevelKey) {
  const Config c = Config::Parse("seed: 3\nsed: 4\n", "run.yaml");
  int seed = 0;
  c.Get("seed", &seed);
  EXPECT_EQ(seed, 3);
  EXPECT_TRUE(ThrowsWith<ConfigError>([&] { c.Finish(); }, {"run.yaml: sed: unknown key"}));
}

TEST(Config, UnreadChildIsAnUnknownKey) {
  const Config c = Config::Parse("fusion:\n  step_s: 60\n", "m.yaml");
  EXPECT_TRUE(ThrowsWith<ConfigError>([&] { c.Finish(); }, {"m.yaml: fusion: unknown key"}));
}

TEST(Config, WrongTypeIsAConfigError) {
  const Config c = Config::Parse("transition:\n  stay_probability: [0.9]\n", "m.yaml");
  const Config t = c.Child("transition");
  double p = 0;
  EXPECT_TRUE(ThrowsWith<ConfigError>(
      [&] { t.Get("stay_probability", &p); },
      {"m.yaml: transition.stay_probability: has the wrong type", "[0.9]"}));
  std::vector<double> v;
  const Config s = Config::Parse("w: high\n", "s.yaml");
  EXPECT_TRUE(
      ThrowsWith<ConfigError>([&] { s.Get("w", &v); }, {"s.yaml: w: has the wrong type", "high"}));
}

TEST(Config, ChildThatIsNotAMapIsAConfigError) {
  const Config c = Config::Parse("historical: 3\n", "h.yaml");
  EXPECT_TRUE(ThrowsWith<ConfigError>([&] { c.Child("historical"); },
                                      {"h.yaml: historical: must be a map of keys"}));
}

TEST(Config, AbsentOrNullChildIsEmpty) {
  const Config c = Config::Parse("fusion:\n", "f.yaml");
  const Config f = c.Child("fusion"), g = c.Child("absent");
  double x = 1;
  EXPECT_FALSE(f.Get("step_s", &x));
  EXPECT_FALSE(g.Get("step_s", &x));
  EXPECT_EQ(x, 1);
  EXPECT_NO_THROW(c.Finish());
}

TEST(Config, ListReadsEveryMapAndFinishChecksEach) {
  const Config c = Config::Parse(
      "periodicities:\n  - {name: day, slot_s: 900}\n  - {name: week, slot: 600}\n", "p.yaml");
  const std::vector<Config> l = c.List("periodicities");
  ASSERT_EQ(l.size(), 2u);
  std::string n0, n1;
  double s0 = 0, s1 = 0;
  l[0].Get("name", &n0);
  l[0].Get("slot_s", &s0);
  l[1].Get("name", &n1);
  l[1].Get("slot_s", &s1);
  EXPECT_EQ(n0, "day");
  EXPECT_EQ(s0, 900);
  EXPECT_EQ(n1, "week");
  EXPECT_EQ(s1, 0);  // "slot" is a typo
  EXPECT_TRUE(
      ThrowsWith<ConfigError>([&] { c.Finish(); }, {"p.yaml: periodicities[1].slot: unknown key"}));
}

TEST(Config, ListOfAbsentKeyIsEmpty) {
  const Config c = Config::Parse("a: 1\n", "l.yaml");
  EXPECT_TRUE(c.List("items").empty());
}

TEST(Config, ListErrors) {
  const Config c = Config::Parse("items: 3\nscalars: [1, 2]\n", "l.yaml");
  EXPECT_TRUE(
      ThrowsWith<ConfigError>([&] { c.List("items"); }, {"l.yaml: items: must be a list of maps"}));
  EXPECT_TRUE(ThrowsWith<ConfigError>([&] { c.List("scalars"); },
                                      {"l.yaml", "scalars[0]: must be a map of keys"}));
}

TEST(Config, NestedListPathInErrors) {
  const Config c = Config::Parse("outer:\n  items:\n    - {x: 1, y: 2}\n", "n.yaml");
  const Config o = c.Child("outer");
  const auto items = o.List("items");
  ASSERT_EQ(items.size(), 1u);
  int x = 0;
  items[0].Get("x", &x);
  EXPECT_EQ(x, 1);
  EXPECT_TRUE(
      ThrowsWith<ConfigError>([&] { c.Finish(); }, {"n.yaml: outer.items[0].y: unknown key"}));
}

TEST(Config, ParseErrors) {
  EXPECT_TRUE(ThrowsWith<ConfigError>([] { Config::Parse("a: [1, 2\n", "bad.yaml"); },
                                      {"bad.yaml: not valid YAML"}));
  EXPECT_TRUE(ThrowsWith<ConfigError>([] { Config::Parse("- 1\n- 2\n", "seq.yaml"); },
                                      {"seq.yaml: the top level must be a map of keys"}));
}

TEST(Config, EmptyTextAndDefaultConfigAreEmptyMaps) {
  const Config e = Config::Parse("", "empty.yaml");
  const Config d;
  int v = 5;
  EXPECT_FALSE(e.Get("x", &v));
  EXPECT_FALSE(d.Get("x", &v));
  EXPECT_EQ(v, 5);
  EXPECT_NO_THROW(e.Finish());
  EXPECT_NO_THROW(d.Finish());
}

TEST(Config, WhereNamesSourceAndPath) {
  const Config c = Config::Parse("a:\n  b: 1\n", "w.yaml");
  EXPECT_EQ(c.Where("x"), "w.yaml: x: ");
  EXPECT_EQ(c.Child("a").Where("b"), "w.yaml: a.b: ");
}

TEST(Config, LoadFileNamesThePath) {
  TempDir dir;
  const std::string path = dir.Write("c.yaml", "mapping:\n  labls: [a, b]\n");
  const Config c = Config::LoadFile(path);
  c.Child("mapping");
  EXPECT_TRUE(
      ThrowsWith<ConfigError>([&] { c.Finish(); }, {path + ": mapping.labls: unknown key"}));
  const std::string missing = dir.File("missing.yaml");
  EXPECT_TRUE(
      ThrowsWith<ConfigError>([&] { Config::LoadFile(missing); }, {missing, "cannot open"}));
}

TEST(Config, MapValues) {
  const Config c = Config::Parse("w: {posture: 0.5, objects: 2}\n", "m.yaml");
  std::map<std::string, double> w;
  EXPECT_TRUE(c.Get("w", &w));
  EXPECT_EQ(w, (std::map<std::string, double>{{"objects", 2.0}, {"posture", 0.5}}));
}

}  // namespace
}  // namespace hsm

namespace hsm {
namespace {

TEST(Config, TextThatIsNotUtf8IsAConfigErrorNamingTheLine) {
  EXPECT_TRUE(ThrowsWith<ConfigError>(
      [] { Config::Parse("mapping:\n  labels: [a, \xfe\xff]\n", "x.yaml"); },
      {"x.yaml:2: not valid UTF-8 (byte 24)"}));
}

TEST(Config, EscapesThatDecodeToBytesOutsideUtf8AreConfigErrors) {
  // yaml-cpp decodes "\N" (next line) and "\_" (no-break space) to the single bytes 0x85 and
  // 0xa0, which are not UTF-8: refused (in keys too) instead of failing later in a JSON file.
  for (const char* text : {"mapping:\n  labels: [\"a\\N\", b]\n", "x: \"\\_\"\n", "\"k\\N\": 1\n"})
    EXPECT_TRUE(ThrowsWith<ConfigError>([&] { Config::Parse(text, "x.yaml"); },
                                        {"x.yaml:", "not valid UTF-8 text"}))
        << text;
  EXPECT_NO_THROW(Config::Parse("x: \"\\xe9t\\u00e9\"\n", "x.yaml"));  // é, é: fine
}

}  // namespace
}  // namespace hsm

namespace hsm {
namespace {

TEST(Config, AListOrMapAsAKeyIsAConfigErrorNamingTheLine) {
  EXPECT_TRUE(ThrowsWith<ConfigError>(
      [] { Config::Parse("mapping:\n  observation:\n    ? [a, b]\n    : 1\n", "x.yaml"); },
      {"x.yaml:3: a key must be a plain name"}));
  EXPECT_TRUE(ThrowsWith<ConfigError>([] { Config::Parse("a:\n  - {? {b: 1} : 2}\n", "y.yaml"); },
                                      {"y.yaml:2: a key must"}));
}

TEST(Config, FileExistsIsFalseForANameTooLong) {
  EXPECT_FALSE(FileExists(internal::Concat("/tmp/", std::string(5000, 'x'))));
}

}  // namespace
}  // namespace hsm
