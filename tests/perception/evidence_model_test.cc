#include "hsm/perception/evidence_model.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "common/test_util.h"
#include "hsm/core/error.h"

namespace hsm::perception {
namespace {

using hsm::testing::TempDir;
using hsm::testing::ThrowsWith;

TEST(LogisticModel, PredictIsEquation2_5) {
  LogisticModel m(3);
  m.Set("posture", {{1, 0, -1}, {0.5, 0.5, 0.5}});
  std::vector<double> out(3);
  m.Predict("posture", 1.5, out);
  // w (C - b) = (1, 0, -1): P = (e, 1, 1/e) / (e + 1 + 1/e).
  const double z = std::exp(1.0) + 1.0 + std::exp(-1.0);
  EXPECT_NEAR(out[0], std::exp(1.0) / z, 1e-15);
  EXPECT_NEAR(out[1], 1.0 / z, 1e-15);
  EXPECT_NEAR(out[2], std::exp(-1.0) / z, 1e-15);
  EXPECT_NEAR(out[0], 0.66524095577482, 1e-12);
  EXPECT_NEAR(out[1], 0.24472847105480, 1e-12);
  EXPECT_NEAR(out[2], 0.09003057317038, 1e-12);
}

TEST(LogisticModel, PredictWithPerContextThresholds) {
  LogisticModel m(2);
  m.Set("proximity", {{2, -2}, {1, 3}});
  std::vector<double> out(2);
  m.Predict("proximity", 2.0, out);
  // w (C - b) = (2 * 1, -2 * -1) = (2, 2): equal.
  EXPECT_NEAR(out[0], 0.5, 1e-15);
  EXPECT_NEAR(out[1], 0.5, 1e-15);
  m.Predict("proximity", 3.0, out);
  // (4, 0): 1 / (1 + e^-4).
  EXPECT_NEAR(out[0], 1 / (1 + std::exp(-4.0)), 1e-15);
}

TEST(LogisticModel, LargeSlopesDoNotOverflow) {
  LogisticModel m(3);
  m.Set("s", {{1000, -1000, 0}, {0, 0, 0}});
  std::vector<double> out(3);
  m.Predict("s", 1.0, out);  // exponents 1000, -1000, 0
  EXPECT_EQ(out[0], 1.0);
  EXPECT_EQ(out[1], 0.0);
  EXPECT_GE(out[2], 0.0);
  EXPECT_LT(out[2], 1e-300);
  m.Predict("s", -1.0, out);  // -1000, 1000, 0
  EXPECT_EQ(out[1], 1.0);
  for (double v : out) EXPECT_TRUE(std::isfinite(v));
}

TEST(LogisticModel, UnknownSourceIsAConfigError) {
  LogisticModel m(3);
  m.Set("posture", {{1, 0, -1}, {0, 0, 0}});
  std::vector<double> out(3);
  EXPECT_TRUE(m.Has("posture"));
  EXPECT_FALSE(m.Has("objects"));
  EXPECT_TRUE(
      ThrowsWith<ConfigError>([&] { m.Predict("objects", 1.0, out); },
                              {"no logistic model (eq. 2.5) for evidence source 'objects'"}));
}

TEST(LogisticModel, WrongSizesAreConfigErrors) {
  LogisticModel m(3);
  EXPECT_TRUE(ThrowsWith<ConfigError>(
      [&] {
        m.Set("s", {{1, 2}, {0, 0, 0}});
      },
      {"source 's'", "need 3 values each, got 2 and 3"}));
  EXPECT_TRUE(ThrowsWith<ConfigError>(
      [&] {
        m.Set("s", {{1, 2, 3}, {0, 0, 0, 0}});
      },
      {"got 3 and 4"}));
  EXPECT_TRUE(ThrowsWith<ConfigError>(
      [&] {
        m.Set("s", {{1, std::numeric_limits<double>::infinity(), 3}, {0, 0, 0}});
      },
      {"parameter 1 is not finite"}));
  EXPECT_TRUE(m.sources().empty());
}

TEST(LogisticModel, FromConfig) {
  const Config c = Config::Parse(
      "logistic:\n  posture: {w: [1, 0, -1], b: [0.5, 0.5, 0.5]}\n  objects: {w: [0, 0, 1], b: "
      "[0, 0, 0]}\n",
      "m.yaml");
  const LogisticModel m = LogisticModel::FromConfig(c.Child("logistic"), 3);
  EXPECT_NO_THROW(c.Finish());
  ASSERT_EQ(m.sources().size(), 2u);
  EXPECT_EQ(m.sources().at("posture").w, (std::vector<double>{1, 0, -1}));
  EXPECT_EQ(m.sources().at("objects").b, (std::vector<double>{0, 0, 0}));
  const Json j = m.ToJson();
  EXPECT_EQ(j["posture"]["b"], Json({0.5, 0.5, 0.5}));
}

TEST(LogisticModel, FromConfigErrors) {
  const Config missing_b = Config::Parse("logistic:\n  posture: {w: [1, 0, -1]}\n", "m.yaml");
  EXPECT_TRUE(ThrowsWith<ConfigError>(
      [&] { LogisticModel::FromConfig(missing_b.Child("logistic"), 3); },
      {"m.yaml: logistic.posture: needs a w list and either a b or an intercept list"}));
  const Config typo =
      Config::Parse("logistic:\n  posture: {w: [1, 0, -1], b: [0, 0, 0], c: 1}\n", "t.yaml");
  LogisticModel::FromConfig(typo.Child("logistic"), 3);
  EXPECT_TRUE(
      ThrowsWith<ConfigError>([&] { typo.Finish(); }, {"t.yaml: logistic.posture.c: unknown key"}));
}

TEST(LogisticModel, FromJsonFile) {
  TempDir dir;
  const LabelSet labels({"a", "b", "c"});
  Json j = JsonHeader("logistic", 1);
  j["labels"] = labels.names();
  j["sources"] = {{"posture", {{"w", {1, 0, -1}}, {"b", {0.5, 0.5, 0.5}}}}};
  WriteJsonFile(dir.File("m.json"), j);
  const LogisticModel m = LogisticModel::FromJsonFile(dir.File("m.json"), labels);
  std::vector<double> out(3);
  m.Predict("posture", 1.5, out);
  EXPECT_NEAR(out[1], 1.0 / (std::exp(1.0) + 1.0 + std::exp(-1.0)), 1e-15);

  EXPECT_TRUE(ThrowsWith<DataError>(
      [&] {
        LogisticModel::FromJsonFile(dir.File("m.json"), LabelSet({"a", "b", "d"}));
      },
      {"the model's labels differ"}));
  j["sources"]["posture"]["w"] = {1, 0};
  WriteJsonFile(dir.File("bad.json"), j);
  EXPECT_TRUE(
      ThrowsWith<DataError>([&] { LogisticModel::FromJsonFile(dir.File("bad.json"), labels); },
                            {"bad.json", "need 3 values each"}));
  j["format"] = "hsm.maps";
  WriteJsonFile(dir.File("format.json"), j);
  EXPECT_TRUE(
      ThrowsWith<DataError>([&] { LogisticModel::FromJsonFile(dir.File("format.json"), labels); },
                            {"expected \"hsm.logistic\""}));
}

TEST(LogisticModel, InterceptsGiveTheSameModelAndAllowFlatContexts) {
  LogisticModel m(3);
  m.Set("thesis", {{1, 0, -1}, {0.5, 0.5, 0.5}, {}});
  // a_e = -w_e b_e gives the same probabilities; the thresholds are derived back.
  m.Set("intercept", {{1, 0, -1}, {}, {-0.5, 0.0, 0.5}});
  std::vector<double> p1(3), p2(3);
  for (double c : {-2.0, 0.0, 1.5, 4.0}) {
    m.Predict("thesis", c, p1);
    m.Predict("intercept", c, p2);
    for (int e = 0; e < 3; ++e) EXPECT_NEAR(p1[e], p2[e], 1e-15);
  }
  EXPECT_NEAR(m.sources().at("intercept").b[0], 0.5, 1e-15);
  EXPECT_TRUE(std::isnan(m.sources().at("intercept").b[1]));  // w = 0: no threshold
  // A context with no slope but a higher base rate: not expressible as w (C - b).
  m.Set("flat", {{0, 0, 0}, {}, {std::log(2.0), 0, 0}});
  m.Predict("flat", 7.0, p1);
  EXPECT_NEAR(p1[0], 0.5, 1e-15);
  EXPECT_NEAR(p1[1], 0.25, 1e-15);
  // JSON round trip keeps the intercepts; config form accepts them; both b and intercept is an
  // error.
  TempDir dir;
  Json j = JsonHeader("logistic", 1);
  j["labels"] = {"a", "b", "c"};
  j["sources"] = m.ToJson();
  EXPECT_EQ(j["sources"]["flat"].count("b"), 0u);
  WriteJsonFile(dir.File("m.json"), j);
  const LogisticModel r =
      LogisticModel::FromJsonFile(dir.File("m.json"), LabelSet({"a", "b", "c"}));
  r.Predict("flat", 7.0, p2);
  EXPECT_NEAR(p2[0], 0.5, 1e-15);
  const Config c = Config::Parse("l:\n  s: {w: [0, 1, 0], intercept: [1, 0, 0]}\n", "c.yaml");
  EXPECT_NEAR(LogisticModel::FromConfig(c.Child("l"), 3).sources().at("s").intercept[0], 1.0, 0);
  const Config both =
      Config::Parse("l:\n  s: {w: [0, 1, 0], b: [0, 0, 0], intercept: [1, 0, 0]}\n", "c.yaml");
  EXPECT_TRUE(ThrowsWith<ConfigError>([&] { LogisticModel::FromConfig(both.Child("l"), 3); },
                                      {"either a b or an intercept list"}));
  EXPECT_TRUE(ThrowsWith<ConfigError>(
      [&] {
        m.Set("s", {{1, 1, 1}, {}, {0, 0}});
      },
      {"w and intercept need 3 values each, got 3 and 2"}));
}

}  // namespace
}  // namespace hsm::perception
