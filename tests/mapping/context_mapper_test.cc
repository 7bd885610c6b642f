#include "hsm/mapping/context_mapper.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "common/test_util.h"
#include "hsm/core/distribution.h"
#include "hsm/core/error.h"
#include "hsm/mapping/replay.h"

namespace hsm::mapping {
namespace {

using hsm::testing::ExpectNear;

using hsm::testing::ThrowsWith;

using Vec = std::vector<double>;

// K = 3 labels {a, b, c}, p = 0.9 (T = 0.85 I + 0.05 11^T; the default boost edges name office
// contexts and are skipped), step 60 s, no periodicities unless a test adds them, thesis Bayes
// maps (eq. 2.17) committed at once, and the thesis' product fusion (eq. 2.18); one model (the
// model choice has its own tests below).
MappingOptions ThreeLabels() {
  MappingOptions o;
  o.model_choice.candidates.clear();
  o.labels = LabelSet({"a", "b", "c"});
  o.transition.stay_probability = 0.9;
  o.periodicities.clear();
  o.historical.method = "bayes";
  o.historical.commit = "observation";
  o.fusion.periodic_mode = "product";
  o.fusion.step_s = 60;
  o.fusion.temporal_weight = 1.0;
  return o;
}

MappingOptions WithDay(MappingOptions o) {
  o.periodicities = {{"day", kSecondsPerDay, 900.0, 0.0}};
  return o;
}

MappingOptions WithDayAndWeek(MappingOptions o) {
  o.periodicities = {{"day", kSecondsPerDay, 900.0, 0.0}, {"week", kSecondsPerWeek, 900.0, 0.0}};
  return o;
}

Vec Normalised(Vec v) {
  Normalize(v);
  return v;
}

Vec Fuse(ContextMapper& m, CellId c, double t, const Vec& e, double weight = 1.0) {
  const LikelihoodTerm term{weight, e};
  const auto post = m.Fuse(c, t, std::span<const LikelihoodTerm>(&term, 1));
  return Vec(post.begin(), post.end());
}

const Vec kP1 = {0.6, 0.3, 0.1};
const Vec kL2 = {0.1, 0.7, 0.2};
const Vec kM = {0.5, 0.3, 0.2};  // a historical prior (above the floor, so stored as is)

// ---- Evidence terms -------------------------------------------------------------------------

TEST(ContextMapperFuse, OneTermWithoutHistoryGivesTheEvidence) {
  ContextMapper m(ThreeLabels());
  ExpectNear(Fuse(m, 4, 0, kP1), kP1, 1e-15);
  ASSERT_TRUE(m.instant().Has(4));
  ExpectNear(Vec(m.instant().Get(4), m.instant().Get(4) + 3), kP1, 1e-15);
  EXPECT_EQ(m.instant().state_time(4), 0);
  EXPECT_EQ(m.instant().fused_time(4), 0);
}

TEST(ContextMapperFuse, TwoTermsMultiply) {
  ContextMapper m(ThreeLabels());
  const LikelihoodTerm terms[] = {{1.0, kP1}, {1.0, kL2}};
  const auto post = m.Fuse(0, 0, terms);
  // (0.06, 0.21, 0.02) / 0.29.
  ExpectNear(Vec(post.begin(), post.end()), {0.06 / 0.29, 0.21 / 0.29, 0.02 / 0.29});
}

TEST(ContextMapperFuse, WeightTwoSquaresTheEvidence) {
  ContextMapper m(ThreeLabels());
  // (0.36, 0.09, 0.01) / 0.46.
  ExpectNear(Fuse(m, 0, 0, kP1, 2.0), {0.36 / 0.46, 0.09 / 0.46, 0.01 / 0.46});
}

TEST(ContextMapperFuse, WeightZeroIgnoresTheTerm) {
  ContextMapper m(ThreeLabels());
  const LikelihoodTerm terms[] = {{0.0, kP1}, {1.0, kL2}};
  const auto post = m.Fuse(0, 0, terms);
  ExpectNear(Vec(post.begin(), post.end()), kL2);
}

TEST(ContextMapperFuse, LikelihoodFloorPreventsAVeto) {
  ContextMapper m(ThreeLabels());  // likelihood_floor 1e-6
  const double z = 1 + 2e-6;
  ExpectNear(Fuse(m, 0, 0, {1, 0, 0}), {1 / z, 1e-6 / z, 1e-6 / z}, 1e-15);
}

TEST(ContextMapperFuse, UniformEvidenceHasEntropyLnK) {
  ContextMapper m(ThreeLabels());
  EXPECT_NEAR(Entropy(Fuse(m, 0, 0, {0.2, 0.2, 0.2})), std::log(3.0), 1e-15);
}

// ---- Temporal term (eq. 2.16 inside eq. 2.18) -----------------------------------------------

TEST(ContextMapperFuse, OneStepLaterMultipliesByTPosterior) {
  ContextMapper m(ThreeLabels());
  Fuse(m, 0, 0, kP1);
  // T p1 = 0.85 p1 + 0.05 = (0.56, 0.305, 0.135); times l2 = (0.056, 0.2135, 0.027) / 0.2965.
  ExpectNear(Fuse(m, 0, 60, kL2), {0.056 / 0.2965, 0.2135 / 0.2965, 0.027 / 0.2965});
  EXPECT_EQ(m.instant().state_time(0), 60);
}

TEST(ContextMapperFuse, TwoStepsLaterUsesTSquared) {
  ContextMapper m(ThreeLabels());
  Fuse(m, 0, 0, kP1);
  // T^2 p1 = 0.7225 p1 + 0.0925 = (0.526, 0.30925, 0.16475); times l2 = (0.0526, 0.216475,
  // 0.03295) / 0.302025.
  ExpectNear(Fuse(m, 0, 120, kL2), {0.0526 / 0.302025, 0.216475 / 0.302025, 0.03295 / 0.302025});
}

TEST(ContextMapperFuse, PartialStepsRoundDownOnTheStepGrid) {
  ContextMapper a(ThreeLabels()), b(ThreeLabels());
  Fuse(a, 0, 0, kP1);
  Fuse(b, 0, 0, kP1);
  // 150 s = 2 whole steps: same as at 120, and the state time stays on the grid.
  ExpectNear(Fuse(a, 0, 150, kL2), Fuse(b, 0, 120, kL2), 1e-15);
  EXPECT_EQ(a.instant().state_time(0), 120);
  EXPECT_EQ(a.instant().fused_time(0), 150);
  // 180 s is one step after the state time 120.
  ExpectNear(Fuse(a, 0, 180, kP1), Fuse(b, 0, 180, kP1), 1e-15);
  EXPECT_EQ(a.instant().state_time(0), 180);
}

TEST(ContextMapperFuse, TemporalWeightScalesTheLogOfThePrediction) {
  MappingOptions o = ThreeLabels();
  o.fusion.temporal_weight = 0.5;
  ContextMapper m(o);
  Fuse(m, 0, 0, kP1);
  ExpectNear(Fuse(m, 0, 60, kL2),
             Normalised({0.1 * std::sqrt(0.56), 0.7 * std::sqrt(0.305), 0.2 * std::sqrt(0.135)}));
}

TEST(ContextMapperFuse, TemporalWeightZeroForgetsThePast) {
  MappingOptions o = ThreeLabels();
  o.fusion.temporal_weight = 0;
  ContextMapper m(o);
  Fuse(m, 0, 0, kP1);
  ExpectNear(Fuse(m, 0, 60, kL2), kL2);
}

// ---- Periodic term (eq. 2.17 priors inside eq. 2.18) ----------------------------------------

TEST(ContextMapperFuse, PeriodicTermMultipliesTheHistoricalPrior) {
  ContextMapper m(WithDay(ThreeLabels()));
  m.Learn(0, 0, kM);  // commit "observation": from uniform the prior is kM
  // Next day, same slot, no instant estimate yet: (0.3, 0.09, 0.02) / 0.41.
  ExpectNear(Fuse(m, 0, 86400, kP1), {0.3 / 0.41, 0.09 / 0.41, 0.02 / 0.41}, 1e-6);
  // Another cell has no history.
  ExpectNear(Fuse(m, 1, 86400, kP1), kP1, 1e-15);
}

TEST(ContextMapperFuse, PeriodicWeightScalesTheLogOfThePrior) {
  MappingOptions o = WithDay(ThreeLabels());
  o.fusion.periodic_weights["day"] = 2.0;
  ContextMapper m(o);
  m.Learn(0, 0, kM);
  // e * m^2 = (0.15, 0.027, 0.004) / 0.181.
  ExpectNear(Fuse(m, 0, 86400, kP1), {0.15 / 0.181, 0.027 / 0.181, 0.004 / 0.181}, 1e-6);
}

TEST(ContextMapperFuse, DayAndWeekPriorsBothMultiply) {
  ContextMapper m(WithDayAndWeek(ThreeLabels()));
  m.Learn(0, 0, kM);
  Vec prior(3);
  // Day 1: only the day map has slot 0 of the day (week slot 96 is empty).
  ASSERT_TRUE(m.PeriodicPrior(0, 86400, prior));
  ExpectNear(prior, kM, 1e-6);
  // Day 7: both, (0.25, 0.09, 0.04) / 0.38.
  ASSERT_TRUE(m.PeriodicPrior(0, 7 * 86400, prior));
  ExpectNear(prior, {0.25 / 0.38, 0.09 / 0.38, 0.04 / 0.38}, 1e-6);
  // kP1 * kM^2 = (0.15, 0.027, 0.004) / 0.181, as a day weight of 2.
  ExpectNear(Fuse(m, 0, 7 * 86400, kP1), {0.15 / 0.181, 0.027 / 0.181, 0.004 / 0.181}, 1e-6);
}

TEST(ContextMapperFuse, SameTimestampContinuesAndCountsThePeriodicTermOnce) {
  MappingOptions o = WithDay(ThreeLabels());
  o.fusion.temporal_weight = 0.5;  // not applied to a continuation at the same timestamp
  ContextMapper m(o);
  m.Learn(0, 0, kM);
  // e1 * m = (0.3, 0.09, 0.02) / 0.41.
  ExpectNear(Fuse(m, 0, 86400, kP1), {0.3 / 0.41, 0.09 / 0.41, 0.02 / 0.41}, 1e-6);
  // Then e2 * posterior1 = e1 e2 m = (0.03, 0.063, 0.004) / 0.097 (m once, not squared).
  ExpectNear(Fuse(m, 0, 86400, kL2), {0.03 / 0.097, 0.063 / 0.097, 0.004 / 0.097}, 1e-6);
  EXPECT_EQ(m.instant().fused_time(0), 86400);
}

TEST(ContextMapperFuse, SameTimestampWithoutTemporalTermStillContinues) {
  MappingOptions o = ThreeLabels();
  o.fusion.temporal_weight = 0;
  ContextMapper m(o);
  Fuse(m, 0, 30, kP1);
  // (0.06, 0.21, 0.02) / 0.29: the first fusion is kept, not replaced.
  ExpectNear(Fuse(m, 0, 30, kL2), {0.06 / 0.29, 0.21 / 0.29, 0.02 / 0.29});
}

// ---- Periodic mode "transition": the prior shapes the temporal prediction --------------------

MappingOptions PriorInTransition() {
  MappingOptions o = WithDay(ThreeLabels());
  o.fusion.periodic_mode = "transition";
  return o;
}

// (0.3, 0.09, 0.02) / 0.41: the first fusion of a cell has no prediction, so the prior multiplies.
const Vec kPost1 = {0.3 / 0.41, 0.09 / 0.41, 0.02 / 0.41};

TEST(ContextMapperPriorInTransition, FirstFusionMultipliesThePrior) {
  ContextMapper m(PriorInTransition());
  m.Learn(0, 0, kM);
  ExpectNear(Fuse(m, 0, 86400, kP1), kPost1, 1e-6);
}

TEST(ContextMapperPriorInTransition, LaterFusionsMixThePriorIntoThePrediction) {
  ContextMapper m(PriorInTransition());
  m.Learn(0, 0, kM);
  Fuse(m, 0, 86400, kP1);
  // One step: 0.9 post1 + 0.1 kM, times l2 (kM is not multiplied in again).
  const Vec pred1 = {0.9 * kPost1[0] + 0.05, 0.9 * kPost1[1] + 0.03, 0.9 * kPost1[2] + 0.02};
  const Vec post2 = Normalised({0.1 * pred1[0], 0.7 * pred1[1], 0.2 * pred1[2]});
  ExpectNear(Fuse(m, 0, 86400 + 60, kL2), post2, 1e-6);
  // Two steps later: 0.81 post2 + 0.19 kM, times l2.
  const Vec pred2 = {0.81 * post2[0] + 0.19 * 0.5, 0.81 * post2[1] + 0.19 * 0.3,
                     0.81 * post2[2] + 0.19 * 0.2};
  const Vec post3 = Normalised({0.1 * pred2[0], 0.7 * pred2[1], 0.2 * pred2[2]});
  ExpectNear(Fuse(m, 0, 86400 + 180, kL2), post3, 1e-6);
  // Estimate three steps on: 0.729 post3 + 0.271 kM.
  Vec out(3);
  ASSERT_TRUE(m.Estimate(0, 86400 + 360, out));
  ExpectNear(out,
             {0.729 * post3[0] + 0.271 * 0.5, 0.729 * post3[1] + 0.271 * 0.3,
              0.729 * post3[2] + 0.271 * 0.2},
             1e-6);
}

TEST(ContextMapperPriorInTransition, WithoutHistoryItIsTheTransitionModel) {
  ContextMapper m(PriorInTransition());
  Fuse(m, 5, 0, kP1);
  // As OneStepLaterMultipliesByTPosterior: (0.056, 0.2135, 0.027) / 0.2965.
  ExpectNear(Fuse(m, 5, 60, kL2), {0.056 / 0.2965, 0.2135 / 0.2965, 0.027 / 0.2965});
}

TEST(ContextMapperPriorInTransition, SameTimestampStillContinues) {
  ContextMapper m(PriorInTransition());
  m.Learn(0, 0, kM);
  Fuse(m, 0, 86400, kP1);
  // e1 e2 m = (0.03, 0.063, 0.004) / 0.097, as in product mode.
  ExpectNear(Fuse(m, 0, 86400, kL2), {0.03 / 0.097, 0.063 / 0.097, 0.004 / 0.097}, 1e-6);
}

TEST(ContextMapperPriorInTransition, BadModeIsAConfigError) {
  MappingOptions o = ThreeLabels();
  o.fusion.periodic_mode = "sum";
  EXPECT_TRUE(
      ThrowsWith<ConfigError>([&] { ContextMapper m(o); },
                              {"fusion.periodic_mode must be product or transition, got 'sum'"}));
}

// ---- Estimate and prediction ----------------------------------------------------------------

TEST(ContextMapperEstimate, UnobservedCellWithoutHistoryIsFalse) {
  ContextMapper m(WithDay(ThreeLabels()));
  Vec out = {9, 9, 9};
  EXPECT_FALSE(m.Estimate(3, 100, out));
  EXPECT_FALSE(m.Predict(3, 100, 5, out));
  EXPECT_FALSE(m.PeriodicPrior(3, 100, out));
  EXPECT_EQ(out, (Vec{9, 9, 9}));
}

TEST(ContextMapperEstimate, AtTheFusedTimeIsThePosterior) {
  ContextMapper m(WithDay(ThreeLabels()));
  m.Learn(0, 0, kM);
  const Vec post = Fuse(m, 0, 86400, kP1);
  Vec out(3);
  ASSERT_TRUE(m.Estimate(0, 86400, out));
  EXPECT_EQ(out, post);
}

TEST(ContextMapperEstimate, HistoryAloneGivesThePeriodicPrior) {
  ContextMapper m(WithDay(ThreeLabels()));
  m.Learn(2, 0, kM);
  Vec out(3);
  ASSERT_TRUE(m.Estimate(2, 3 * 86400 + 10, out));
  ExpectNear(out, kM, 1e-6);
  EXPECT_FALSE(m.Estimate(2, 900, out));
}

TEST(ContextMapperPredict, NoHistoryAppliesTn) {
  ContextMapper m(ThreeLabels());
  Fuse(m, 0, 0, kP1);
  Vec out(3);
  ASSERT_TRUE(m.Predict(0, 0, 0, out));
  ExpectNear(out, kP1, 1e-15);
  ASSERT_TRUE(m.Predict(0, 0, 1, out));
  ExpectNear(out, {0.56, 0.305, 0.135});
  // T^3 p1 = 0.614125 p1 + 0.385875 / 3.
  ASSERT_TRUE(m.Predict(0, 0, 3, out));
  ExpectNear(out,
             {0.614125 * 0.6 + 0.128625, 0.614125 * 0.3 + 0.128625, 0.614125 * 0.1 + 0.128625});
  // Far ahead: uniform.
  ASSERT_TRUE(m.Predict(0, 0, 100000, out));
  ExpectNear(out, {1.0 / 3, 1.0 / 3, 1.0 / 3});
  EXPECT_TRUE(ThrowsWith<ConfigError>([&] { m.Predict(0, 0, -1, out); },
                                      {"prediction steps must be >= 0, got -1"}));
}

TEST(ContextMapperPredict, WithHistoryMultipliesThePrior) {
  ContextMapper m(WithDay(ThreeLabels()));
  m.Learn(0, 86400 + 60, kM);  // slot 0 of the day holds kM (commit "observation")
  Fuse(m, 0, 0, kP1);          // t = 0 is slot 0 too: post = kP1 * kM = (0.3, 0.09, 0.02) / 0.41
  const Vec post = {0.3 / 0.41, 0.09 / 0.41, 0.02 / 0.41};
  Vec out(3);
  ASSERT_TRUE(m.Predict(0, 0, 1, out));
  // (T post) * kM, normalised.
  ExpectNear(out,
             Normalised({(0.85 * post[0] + 0.05) * 0.5, (0.85 * post[1] + 0.05) * 0.3,
                         (0.85 * post[2] + 0.05) * 0.2}),
             1e-6);
}

TEST(ContextMapper, KnownCellsCombineInstantAndHistorical) {
  ContextMapper m(WithDay(ThreeLabels()));
  Fuse(m, 7, 0, kP1);
  m.Learn(2, 0, kM);
  m.Learn(7, 0, kM);
  EXPECT_EQ(m.KnownCells(), (std::vector<CellId>{2, 7}));
  EXPECT_EQ(m.k(), 3);
  EXPECT_EQ(m.historical().size(), 1u);
}

TEST(ContextMapper, ConfiguredEdgeWithAnUnknownLabelIsAConfigError) {
  MappingOptions o = ThreeLabels();
  o.transition.boost_edges = {{"a", "z"}};
  o.transition.edges_from_config = true;
  EXPECT_TRUE(ThrowsWith<ConfigError>([&] { ContextMapper m(o); }, {"a -> z"}));
}

}  // namespace
}  // namespace hsm::mapping

namespace hsm::mapping {
namespace {

TEST(ContextMapperFuse, AHugeGapKeepsTheStateTimeMovingForward) {
  ContextMapper m(ThreeLabels());
  Fuse(m, 0, 0.0, {0.8, 0.1, 0.1});
  const Vec post = Fuse(m, 0, 1e22, {0.8, 0.1, 0.1});
  // The prediction over the gap is stationary (uniform), so the posterior is the evidence.
  ExpectNear(post, {0.8, 0.1, 0.1}, 1e-9);
  EXPECT_EQ(m.instant().state_time(0), 1e22);
}

TEST(ContextMapperEstimate, AppliesTheTemporalWeightLikeAFusionWithoutEvidence) {
  MappingOptions o = ThreeLabels();
  o.fusion.temporal_weight = 2.0;
  ContextMapper m(o);
  Fuse(m, 0, 0.0, {0.6, 0.3, 0.1});
  Vec est(3);
  ASSERT_TRUE(m.Estimate(0, 60.0, est));
  // One step of T = 0.85 I + 0.05: (0.56, 0.305, 0.135), squared and normalised.
  const Vec pred = {0.85 * 0.6 + 0.05, 0.85 * 0.3 + 0.05, 0.85 * 0.1 + 0.05};
  ExpectNear(est, Normalised({pred[0] * pred[0], pred[1] * pred[1], pred[2] * pred[2]}));
  // A fusion with an uninformative term at that time gives the same.
  ExpectNear(Fuse(m, 0, 60.0, {1.0 / 3, 1.0 / 3, 1.0 / 3}), est);
}

}  // namespace
}  // namespace hsm::mapping

namespace hsm::mapping {
namespace {

// Model choice between two candidates of ThreeLabels() that differ only in the stay
// probability p of eq. 2.16 (0.9 and 0.5), no periodicities.
MappingOptions TwoStays() {
  MappingOptions o = ThreeLabels();
  CandidateOptions sticky, jumpy;
  sticky.name = "sticky";
  jumpy.name = "jumpy";
  jumpy.stay_probability = 0.5;
  o.model_choice.candidates = {sticky, jumpy};
  o.model_choice.forgetting = 1.0;
  return o;
}

MappingOptions Alone(const MappingOptions& o, int m) {
  MappingOptions a = o;
  a.model_choice.candidates = {o.model_choice.candidates[m]};
  return a;
}

double LogDot(const Vec& a, const Vec& b) {
  double s = 0;
  for (size_t i = 0; i < a.size(); ++i) s += a[i] * b[i];
  return std::log(s);
}

TEST(ModelChoice, TheAverageWeighsEachCandidateByItsPredictiveLikelihood) {
  const MappingOptions o = TwoStays();
  ContextMapper m(o), sticky(Alone(o, 0)), jumpy(Alone(o, 1));
  ASSERT_EQ(m.candidates(), 2);
  EXPECT_EQ(m.candidate_name(1), "jumpy");
  // First fusion: both priors are uniform, so both posteriors are the evidence.
  ExpectNear(Fuse(m, 0, 0.0, kP1), Normalised(kP1));
  EXPECT_NEAR(m.last_log_evidence(), std::log((0.6 + 0.3 + 0.1) / 3), 1e-12);
  Fuse(sticky, 0, 0.0, kP1);
  Fuse(jumpy, 0, 0.0, kP1);
  // One step later: each candidate's prior is its own T applied to its own state, and the
  // average weighs the posteriors by exp(S_m + ln Z_m) with S_m = ln Z_m of the first fusion
  // (equal here) and Z_m = sum_e prior_m(e) L(e).
  Vec ps(3), pj(3);
  ASSERT_TRUE(sticky.Estimate(0, 60.0, ps));
  ASSERT_TRUE(jumpy.Estimate(0, 60.0, pj));
  const double zs = std::exp(LogDot(ps, kL2)), zj = std::exp(LogDot(pj, kL2));
  const Vec post_s = Fuse(sticky, 0, 60.0, kL2), post_j = Fuse(jumpy, 0, 60.0, kL2);
  Vec expected(3);
  for (int e = 0; e < 3; ++e) expected[e] = (zs * post_s[e] + zj * post_j[e]) / (zs + zj);
  ExpectNear(Fuse(m, 0, 60.0, kL2), expected, 1e-12);
  // The averaged predictive likelihood: the candidates' Z under their weights before it.
  EXPECT_NEAR(m.last_log_evidence(), std::log(0.5 * zs + 0.5 * zj), 1e-12);
  // The weights now: proportional to Z_s and Z_j.
  Vec w(2);
  m.CandidateWeights(0, w);
  ExpectNear(w, {zs / (zs + zj), zj / (zs + zj)}, 1e-12);
}

TEST(ModelChoice, TheCandidateThatPredictsTheEvidenceWins) {
  // Long stays observed through a noisy classifier: the sticky candidate predicts the next
  // detection better and takes the place's weight; a place with jumpy contexts goes the other
  // way.
  ContextMapper m(TwoStays());
  Rng rng(5);
  SimulatedClassifier clf = SimulatedClassifier::Diagonal(3, 0.6);
  clf.mode = SimulatedClassifier::Mode::kSampled;
  Vec lik(3);
  for (int i = 0; i < 600; ++i) {
    const double t = 60.0 * i;
    clf.Likelihood(i / 100 % 3, rng, lik);  // place 0: a context holds for 100 minutes
    Fuse(m, 0, t, lik);
    clf.Likelihood(rng.SampleIndex(Vec{1.0 / 3, 1.0 / 3, 1.0 / 3}), rng, lik);  // place 1
    Fuse(m, 1, t, lik);
  }
  Vec w(2);
  m.CandidateWeights(0, w);
  EXPECT_GT(w[0], 0.99);
  m.CandidateWeights(1, w);
  EXPECT_GT(w[1], 0.99);
}

TEST(ModelChoice, TheDataSetsWeightsFollowItsScores) {
  ContextMapper m(TwoStays());
  for (int i = 0; i < 5; ++i) Fuse(m, 0, 60.0 * i, kP1);
  Vec w(2);
  m.CandidateWeights(0, w);
  const Json j = m.ModelChoiceToJson([](CellId c) { return std::to_string(c); }, false);
  // One place: the data set's weights are that place's.
  ExpectNear(j["dataset_weights"].get<Vec>(), w, 1e-12);
  EXPECT_GT(w[0], 0.6);
  EXPECT_FALSE(j["cells"]["0"].contains("states"));
}

TEST(ModelChoice, UnscoredFusionsLeaveTheWeightsAlone) {
  ContextMapper m(TwoStays());
  Fuse(m, 0, 0.0, kP1);
  Fuse(m, 0, 60.0, kL2);
  Vec before(2), after(2);
  m.CandidateWeights(0, before);
  const LikelihoodTerm term{1.0, kP1};
  m.Fuse(0, 120.0, std::span<const LikelihoodTerm>(&term, 1), /*score=*/false);
  m.CandidateWeights(0, after);
  EXPECT_EQ(before, after);
}

TEST(ModelChoice, SelectTakesThePosteriorOfTheBestCandidateSoFar) {
  MappingOptions o = TwoStays();
  o.model_choice.combine = "select";
  // Jumpy first, so that a tie (which goes to the first candidate) would select it.
  std::swap(o.model_choice.candidates[0], o.model_choice.candidates[1]);
  ContextMapper m(o), jumpy(Alone(o, 0)), sticky(Alone(o, 1));
  const Vec e = {0.9, 0.05, 0.05};
  // The first fusion scores both alike: the tie selects jumpy.
  Fuse(jumpy, 0, 0.0, e);
  Fuse(sticky, 0, 0.0, e);
  ExpectNear(Fuse(m, 0, 0.0, e), Normalised(e), 1e-12);
  Vec w(2);
  m.CandidateWeights(0, w);
  EXPECT_EQ(w, (Vec{1.0, 0.0}));
  // A repeat of the same evidence: the sticky candidate predicted it better, so it is selected,
  // and its posterior is the result; the estimate at that time agrees.
  const Vec post_j = Fuse(jumpy, 0, 60.0, e), post_s = Fuse(sticky, 0, 60.0, e);
  const Vec post = Fuse(m, 0, 60.0, e);
  ExpectNear(post, post_s, 1e-12);
  EXPECT_GT(std::abs(post_s[0] - post_j[0]), 1e-3);  // the two candidates do differ here
  m.CandidateWeights(0, w);
  EXPECT_EQ(w, (Vec{0.0, 1.0}));
  Vec est(3);
  ASSERT_TRUE(m.Estimate(0, 60.0, est));
  ExpectNear(est, post, 1e-12);
}

TEST(ModelChoice, TheAverageAndItsEstimateAgreeAndANewPlaceStartsFromEqualWeights) {
  const MappingOptions o = TwoStays();
  ContextMapper m(o);
  for (int i = 0; i < 5; ++i) Fuse(m, 0, 60.0 * i, kP1);  // place 0 favours the sticky one
  Vec w(2);
  m.CandidateWeights(7, w);  // place 7 never seen
  EXPECT_EQ(w, (Vec{0.5, 0.5}));
  const Vec post = Fuse(m, 7, 300.0, kL2);
  Vec est(3);
  ASSERT_TRUE(m.Estimate(7, 300.0, est));
  ExpectNear(est, post, 1e-12);
}

TEST(ModelChoice, APriorAndEvidenceThatBarelyOverlapGiveAFinitePosterior) {
  // K = 2, p = 1, a periodic prior at the floor for the first context, and evidence so sharp
  // that its floor underflows: prior x evidence is subnormal.
  MappingOptions o = WithDay(ThreeLabels());
  o.labels = LabelSet({"a", "b"});
  o.transition.stay_probability = 1.0;
  o.fusion.periodic_weights = {{"day", 3.0}};
  ContextMapper m(o);
  m.Learn(0, 0.0, Vec{0.0, 1.0});
  const Vec only_b = {0.0, 1.0}, only_a = {1.0, 0.0};
  const LikelihoodTerm b{60.0, only_b}, a{60.0, only_a};
  m.Fuse(0, 0.0, std::span<const LikelihoodTerm>(&b, 1));
  const auto post = m.Fuse(0, 60.0, std::span<const LikelihoodTerm>(&a, 1));
  for (double v : post) EXPECT_TRUE(std::isfinite(v));
  EXPECT_NEAR(post[0] + post[1], 1.0, 1e-12);
  EXPECT_TRUE(std::isfinite(m.last_log_evidence()));
}

TEST(ModelChoice, DatasetScopeSharesOneSetOfWeights) {
  MappingOptions o = TwoStays();
  o.model_choice.scope = "dataset";
  ContextMapper m(o);
  Fuse(m, 0, 0.0, kP1);
  Fuse(m, 0, 60.0, kP1);
  Vec w0(2), w9(2);
  m.CandidateWeights(0, w0);
  m.CandidateWeights(9, w9);  // never observed
  EXPECT_EQ(w0, w9);
  EXPECT_GT(w0[0], 0.5);
}

TEST(ModelChoice, CandidatesShareHistoricalMapsWhenTheyLearnTheSame) {
  MappingOptions o = WithDayAndWeek(ThreeLabels());
  o.historical.method = "dirichlet";
  o.model_choice.candidates = DefaultCandidates();
  EXPECT_EQ(ContextMapper(o).historical().size(), 2u);  // one day and one week map for all
  // A day-only candidate uses the same day map.
  CandidateOptions day;
  day.name = "day";
  day.periodicities = std::vector<std::string>{"day"};
  o.model_choice.candidates.push_back(day);
  EXPECT_EQ(ContextMapper(o).historical().size(), 2u);
  // Bayes maps predict a slot with the transition model: one pair per stay probability.
  o.historical.method = "bayes";
  EXPECT_EQ(ContextMapper(o).historical().size(), 6u);
  // Other historical options need maps of their own.
  o.historical.method = "dirichlet";
  CandidateOptions fast;
  fast.name = "fast forgetting";
  fast.forgetting = 0.5;
  o.model_choice.candidates.push_back(fast);
  EXPECT_EQ(ContextMapper(o).historical().size(), 4u);
}

TEST(ModelChoice, StayScaleMultipliesTheMeanStay) {
  MappingOptions o = ThreeLabels();
  o.transition.stay_probability = 0.98;  // a mean stay of 50 steps
  CandidateOptions c;
  c.name = "x10";
  c.stay_scale = 10;
  EXPECT_NEAR(CandidateMappingOptions(o, c).transition.stay_probability, 0.998, 1e-15);
  c.stay_probability = 0.5;  // a given p is scaled too
  EXPECT_NEAR(CandidateMappingOptions(o, c).transition.stay_probability, 0.95, 1e-15);
}

TEST(ModelChoice, BadOptionsAreConfigErrors) {
  MappingOptions o = TwoStays();
  o.model_choice.candidates[1].name = "sticky";
  EXPECT_TRUE(ThrowsWith<ConfigError>([&] { o.Check(); }, {"sticky", "twice"}));
  o = TwoStays();
  o.model_choice.candidates[1].name = "";
  EXPECT_TRUE(ThrowsWith<ConfigError>([&] { o.Check(); }, {"needs a name"}));
  o = TwoStays();
  o.model_choice.candidates[1].periodicities = std::vector<std::string>{"month"};
  EXPECT_TRUE(ThrowsWith<ConfigError>([&] { o.Check(); }, {"jumpy", "month"}));
  o = TwoStays();
  o.model_choice.candidates[1].method = "gmm";
  EXPECT_TRUE(ThrowsWith<ConfigError>([&] { o.Check(); }, {"jumpy", "gmm"}));
  o = TwoStays();
  o.model_choice.candidates[1].stay_scale = 0;
  EXPECT_TRUE(ThrowsWith<ConfigError>([&] { o.Check(); }, {"stay_scale"}));
  o = TwoStays();
  o.model_choice.forgetting = 0;
  EXPECT_TRUE(ThrowsWith<ConfigError>([&] { o.Check(); }, {"model_choice.forgetting"}));
  o = TwoStays();
  o.model_choice.scope = "room";
  EXPECT_TRUE(ThrowsWith<ConfigError>([&] { o.Check(); }, {"model_choice.scope", "room"}));
  o = TwoStays();
  o.model_choice.combine = "vote";
  EXPECT_TRUE(ThrowsWith<ConfigError>([&] { o.Check(); }, {"model_choice.combine", "vote"}));
}

}  // namespace
}  // namespace hsm::mapping
