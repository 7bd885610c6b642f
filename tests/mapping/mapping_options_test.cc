#include "hsm/mapping/mapping_options.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "common/test_util.h"
#include "hsm/core/error.h"
#include "hsm/core/file.h"
#include "hsm/mapping/context_mapper.h"

namespace hsm::mapping {
namespace {

using hsm::testing::TempDir;
using hsm::testing::ThrowsWith;

MappingOptions Read(const std::string& yaml, const std::string& base_dir = ".") {
  const Config c = Config::Parse(yaml, "mapping.yaml");
  MappingOptions o = ReadMappingOptions(c, base_dir);
  c.Finish();
  return o;
}

const char kEveryKey[] = R"(
labels: [work, rest, talk]
transition:
  stay_probability: 0.8
  boost: 0.1
  boost_edges: [[work, rest], [rest, talk]]
periodicities:
  - {name: day, period_s: 86400, slot_s: 1800, offset_s: 3600}
  - {name: shift, period_s: 28800, slot_s: 600}
historical:
  method: dirichlet
  learning_rate: 0.5
  floor: 0.01
  forgetting: 0.9
  prior_count: 0.25
  commit: observation
  update_from: evidence
fusion:
  temporal_weight: 0.7
  default_source_weight: 0.9
  source_weights: {posture: 2, objects: 0.5}
  periodic_weights: {shift: 0.3}
  periodic_mode: product
  step_s: 30
  likelihood_floor: 0.001
observation:
  nearby_radius_m: 1.5
  empty_cell: {rest: 1, talk: 3}
logistic:
  proximity: {w: [1, 0, -1], b: [0.5, 0.5, 0.5]}
)";

TEST(ReadMappingOptions, DefaultsFromAnEmptyConfig) {
  const MappingOptions o = Read("");
  EXPECT_EQ(o.labels, LabelSet::OfficeContexts());
  EXPECT_EQ(o.transition.stay_probability, 0.9);
  EXPECT_EQ(o.transition.boost, 0.05);
  EXPECT_FALSE(o.transition.edges_from_config);
  ASSERT_EQ(o.periodicities.size(), 3u);
  EXPECT_EQ(o.periodicities[1].name, "week");
  EXPECT_EQ(o.periodicities[1].period_s, 7 * 86400.0);
  EXPECT_TRUE(o.periodicities[2] == SpectralPeriodicity());
  EXPECT_EQ(o.periodicities[2].name, "rhythms");
  EXPECT_EQ(o.periodicities[2].period_s, 4 * kSecondsPerWeek);
  EXPECT_EQ(o.periodicities[2].harmonics(), 112);
  // Three stays on the slot maps, three on the spectral map.
  ASSERT_EQ(o.model_choice.candidates.size(), 6u);
  EXPECT_EQ(o.model_choice.candidates[0].name, "stay x1");
  EXPECT_EQ(*o.model_choice.candidates[2].periodicity_kind, "slots");
  EXPECT_EQ(o.model_choice.candidates[4].name, "spectral x10");
  EXPECT_EQ(*o.model_choice.candidates[4].stay_scale, 10);
  EXPECT_EQ(*o.model_choice.candidates[4].periodicity_kind, "spectral");
  EXPECT_EQ(CandidateMappingOptions(o, o.model_choice.candidates[4]).periodicities.size(), 1u);
  EXPECT_EQ(CandidateMappingOptions(o, o.model_choice.candidates[1]).periodicities.size(), 2u);
  EXPECT_EQ(UsableCandidates(o).size(), 6u);
  // A config with slot periodicities only uses the three stays on them.
  const MappingOptions day = Read("periodicities:\n  - {name: day}\n");
  const auto usable = UsableCandidates(day);
  ASSERT_EQ(usable.size(), 3u);
  EXPECT_EQ(usable[2].name, "stay x100");
  EXPECT_EQ(day.ToJson()["model_choice"]["candidates"].size(), 3u);
  EXPECT_EQ(ContextMapper(day).candidates(), 3);
  EXPECT_EQ(o.historical.method, "dirichlet");
  EXPECT_EQ(o.historical.commit, "slot");
  EXPECT_EQ(o.fusion.periodic_mode, "transition");
  EXPECT_EQ(o.historical_update_from, "posterior");
  EXPECT_EQ(o.fusion.step_s, 60.0);
  EXPECT_EQ(o.fusion.likelihood_floor, 1e-6);
  EXPECT_FALSE(o.observation.empty_cell.has_value());
  EXPECT_EQ(o.logistic.k(), 6);
}

TEST(ReadMappingOptions, ReadsEveryKey) {
  const MappingOptions o = Read(kEveryKey);
  EXPECT_EQ(o.labels, LabelSet({"work", "rest", "talk"}));
  EXPECT_EQ(o.transition.stay_probability, 0.8);
  EXPECT_EQ(o.transition.boost, 0.1);
  EXPECT_TRUE(o.transition.edges_from_config);
  using Edge = std::pair<std::string, std::string>;
  EXPECT_EQ(o.transition.boost_edges, (std::vector<Edge>{{"work", "rest"}, {"rest", "talk"}}));
  ASSERT_EQ(o.periodicities.size(), 2u);
  EXPECT_EQ(o.periodicities[0].name, "day");
  EXPECT_EQ(o.periodicities[0].slot_s, 1800);
  EXPECT_EQ(o.periodicities[0].offset_s, 3600);
  EXPECT_EQ(o.periodicities[1].name, "shift");
  EXPECT_EQ(o.periodicities[1].period_s, 28800);
  EXPECT_EQ(o.periodicities[1].slot_s, 600);
  EXPECT_EQ(o.periodicities[1].offset_s, 0);
  EXPECT_EQ(o.historical.method, "dirichlet");
  EXPECT_EQ(o.historical.learning_rate, 0.5);
  EXPECT_EQ(o.historical.floor, 0.01);
  EXPECT_EQ(o.historical.forgetting, 0.9);
  EXPECT_EQ(o.historical.prior_count, 0.25);
  EXPECT_EQ(o.historical.commit, "observation");
  EXPECT_EQ(o.historical_update_from, "evidence");
  EXPECT_EQ(o.fusion.temporal_weight, 0.7);
  EXPECT_EQ(o.fusion.SourceWeight("posture"), 2.0);
  EXPECT_EQ(o.fusion.SourceWeight("objects"), 0.5);
  EXPECT_EQ(o.fusion.SourceWeight("other"), 0.9);  // default_source_weight
  EXPECT_EQ(o.fusion.PeriodicWeight("shift"), 0.3);
  EXPECT_EQ(o.fusion.PeriodicWeight("day"), 1.0);
  EXPECT_EQ(o.fusion.periodic_mode, "product");
  EXPECT_EQ(o.fusion.step_s, 30);
  EXPECT_EQ(o.fusion.likelihood_floor, 0.001);
  EXPECT_EQ(o.observation.nearby_radius_m, 1.5);
  ASSERT_TRUE(o.observation.empty_cell.has_value());
  EXPECT_EQ(*o.observation.empty_cell, (Distribution{0, 0.25, 0.75}));
  ASSERT_TRUE(o.logistic.Has("proximity"));
  EXPECT_EQ(o.logistic.sources().at("proximity").w, (std::vector<double>{1, 0, -1}));
  // The options build a working mapper: the configured edges name known labels.
  ContextMapper m(o);
  EXPECT_NEAR(m.transition().Prob(1, 0), (0.1 + 0.1) / 1.1, 1e-15);
  EXPECT_EQ(m.historical()[1].periodicity().num_slots(), 48);
}

TEST(ReadMappingOptions, UnknownKeyUnderHistoricalAfterFinish) {
  const Config c = Config::Parse("historical:\n  method: bayes\n  forgeting: 0.5\n", "m.yaml");
  MappingOptions o;
  ASSERT_NO_THROW(o = ReadMappingOptions(c));
  EXPECT_EQ(o.historical.method, "bayes");
  EXPECT_EQ(o.historical.forgetting, 0.95);                 // the typo kept the default...
  EXPECT_TRUE(ThrowsWith<ConfigError>([&] { c.Finish(); },  // ...and Finish() reports it
                                      {"m.yaml: historical.forgeting: unknown key"}));
}

TEST(ReadMappingOptions, UnknownKeysElsewhere) {
  EXPECT_TRUE(ThrowsWith<ConfigError>([] { Read("transition:\n  stay_probabilty: 0.8\n"); },
                                      {"mapping.yaml: transition.stay_probabilty: unknown key"}));
  EXPECT_TRUE(ThrowsWith<ConfigError>(
      [] { Read("periodicities:\n  - {name: day, period_s: 86400, slot: 600}\n"); },
      {"mapping.yaml: periodicities[0].slot: unknown key"}));
  EXPECT_TRUE(ThrowsWith<ConfigError>([] { Read("fusion:\n  steps: 30\n"); },
                                      {"mapping.yaml: fusion.steps: unknown key"}));
  EXPECT_TRUE(
      ThrowsWith<ConfigError>([] { Read("label: [a, b]\n"); }, {"mapping.yaml: label: unknown"}));
}

TEST(ReadMappingOptions, BadValuesAreConfigErrors) {
  EXPECT_TRUE(ThrowsWith<ConfigError>([] { Read("historical:\n  method: foo\n"); },
                                      {"historical.method must be bayes or dirichlet, got 'foo'"}));
  EXPECT_TRUE(ThrowsWith<ConfigError>([] { Read("historical:\n  update_from: truth\n"); },
                                      {"historical.update_from must be posterior or evidence"}));
  EXPECT_TRUE(
      ThrowsWith<ConfigError>([] { Read("transition:\n  stay_probability: high\n"); },
                              {"mapping.yaml: transition.stay_probability: has the wrong"}));
  EXPECT_TRUE(ThrowsWith<ConfigError>([] { Read("labels: [a, b, a]\n"); }, {"'a' appears twice"}));
  EXPECT_TRUE(ThrowsWith<ConfigError>([] { Read("fusion:\n  periodic_mode: sum\n"); },
                                      {"fusion.periodic_mode must be product or transition"}));
  EXPECT_TRUE(ThrowsWith<ConfigError>([] { Read("fusion:\n  step_s: 0\n"); },
                                      {"fusion.step_s must be > 0"}));
  EXPECT_TRUE(ThrowsWith<ConfigError>([] { Read("fusion:\n  periodic_weights: {month: 1}\n"); },
                                      {"fusion.periodic_weights: no periodicity named 'month'"}));
  EXPECT_TRUE(ThrowsWith<ConfigError>(
      [] { Read("periodicities:\n  - {name: day}\n  - {name: day, slot_s: 600}\n"); },
      {"periodicities: name 'day' appears twice"}));
  EXPECT_TRUE(ThrowsWith<ConfigError>(
      [] { Read("periodicities:\n  - {name: day, slot_s: 7000}\n"); }, {"whole number of slots"}));
  EXPECT_TRUE(ThrowsWith<ConfigError>(
      [] { Read("transition:\n  boost_edges: [[tired, relaxed, napping]]\n"); },
      {"mapping.yaml: transition.boost_edges: each edge is [from, to]"}));
  EXPECT_TRUE(ThrowsWith<ConfigError>(
      [] { Read("observation:\n  empty_cell: {sleeping: 1}\n"); },
      {"mapping.yaml: observation.empty_cell.sleeping: not a label of the label set"}));
  EXPECT_TRUE(ThrowsWith<ConfigError>([] { Read("observation:\n  empty_cell: {neutral: 0}\n"); },
                                      {"needs a positive weight"}));
  EXPECT_TRUE(
      ThrowsWith<ConfigError>([] { Read("logistic:\n  posture: {w: [1, 2], b: [0, 0]}\n"); },
                              {"need 6 values each, got 2 and 2"}));
}

TEST(ReadMappingOptions, ConfiguredEdgeWithAnUnknownLabelFailsInTheMapper) {
  const MappingOptions o = Read("transition:\n  boost_edges: [[concentrating, flying]]\n");
  EXPECT_TRUE(ThrowsWith<ConfigError>([&] { ContextMapper m(o); },
                                      {"edge concentrating -> flying names a label"}));
}

TEST(ReadMappingOptions, LogisticModelFileIsRelativeToTheBaseDir) {
  TempDir dir;
  Json j = JsonHeader("logistic", 1);
  j["labels"] = LabelSet::OfficeContexts().names();
  j["sources"] = {{"posture", {{"w", {1, 2, 3, 4, 5, 6}}, {"b", {0, 0, 0, 0, 0, 0}}}}};
  WriteJsonFile(dir.File("model.json"), j);
  const MappingOptions o = Read("logistic_model: model.json\n", dir.path());
  EXPECT_EQ(o.logistic_model_paths, (std::vector<std::string>{"model.json"}));
  ASSERT_TRUE(o.logistic.Has("posture"));
  EXPECT_EQ(o.logistic.sources().at("posture").w, (std::vector<double>{1, 2, 3, 4, 5, 6}));
  // A list of models: sources from both, the later file winning a shared source.
  j["sources"] = {{"H.mprox", {{"w", {0, 0, 0, 0, 2, 0}}, {"intercept", {0, 0, 0, 0, -1, 0}}}},
                  {"posture", {{"w", {6, 5, 4, 3, 2, 1}}, {"b", {0, 0, 0, 0, 0, 0}}}}};
  WriteJsonFile(dir.File("h.json"), j);
  const MappingOptions two = Read("logistic_model: [model.json, h.json]\n", dir.path());
  EXPECT_EQ(two.logistic_model_paths.size(), 2u);
  ASSERT_TRUE(two.logistic.Has("H.mprox"));
  EXPECT_EQ(two.logistic.sources().at("posture").w[0], 6);
}

TEST(MappingOptionsJson, RoundTripIsEqual) {
  for (const char* yaml : {"", kEveryKey}) {
    const MappingOptions o = Read(yaml);
    const Json j = o.ToJson();
    const MappingOptions r = MappingOptionsFromJson(j, "maps.json");
    EXPECT_EQ(r.ToJson(), j) << yaml;
    EXPECT_EQ(r.labels, o.labels);
    EXPECT_EQ(r.transition.boost_edges, o.transition.boost_edges);
    EXPECT_EQ(r.historical.method, o.historical.method);
    EXPECT_EQ(r.historical.floor, o.historical.floor);
    EXPECT_EQ(r.fusion.source_weights, o.fusion.source_weights);
    EXPECT_EQ(r.fusion.step_s, o.fusion.step_s);
    EXPECT_EQ(r.fusion.periodic_mode, o.fusion.periodic_mode);
    EXPECT_EQ(r.observation.empty_cell, o.observation.empty_cell);
    EXPECT_EQ(r.periodicities.size(), o.periodicities.size());
    EXPECT_EQ(r.logistic.ToJson(), o.logistic.ToJson());
  }
}

TEST(MappingOptionsJson, SpectralPeriodicityRoundTrips) {
  const MappingOptions o = Read(
      "periodicities:\n  - {name: day}\n"
      "  - {name: rhythms, kind: spectral, shortest_s: 28800, max_components: 2, "
      "order_window_s: 1209600}\n");
  ASSERT_EQ(o.periodicities.size(), 2u);
  const PeriodicityOptions& p = o.periodicities[1];
  EXPECT_TRUE(p.spectral());
  EXPECT_EQ(p.period_s, 4 * kSecondsPerWeek);  // a spectral map's default base period
  EXPECT_EQ(p.shortest_s, 28800);
  EXPECT_EQ(p.harmonics(), 84);
  EXPECT_EQ(p.max_components, 2);
  EXPECT_EQ(p.order_window_s, 1209600);
  EXPECT_FALSE(o.periodicities[0].spectral());
  const Json j = o.ToJson();
  EXPECT_FALSE(j["periodicities"][0].contains("kind"));  // slot maps' options are unchanged
  const MappingOptions r = MappingOptionsFromJson(j, "maps.json");
  EXPECT_TRUE(r.periodicities[1] == p);
  EXPECT_EQ(r.ToJson(), j);
  EXPECT_TRUE(
      ThrowsWith<ConfigError>([] { Read("periodicities:\n  - {name: day, shortest_s: 3600}\n"); },
                              {"periodicities[0].shortest_s: unknown key"}));
}

TEST(MappingOptionsJson, SpecificValues) {
  const Json j = Read(kEveryKey).ToJson();
  EXPECT_EQ(j["historical"]["method"], "dirichlet");
  EXPECT_EQ(j["historical"]["update_from"], "evidence");
  EXPECT_EQ(j["fusion"]["periodic_mode"], "product");
  EXPECT_EQ(j["fusion"]["source_weights"]["posture"], 2.0);
  EXPECT_EQ(j["observation"]["empty_cell"], Json({{"rest", 0.25}, {"talk", 0.75}}));
  EXPECT_EQ(j["periodicities"][1]["slot_s"], 600.0);
  EXPECT_EQ(j["transition"]["boost_edges"][1], Json({"rest", "talk"}));
}

TEST(MappingOptionsJson, UnknownKeyIsAConfigError) {
  Json j = MappingOptions{}.ToJson();
  j["fusion"]["stepsize"] = 3;
  EXPECT_TRUE(ThrowsWith<ConfigError>([&] { MappingOptionsFromJson(j, "maps.json"); },
                                      {"maps.json (options): fusion.stepsize: unknown key"}));
}

// ---- The repository's configs ----------------------------------------------------------------

MappingOptions ReadRepoConfig(const std::string& name) {
  const std::string path = HSM_SOURCE_DIR "/configs/" + name;
  const Config c = Config::LoadFile(path);
  MappingOptions o = ReadMappingOptions(c.Child("mapping"), DirName(path));
  c.Finish();
  return o;
}

TEST(RepoConfigs, MappingYamlListsExactlyTheDefaults) {
  EXPECT_EQ(ReadRepoConfig("mapping.yaml").ToJson(), MappingOptions{}.ToJson());
}

TEST(RepoConfigs, ThesisConfigDiffersInMethodPeriodicModeAndModelChoice) {
  const MappingOptions t = ReadRepoConfig("mapping-thesis.yaml");
  EXPECT_EQ(t.historical.method, "bayes");
  EXPECT_EQ(t.fusion.periodic_mode, "product");
  EXPECT_TRUE(t.model_choice.candidates.empty());
  MappingOptions d = SingleModelOptions();
  d.historical.method = "bayes";
  d.fusion.periodic_mode = "product";
  EXPECT_EQ(t.ToJson(), d.ToJson());
}

}  // namespace
}  // namespace hsm::mapping

namespace hsm::mapping {
namespace {

TEST(ReadMappingOptions, EmptyCellWeightsReadBackBitForBit) {
  // Weights that need normalising; the map file stores the normalised values, which must read
  // back unchanged (else a resumed map's options differ and map-merge refuses it).
  const MappingOptions o = Read(
      "observation:\n  empty_cell: {neutral: 2, concentrating: 1, tired: 1, relaxed: 1, "
      "napping: 1, social: 1}\n");
  ASSERT_TRUE(o.observation.empty_cell.has_value());
  EXPECT_NEAR((*o.observation.empty_cell)[5], 2.0 / 7, 1e-15);
  const MappingOptions back = MappingOptionsFromJson(o.ToJson(), "maps.json");
  EXPECT_EQ(*back.observation.empty_cell, *o.observation.empty_cell);
  EXPECT_EQ(back.ToJson(), o.ToJson());
}

TEST(ReadMappingOptions, DataLabelsReplaceTheDefaultsBeforeLabelDependentKeys) {
  const LabelSet data({"Sleeping", "Relax"});
  const Config c = Config::Parse("observation:\n  empty_cell: {Relax: 1}\n", "m.yaml");
  const MappingOptions o = ReadMappingOptions(c, ".", &data);
  EXPECT_EQ(o.labels, data);
  EXPECT_EQ(*o.observation.empty_cell, (std::vector<double>{0, 1}));
  // Office-context keys against a dataset's labels, and a labels key that disagrees, fail.
  const Config office = Config::Parse("observation:\n  empty_cell: {neutral: 1}\n", "m.yaml");
  EXPECT_TRUE(ThrowsWith<ConfigError>([&] { ReadMappingOptions(office, ".", &data); },
                                      {"m.yaml", "empty_cell.neutral"}));
  const Config other = Config::Parse("labels: [a, b]\n", "m.yaml");
  EXPECT_TRUE(ThrowsWith<ConfigError>([&] { ReadMappingOptions(other, ".", &data); },
                                      {"m.yaml", "labels"}));
}

TEST(MappingOptionsCheck, LabelDependentSizesMustMatchTheLabelSet) {
  MappingOptions o;
  o.observation.empty_cell = std::vector<double>{0.5, 0.5};
  EXPECT_TRUE(ThrowsWith<ConfigError>([&] { o.Check(); }, {"empty_cell", "6"}));
  o.observation.empty_cell.reset();
  o.logistic = perception::LogisticModel(3);
  o.logistic.Set("H", {{1, 0, -1}, {0, 0, 0}});
  EXPECT_TRUE(ThrowsWith<ConfigError>([&] { o.Check(); }, {"logistic", "3"}));
}

}  // namespace
}  // namespace hsm::mapping
