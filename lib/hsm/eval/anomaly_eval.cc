#include "hsm/eval/anomaly_eval.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>
#include <numeric>

#include "hsm/core/distribution.h"
#include "hsm/core/error.h"
#include "hsm/core/time.h"
#include "hsm/eval/observed_maps.h"

namespace hsm::eval {
namespace {

constexpr int kDay = io::Timeline::kMinutesPerDay;

// The least share of a unit's minutes an anomaly must change to be planted there.
constexpr double kMinChangedShareWindow = 0.25, kMinChangedShareDay = 0.1;

const char* const kKinds[] = {"context", "absent", "swap"};

int KindIndex(const std::string& kind) {
  for (int i = 0; i < 3; ++i)
    if (kind == kKinds[i]) return i;
  throw ConfigError("unknown anomaly kind '" + kind + "' (context, absent or swap)");
}

// The activity of minute m as a label of the context maps, or -1 (unlabelled or excluded).
int Label(const io::Timeline& tl, const io::LabelMapping* lm, long long m) {
  const int a = tl.activity[m];
  if (tl.none_activity && a == *tl.none_activity) return -1;
  return lm ? lm->index[a] : a;
}

int Draw(Rng& rng, int n) { return static_cast<int>(rng.Next() % static_cast<uint64_t>(n)); }

// The threshold that flags `false_alarm_rate` of the normal units among `units` (the
// (1 - rate) quantile of their scores: flagged when score > threshold); +inf without normal units.
double NormalQuantile(const std::vector<const AnomalyUnit*>& units, double false_alarm_rate) {
  std::vector<double> s;
  for (const AnomalyUnit* u : units)
    if (!u->planted) s.push_back(u->score);
  if (s.empty()) return std::numeric_limits<double>::infinity();
  std::sort(s.begin(), s.end());
  const double at = (1 - false_alarm_rate) * (s.size() - 1);
  const size_t lo = static_cast<size_t>(std::floor(at));
  const size_t hi = std::min(lo + 1, s.size() - 1);
  return s[lo] + (at - lo) * (s[hi] - s[lo]);
}

void Rates(const std::vector<const AnomalyUnit*>& units, double threshold, double* tpr,
           double* fpr) {
  long tp = 0, fp = 0, pos = 0, neg = 0;
  for (const AnomalyUnit* u : units) {
    const bool flagged = u->score > threshold;
    if (u->planted) {
      ++pos;
      tp += flagged;
    } else {
      ++neg;
      fp += flagged;
    }
  }
  *tpr = pos ? static_cast<double>(tp) / pos : 0.0;
  *fpr = neg ? static_cast<double>(fp) / neg : 0.0;
}

}  // namespace

int AnomalyEvalOptions::CalibrationDays(const io::Timeline& tl) const {
  return std::clamp(tl.days() - test_days - 7, 0, test_days);
}

void AnomalyEvalOptions::Check(const io::Timeline& tl) const {
  HSM_CHECK(test_days > 0 && test_days + 7 <= tl.days(), ConfigError, "test_days must be in 1 .. ",
            tl.days() - 7, " (the timeline's ", tl.days(), " days less a week to learn from), got ",
            test_days);
  const double per_day = 24 / window_h;
  HSM_CHECK(std::isfinite(window_h) && window_h >= 0.25 && window_h <= 24 &&
                std::abs(per_day - std::round(per_day)) < 1e-9 &&
                std::abs(window_h * 60 - std::round(window_h * 60)) < 1e-9,
            ConfigError, "window_h must divide 24 hours into whole minutes (0.25 .. 24), got ",
            window_h);
  HSM_CHECK(false_alarm_rate > 0 && false_alarm_rate < 1, ConfigError,
            "false_alarm_rate must be in (0, 1), got ", false_alarm_rate);
}

int OutsidePlace(const io::Timeline& tl) {
  for (size_t i = 0; i < tl.location_names.size(); ++i) {
    std::string n = tl.location_names[i];
    for (char& c : n) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (n == "outside") return static_cast<int>(i);
  }
  return -1;
}

double RocAuc(const std::vector<double>& scores, const std::vector<bool>& positive) {
  // Mann-Whitney U from the ranks (ties get their mean rank).
  const size_t n = scores.size();
  std::vector<size_t> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return scores[a] < scores[b]; });
  double rank_sum = 0;
  long pos = 0;
  for (size_t i = 0; i < n;) {
    size_t j = i;
    while (j < n && scores[order[j]] == scores[order[i]]) ++j;
    const double rank = 0.5 * (i + 1 + j);  // mean of ranks i+1 .. j
    for (size_t k = i; k < j; ++k)
      if (positive[order[k]]) {
        rank_sum += rank;
        ++pos;
      }
    i = j;
  }
  const long neg = static_cast<long>(n) - pos;
  if (pos == 0 || neg == 0) return 0.5;
  return (rank_sum - 0.5 * pos * (pos + 1.0)) / (static_cast<double>(pos) * neg);
}

std::vector<RocPoint> RocCurve(const std::vector<double>& scores,
                               const std::vector<bool>& positive) {
  const size_t n = scores.size();
  std::vector<size_t> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return scores[a] > scores[b]; });
  const long pos = std::count(positive.begin(), positive.end(), true);
  const long neg = static_cast<long>(n) - pos;
  std::vector<RocPoint> roc{{0, 0, std::numeric_limits<double>::infinity()}};
  long tp = 0, fp = 0;
  for (size_t i = 0; i < n;) {
    size_t j = i;
    for (; j < n && scores[order[j]] == scores[order[i]]; ++j) (positive[order[j]] ? tp : fp)++;
    roc.push_back({neg ? static_cast<double>(fp) / neg : 0.0,
                   pos ? static_cast<double>(tp) / pos : 0.0, scores[order[i]]});
    i = j;
  }
  if (roc.back().fpr < 1 || roc.back().tpr < 1)
    roc.push_back({1, 1, -std::numeric_limits<double>::infinity()});
  return roc;
}

PlantedTimeline PlantAnomalies(const io::Timeline& tl, const io::LabelMapping* lm,
                               const std::string& kind, const AnomalyEvalOptions& o) {
  o.Check(tl);
  const int which = KindIndex(kind);
  PlantedTimeline out{tl, std::vector<int>(o.test_days, -1)};
  io::Timeline& x = out.timeline;
  const int first = tl.days() - o.test_days;
  const int per_day = static_cast<int>(std::lround(24 / o.window_h));
  const int win = static_cast<int>(std::lround(o.window_h * 60));
  Rng rng(o.seed * 7919 + static_cast<uint64_t>(which));
  // A random half of the test days.
  std::vector<int> days(o.test_days);
  std::iota(days.begin(), days.end(), 0);
  for (int i = o.test_days - 1; i > 0; --i) std::swap(days[i], days[Draw(rng, i + 1)]);
  days.resize((o.test_days + 1) / 2);
  std::sort(days.begin(), days.end());
  // The activities a context anomaly can put in: labelled and kept by the mapping.
  std::vector<int> labelled;
  for (int a = 0; a < static_cast<int>(tl.activity_names.size()); ++a)
    if (!(tl.none_activity && a == *tl.none_activity) && (!lm || lm->index[a] >= 0))
      labelled.push_back(a);
  const int outside = OutsidePlace(tl);
  if (which == 1 && (outside < 0 || !tl.none_activity)) return out;  // nowhere to be away
  const long long n = tl.minutes();
  for (int td : days) {
    const long long d0 = static_cast<long long>(first + td) * kDay;
    if (d0 + kDay > n) continue;  // a partial last day holds no anomaly
    if (which == 2) {             // swap: a training day of another weekday, which differs enough
      std::vector<int> sources;
      for (int s = 0; s < first; ++s)
        if (s % 7 != (first + td) % 7) sources.push_back(s);
      for (int tries = 0; tries < 20 && !sources.empty(); ++tries) {
        const long long s0 = static_cast<long long>(sources[Draw(rng, sources.size())]) * kDay;
        long long differ = 0;
        for (long long i = 0; i < kDay; ++i)
          differ += tl.location[s0 + i] != tl.location[d0 + i] ||
                    Label(tl, lm, s0 + i) != Label(tl, lm, d0 + i);
        if (differ < kMinChangedShareDay * kDay) continue;
        std::copy_n(tl.activity.begin() + s0, kDay, x.activity.begin() + d0);
        std::copy_n(tl.location.begin() + s0, kDay, x.location.begin() + d0);
        out.planted[td] = 0;
        break;
      }
      continue;
    }
    // A window where the anomaly changes enough minutes: present elsewhere than outside (absent),
    // labelled (context).
    std::vector<int> windows;
    for (int w = 0; w < per_day; ++w) {
      long long eligible = 0;
      for (long long m = d0 + static_cast<long long>(w) * win; m < d0 + (w + 1LL) * win; ++m)
        eligible += which == 1 ? tl.location[m] != outside : Label(tl, lm, m) >= 0;
      if (eligible >= kMinChangedShareWindow * win) windows.push_back(w);
    }
    if (windows.empty()) continue;
    const int w = windows[Draw(rng, windows.size())];
    const long long w0 = d0 + static_cast<long long>(w) * win;
    if (which == 1) {  // absent
      for (long long m = w0; m < w0 + win; ++m) {
        x.location[m] = outside;
        x.activity[m] = *tl.none_activity;
      }
      out.planted[td] = w;
      continue;
    }
    // context: one other activity for the window's labelled minutes.
    if (labelled.size() < 2) continue;
    const int r = Draw(rng, labelled.size());
    for (long long m = w0; m < w0 + win; ++m) {
      const int now = Label(tl, lm, m);
      if (now < 0) continue;
      for (size_t step = 0; step < labelled.size(); ++step) {
        const int a = labelled[(r + step) % labelled.size()];
        if ((lm ? lm->index[a] : a) != now) {
          x.activity[m] = a;
          break;
        }
      }
    }
    out.planted[td] = w;
  }
  return out;
}

AnomalyKindResult RunAnomalyKind(const io::Timeline& tl, const io::LabelMapping* lm,
                                 const std::string& kind, const AnomalyEvalOptions& o) {
  o.Check(tl);
  AnomalyKindResult r;
  r.kind = kind;
  const int which = KindIndex(kind);
  if (which == 1 && (OutsidePlace(tl) < 0 || !tl.none_activity)) {
    r.skipped = OutsidePlace(tl) < 0 ? "the timeline has no place named Outside"
                                     : "the timeline has no None activity";
    return r;
  }
  HSM_CHECK(o.presence.labels.size() == static_cast<int>(tl.location_names.size()), ConfigError,
            "the presence map's labels must be the timeline's places");
  HSM_CHECK(
      o.context.labels.size() == (lm ? lm->to.size() : static_cast<int>(tl.activity_names.size())),
      ConfigError,
      "the context maps' labels must be the timeline's activities (or the "
      "label mapping's targets)");
  const PlantedTimeline planted = PlantAnomalies(tl, lm, kind, o);
  const io::Timeline& x = planted.timeline;
  const int first = tl.days() - o.test_days;
  const int calib = o.CalibrationDays(tl);
  const int scored_days = calib + o.test_days;  // from day first - calib
  const int start = first - calib;
  const int per_day = which == 2 ? 1 : static_cast<int>(std::lround(24 / o.window_h));
  std::vector<AnomalyUnit> units(static_cast<size_t>(scored_days) * per_day);
  for (int sd = 0; sd < scored_days; ++sd)
    for (int w = 0; w < per_day; ++w) {
      AnomalyUnit& u = units[static_cast<size_t>(sd) * per_day + w];
      u.day = start + sd;
      u.window = w;
      u.planted = sd >= calib && planted.planted[sd - calib] == w;
    }
  ObservedMaps presence(o.presence), context(o.context);
  // The baseline: per-slot frequencies of the places and of each place's activities.
  SlotFrequencies base_presence(1, o.presence.labels.size()),
      base_context(o.presence.labels.size(), o.context.labels.size());
  // Per scored day and window of window_h: the surprisal's sum and minutes.
  const int windows = static_cast<int>(std::lround(24 / o.window_h));
  const long long window_min = std::lround(o.window_h * 60);
  std::vector<double> sum(static_cast<size_t>(scored_days) * windows, 0.0);
  std::vector<double> base_sum(sum.size(), 0.0);
  std::vector<int> count(sum.size(), 0);
  const long long n = x.minutes();
  for (long long m = 0; m < n; ++m) {
    const double t = m * kSecondsPerMinute;
    const int place = x.location[m];
    const int label = Label(x, lm, m);
    presence.Advance(t);
    context.Advance(t);
    const long long day = m / kDay;
    if (day >= start) {
      const size_t i =
          static_cast<size_t>(day - start) * windows + static_cast<size_t>((m % kDay) / window_min);
      double s = presence.Surprisal(0, t, place);
      if (label >= 0) s += context.Surprisal(place, t, label);
      sum[i] += s;
      base_sum[i] += base_presence.Surprisal(0, t, place);
      if (label >= 0) base_sum[i] += base_context.Surprisal(place, t, label);
      ++count[i];
    }
    presence.Observe(0, t, place);
    if (label >= 0) context.Observe(place, t, label);
    base_presence.Observe(0, t, place);
    if (label >= 0) base_context.Observe(place, t, label);
  }
  // A unit's score: the mean surprisal of its minutes.
  const int per_unit = windows / per_day;
  std::vector<const AnomalyUnit*> calibration;
  std::vector<AnomalyUnit> calibration_units;
  for (AnomalyUnit& u : units) {
    const size_t sd = static_cast<size_t>(u.day - start);
    double total = 0, base_total = 0;
    for (int w = u.window * per_unit; w < (u.window + 1) * per_unit; ++w) {
      total += sum[sd * windows + w];
      base_total += base_sum[sd * windows + w];
      u.minutes += count[sd * windows + w];
    }
    if (u.minutes == 0) continue;
    u.score = total / u.minutes;
    u.baseline_score = base_total / u.minutes;
    (u.day < first ? calibration_units : r.units).push_back(u);
  }
  for (const AnomalyUnit& u : calibration_units) calibration.push_back(&u);
  r.calibration_units = static_cast<long>(calibration_units.size());
  std::vector<double> s;
  std::vector<bool> y;
  std::vector<const AnomalyUnit*> test;
  for (const AnomalyUnit& u : r.units) {
    s.push_back(u.score);
    y.push_back(u.planted);
    test.push_back(&u);
  }
  r.auc = RocAuc(s, y);
  r.roc = RocCurve(s, y);
  std::vector<double> base;
  for (const AnomalyUnit& u : r.units) base.push_back(u.baseline_score);
  r.baseline_auc = RocAuc(base, y);
  r.threshold = NormalQuantile(calibration, o.false_alarm_rate);
  Rates(test, r.threshold, &r.test_tpr, &r.test_fpr);
  return r;
}

Json AnomalyKindResult::ToJson() const {
  Json j = {{"kind", kind}};
  if (!skipped.empty()) {
    j["skipped"] = skipped;
    return j;
  }
  long planted = 0;
  for (const AnomalyUnit& u : units) planted += u.planted;
  j["units"] = units.size();
  j["planted"] = planted;
  j["auc"] = auc;
  j["baseline_auc"] = baseline_auc;
  j["threshold"] = std::isfinite(threshold) ? Json(threshold) : Json(nullptr);
  j["calibration_units"] = calibration_units;
  j["tpr"] = test_tpr;
  j["fpr"] = test_fpr;
  Json roc = Json::array();
  for (const RocPoint& p : this->roc) roc.push_back({p.fpr, p.tpr});
  j["roc"] = roc;
  return j;
}

}  // namespace hsm::eval
