#pragma once
// Routine anomalies: how well the maps tell an unusual day or hour from a usual one, by planting
// anomalies into a timeline (io/timeline.h) and scoring the surprisal of what is observed.
//
// The observation at minute m is the person's place l (the timeline's location) and, when it is
// labelled, the activity a. Two sets of maps learn, minute by minute, from what they observe
// (after scoring it: prequential): a context map per place (ContextMapper, cells = places,
// labels = the activities or the label mapping's targets) and a presence map (one cell, labels =
// the places: where the person is). The surprisal of minute m is what the maps' periodic priors
// (the routine learnt from the days before, not the last minutes) say of it:
//   s(m) = -ln P_presence(l | t) - ln P_context(a | l, t)   (the second term when a is labelled)
// with each probability mixed with 1e-3 of the uniform one (a context never seen is surprising,
// not infinitely so), and a unit's score is the mean s over its minutes (for a day, the mean
// scored better than its most unusual window's: on aruba 0.55 against 0.48, on two generated
// office timelines 0.83 / 0.93 against 0.81 / 0.92).
//
// The baseline scores the same units by per-slot frequencies: per hour of the week, the share of
// the past minutes at each place and of each place's activities (half a count of prior each),
// learnt minute by minute as the maps are.
//
// Test units: the last `test_days` days, each in windows of `window_h` hours. Three kinds of
// anomaly, each in a replay of its own, planted in a seeded random half of the test days (one
// anomaly a day; a unit is anomalous when its minutes were changed):
//   context  one window's labelled minutes get another activity (one drawn per window, a minute
//            already doing it gets the next one); units: windows
//   absent   one window, the person is away: at the timeline's outside place (a location named
//            "Outside", any case), activity unlabelled; units: windows. Skipped (not scored)
//            when the timeline has no outside place.
//   swap     the whole day is replaced by a training day of another weekday (drawn); units: days
// An anomaly goes only where it changes something: a window with at least a quarter of its
// minutes labelled (context) or elsewhere than outside (absent), drawn among those; a source day
// that differs from the day in at least a tenth of its minutes (swap, up to 20 draws). A test day
// where none qualifies gets no anomaly.
// Per kind: ROC AUC over every test unit (Mann-Whitney, ties counted half), the ROC curve, and
// a threshold chosen on held-out normal days: the days just before the test days (as many, but
// leaving a week to learn from), scored the same way with nothing planted; the threshold is the
// score that flags `false_alarm_rate` of their units, and its TPR and FPR on the test units are
// reported.
#include <string>
#include <vector>

#include "hsm/core/json.h"
#include "hsm/io/timeline.h"
#include "hsm/mapping/mapping_options.h"

namespace hsm::eval {

struct AnomalyEvalOptions {
  mapping::MappingOptions context;   // the context maps (labels: the activities or mapping's)
  mapping::MappingOptions presence;  // the presence map (labels: the places)
  int test_days = 28;                // > 0, leaving >= 7 days before them
  double window_h = 2;               // hours, dividing 24 (0.25 .. 24)
  double false_alarm_rate = 0.05;    // of normal units the threshold flags, in (0, 1)
  uint64_t seed = 1;
  void Check(const io::Timeline& tl) const;  // ConfigError naming the option at fault
  // The calibration days before the test days: min(test_days, days - test_days - 7).
  int CalibrationDays(const io::Timeline& tl) const;
};

struct AnomalyUnit {
  int day = 0;     // 0-based day of the timeline
  int window = 0;  // window within the day (0 for a day unit)
  bool planted = false;
  double score = 0;           // mean surprisal of its minutes (nats)
  double baseline_score = 0;  // the same under per-slot frequencies
  int minutes = 0;            // minutes scored
};

struct RocPoint {
  double fpr = 0, tpr = 0, threshold = 0;
};

struct AnomalyKindResult {
  std::string kind;     // context, absent, swap
  std::string skipped;  // why it was not scored ("" when it was)
  std::vector<AnomalyUnit> units;
  double auc = 0;
  double baseline_auc = 0;            // of the per-slot frequencies' scores
  std::vector<RocPoint> roc;          // from (0, 0) to (1, 1)
  double threshold = 0;               // chosen on the calibration days' units
  long calibration_units = 0;         // how many
  double test_tpr = 0, test_fpr = 0;  // of the threshold on the test units
  Json ToJson() const;
};

// ROC AUC of scores (higher = more anomalous) against labels: the probability that a positive
// outscores a negative, ties counting half; 0.5 without positives or negatives.
double RocAuc(const std::vector<double>& scores, const std::vector<bool>& positive);
// The ROC curve: one point per distinct score (descending thresholds), from (0, 0) to (1, 1).
std::vector<RocPoint> RocCurve(const std::vector<double>& scores,
                               const std::vector<bool>& positive);

// The timeline with `kind`'s anomalies planted (rules above) and which units were changed: per
// test day, -1 when none was planted that day, else the window (0 for swap). Nothing is planted
// for `absent` in a timeline without an outside place or a None activity.
struct PlantedTimeline {
  io::Timeline timeline;
  std::vector<int> planted;  // per test day
};
PlantedTimeline PlantAnomalies(const io::Timeline& tl, const io::LabelMapping* lm,
                               const std::string& kind, const AnomalyEvalOptions& o);

// Runs one kind: plants, replays, scores.
AnomalyKindResult RunAnomalyKind(const io::Timeline& tl, const io::LabelMapping* lm,
                                 const std::string& kind, const AnomalyEvalOptions& o);

// The outside place's index, or -1.
int OutsidePlace(const io::Timeline& tl);

}  // namespace hsm::eval
