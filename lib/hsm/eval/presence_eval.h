#pragma once
// Presence: P(the person is at place r | t), predicted a week ahead, on an activity timeline's
// locations (io/timeline.h). For every test week w (the weeks from `first_test_week` on, whole
// weeks only), each model learns from every minute before w and then predicts every minute of w
// without learning from it; each (minute, place) is one binary outcome, y = 1 when the person is
// there. Scores: the Brier score mean (p - y)^2 and the log-loss -mean(y ln p + (1 - y) ln(1 - p))
// (p clipped to [1e-3, 1 - 1e-3] for it, the same for every model), and the binary reliability
// table (learn/calibration.h) with its ECE.
//
// Models:
//   hsm        hsm's maps on the binary-per-place question as one multinomial: a presence map,
//              one cell whose labels are the places (ObservedMaps: the mapping config's periodic
//              maps and model choice), p = its periodic prior's share of place r
//   frequency  per-slot frequencies: per hour of the week (168 slots) the share of the slot's
//              past minutes at place r, with half a count of prior per place (Jeffreys)
//   fremen     FreMEn (Krajnik et al. 2017) of order `fremen_order` per place: the mean of the
//              binary state plus the `order` strongest components of its spectrum among the
//              periods one week / i (i = 1 .. 168: a week down to an hour), clipped to [0, 1]
#include <string>
#include <vector>

#include "hsm/core/json.h"
#include "hsm/io/timeline.h"
#include "hsm/learn/calibration.h"
#include "hsm/mapping/mapping_options.h"

namespace hsm::eval {

struct PresenceEvalOptions {
  mapping::MappingOptions presence;          // labels: the timeline's places
  int first_test_week = 2;                   // >= 1: weeks of history before the first test week
  int fremen_order = 2;                      // >= 1
  int bins = 10;                             // of the reliability tables
  void Check(const io::Timeline& tl) const;  // ConfigError naming the option
};

struct PresenceModelScore {
  std::string model;
  long long samples = 0;  // (minute, place) outcomes
  double brier = 0, log_loss = 0;
  learn::Reliability reliability;
  std::vector<double> week_brier;  // per test week
  Json ToJson() const;
};

struct PresenceEvalResult {
  int test_weeks = 0, first_test_week = 0;
  std::vector<PresenceModelScore> models;  // hsm, frequency, fremen
  Json ToJson() const;
};

// One replay of the timeline: each test week is predicted by every model at its start.
PresenceEvalResult RunPresenceEval(const io::Timeline& tl, const PresenceEvalOptions& o);

}  // namespace hsm::eval
