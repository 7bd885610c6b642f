#include "hsm/eval/figures.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "common/test_util.h"
#include "hsm/core/error.h"

namespace hsm::eval {
namespace {

using hsm::testing::TempDir;
using hsm::testing::ThrowsWith;

std::string FiguresJson(const std::string& figures) {
  return R"({"format": "hsm.figures", "version": 1, "hsm_versions": ["v1"], "figures": {)" +
         figures + "}}";
}

const FigureComparison& Row(const std::vector<FigureComparison>& rows, const std::string& name) {
  for (const auto& r : rows)
    if (r.name == name) return r;
  throw std::runtime_error("no row " + name);
}

TEST(Figures, DefaultRuleFollowsTheKindOfFigure) {
  const FigureRule acc = DefaultFigureRule("timelines/aruba/pooled accuracy", 0.8);
  EXPECT_TRUE(acc.higher_is_better);
  EXPECT_FALSE(acc.relative);
  EXPECT_DOUBLE_EQ(acc.tolerance, 0.005);
  const FigureRule loss = DefaultFigureRule("offices/o/replay mean log-loss", 1.3);
  EXPECT_FALSE(loss.higher_is_better);
  EXPECT_TRUE(loss.relative);
  EXPECT_NEAR(loss.Allowed(1.3), 0.013, 1e-12);
  EXPECT_FALSE(
      DefaultFigureRule("timelines/aruba/presence hsm Brier score", 0.05).higher_is_better);
  const FigureRule speed = DefaultFigureRule("benchmarks/rgbd/decimate 4 speed-up", 0.9);
  EXPECT_TRUE(speed.relative);
  EXPECT_NEAR(speed.Allowed(3.0), 0.75, 1e-12);
}

TEST(Figures, ComparisonJudgesEachFigureByItsDirectionAndTolerance) {
  TempDir tmp;
  const std::string base = tmp.Write("baselines.yaml",
                                     "figures:\n"
                                     "  a/acc: {value: 0.80, tolerance: 0.01, better: higher}\n"
                                     "  a/loss: {value: 1.0, tolerance: 0.1, better: lower}\n"
                                     "  a/speed: {value: 4.0, relative_tolerance: 0.25}\n"
                                     "  a/gone: {value: 0.5}\n"
                                     "  a/edge: {value: 0.5, tolerance: 0.01}\n");
  const std::string run =
      tmp.Write("figures.json", FiguresJson(R"("a/acc": 0.785, "a/loss": 0.85, "a/speed": 3.1,)"
                                            R"( "a/edge": 0.49, "a/extra": 7)"));
  const FigureSet old_set = ReadFigureSet(base), new_set = ReadFigureSet(run);
  ASSERT_EQ(old_set.figures.size(), 5u);
  EXPECT_EQ(new_set.versions, std::vector<std::string>{"v1"});
  const auto rows = CompareFigureSets(old_set, new_set);
  ASSERT_EQ(rows.size(), 6u);
  EXPECT_EQ(Row(rows, "a/acc").change, FigureChange::kRegressed);  // -0.015 past 0.01
  EXPECT_EQ(Row(rows, "a/loss").change, FigureChange::kImproved);  // lower by 0.15
  EXPECT_EQ(Row(rows, "a/speed").change, FigureChange::kHolds);    // -0.9 within 25 % of 4
  EXPECT_EQ(Row(rows, "a/gone").change, FigureChange::kMissing);
  EXPECT_EQ(Row(rows, "a/edge").change, FigureChange::kHolds);  // exactly the tolerance
  EXPECT_EQ(Row(rows, "a/extra").change, FigureChange::kNew);
  EXPECT_DOUBLE_EQ(Row(rows, "a/gone").rule.tolerance, 0.005);  // the default for [0, 1]

  const Json j = FigureComparisonToJson(old_set, new_set, rows);
  EXPECT_EQ(j["format"], "hsm.figure-comparison");
  EXPECT_EQ(j["counts"]["regressed"], 1);
  EXPECT_EQ(j["counts"]["holds"], 2);
  const std::string text = FigureComparisonToText(old_set, new_set, rows, false);
  EXPECT_NE(text.find("4 figures compared, 1 regressed, 1 improved, 1 missing, 1 new"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("| a/acc | 0.8000 | 0.7850 | -0.0150 |"), std::string::npos) << text;
  EXPECT_EQ(text.find("a/edge"), std::string::npos) << "a figure that holds is listed only --all";
  EXPECT_NE(FigureComparisonToText(old_set, new_set, rows, true).find("a/edge"), std::string::npos);
}

TEST(Figures, BlessedBaselinesKeepTheirRulesAndReadBack) {
  TempDir tmp;
  const std::string base = tmp.Write(
      "b.yaml", "figures:\n  'x/loss, a: b': {value: 2, tolerance: 0.3, better: lower}\n");
  const std::string run = tmp.Write("f.json", FiguresJson(R"("x/loss, a: b": 2.5, "x/acc": 0.7)"));
  const FigureSet old_set = ReadFigureSet(base), new_set = ReadFigureSet(run);
  const auto rows = CompareFigureSets(old_set, new_set);
  const std::string blessed = tmp.Write("blessed.yaml", BaselinesYaml(new_set, rows));
  const FigureSet back = ReadFigureSet(blessed);
  ASSERT_EQ(back.figures.size(), 2u);
  const Figure* loss = back.Find("x/loss, a: b");
  ASSERT_NE(loss, nullptr);
  EXPECT_DOUBLE_EQ(loss->value, 2.5);
  EXPECT_DOUBLE_EQ(loss->rule->tolerance, 0.3);
  EXPECT_FALSE(loss->rule->higher_is_better);
  const Figure* acc = back.Find("x/acc");
  ASSERT_NE(acc, nullptr);
  EXPECT_DOUBLE_EQ(acc->rule->tolerance, 0.005);
  EXPECT_TRUE(acc->rule->higher_is_better);
}

TEST(Figures, AWorkflowFolderIsReadThroughItsReport) {
  TempDir tmp;
  std::filesystem::create_directories(tmp.File("run/report"));
  tmp.Write("run/report/figures.json", FiguresJson(R"("k/s/x": 0.5)"));
  EXPECT_EQ(ReadFigureSet(tmp.File("run")).figures.size(), 1u);
  std::filesystem::create_directories(tmp.File("empty"));
  EXPECT_TRUE(ThrowsWith<IoError>([&] { ReadFigureSet(tmp.File("empty")); },
                                  {"empty", "report/figures.json"}));
}

TEST(Figures, BadFilesAreErrorsNamingFileAndFigure) {
  TempDir tmp;
  const auto bad_yaml = [&](const std::string& text, const std::vector<std::string>& parts) {
    const std::string p = tmp.Write("bad.yaml", text);
    EXPECT_TRUE(ThrowsWith<DataError>([&] { ReadFigureSet(p); }, parts));
  };
  bad_yaml("x: 1\n", {"bad.yaml", "figures:"});
  bad_yaml("figures:\n  a: {tolerance: 0.1}\n", {"figures.'a'", "needs a value"});
  bad_yaml("figures:\n  a: {value: 1, better: up}\n", {"figures.'a'.better", "higher or lower"});
  bad_yaml("figures:\n  a: {value: 1, tolerence: 1}\n", {"unknown key 'tolerence'"});
  bad_yaml("figures:\n  a: {value: one}\n", {"figures.'a'.value", "not a number"});
  bad_yaml("figures:\n  a: {value: 1, tolerance: -1}\n", {"tolerance is a number >= 0"});
  bad_yaml("figures:\n  a: {value: .nan}\n", {"'a'", "not a finite number"});
  bad_yaml("figures:\n  a: {value: 1, tolerance: 1, relative_tolerance: 1}\n", {"not both"});
  bad_yaml("figures: [unclosed\n", {"bad.yaml", "not valid YAML"});
  bad_yaml("figures:\n  a\xff: {value: 1}\n", {"bad.yaml", "not valid UTF-8"});  // a raw byte
  bad_yaml("figures:\n  ? {a: 1}\n  : {value: 1}\n", {"bad.yaml", "name is a map"});
  bad_yaml("figures:\n  a: {? [x]\n     : 1, value: 1}\n", {"figures.'a'", "not a string"});
  const std::string wrong = tmp.Write("w.json", R"({"format": "hsm.replay", "version": 1})");
  EXPECT_TRUE(ThrowsWith<DataError>([&] { ReadFigureSet(wrong); }, {"w.json", "hsm.figures"}));
  const std::string text = tmp.Write("t.json", FiguresJson(R"("a": "high")"));
  EXPECT_TRUE(ThrowsWith<DataError>([&] { ReadFigureSet(text); }, {"t.json", "'a'"}));
  EXPECT_TRUE(ThrowsWith<IoError>([&] { ReadFigureSet(tmp.File("none.json")); }, {"none.json"}));
}

}  // namespace
}  // namespace hsm::eval
