#include "hsm/eval/presence_eval.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>

#include "hsm/core/error.h"
#include "hsm/core/time.h"
#include "hsm/eval/observed_maps.h"

namespace hsm::eval {
namespace {

constexpr long long kWeek = 7LL * io::Timeline::kMinutesPerDay;
constexpr int kSlotsPerWeek = 168;  // hours
constexpr double kClip = 1e-3;      // of p, for the log-loss

// One model's scores, outcome by outcome.
struct Scorer {
  explicit Scorer(const std::string& name, int bins) : reliability(bins) { s.model = name; }
  void Add(double p, bool y) {
    p = std::clamp(p, 0.0, 1.0);
    reliability.Add(p, y);
    const double e = p - (y ? 1.0 : 0.0);
    const double pc = std::clamp(p, kClip, 1 - kClip);
    brier += e * e;
    week += e * e;
    log_loss -= y ? std::log(pc) : std::log(1 - pc);
    ++n;
    ++week_n;
  }
  void EndWeek() {
    s.week_brier.push_back(week_n ? week / week_n : 0.0);
    week = 0;
    week_n = 0;
  }
  PresenceModelScore Result() {
    s.samples = n;
    s.brier = n ? brier / n : 0.0;
    s.log_loss = n ? log_loss / n : 0.0;
    s.reliability = reliability.Result();
    return s;
  }
  PresenceModelScore s;
  learn::BinaryReliability reliability;
  double brier = 0, log_loss = 0, week = 0;
  long long n = 0, week_n = 0;
};

// FreMEn of each place's binary state: the sums of its spectrum over the minutes learnt so far,
// and the week ahead from the mean and the `order` strongest components.
class Fremen {
 public:
  explicit Fremen(int places)
      : places_(places),
        omega_(kSlotsPerWeek),
        a_(static_cast<size_t>(places) * kSlotsPerWeek),
        b_(kSlotsPerWeek),
        present_(places, 0.0) {
    for (int i = 0; i < kSlotsPerWeek; ++i)
      omega_[i] = 2 * std::numbers::pi * (i + 1) / kWeek;  // one week / (i + 1)
  }
  void Learn(long long m, int at) {
    present_[at] += 1;
    ++seen_;
    for (int i = 0; i < kSlotsPerWeek; ++i) {
      const std::complex<double> z = std::polar(1.0, -omega_[i] * static_cast<double>(m));
      a_[static_cast<size_t>(at) * kSlotsPerWeek + i] += z;
      b_[i] += z;
    }
  }
  // p[(m - start) * places + c] for the week's minutes m from `start`.
  void PredictWeek(long long start, int order, std::vector<double>* p) const {
    for (int c = 0; c < places_; ++c) {
      const double mu = present_[c] / static_cast<double>(seen_);
      std::vector<std::pair<double, int>> strength(kSlotsPerWeek);
      std::vector<std::complex<double>> gamma(kSlotsPerWeek);
      for (int i = 0; i < kSlotsPerWeek; ++i) {
        gamma[i] = (a_[static_cast<size_t>(c) * kSlotsPerWeek + i] - mu * b_[i]) /
                   static_cast<double>(seen_);
        strength[i] = {std::abs(gamma[i]), i};
      }
      std::partial_sort(strength.begin(), strength.begin() + order, strength.end(),
                        [](const auto& x, const auto& y) { return x.first > y.first; });
      for (long long m = 0; m < kWeek; ++m) {
        double v = mu;
        for (int j = 0; j < order; ++j) {
          const int i = strength[j].second;
          v += 2 * std::abs(gamma[i]) *
               std::cos(omega_[i] * static_cast<double>(start + m) + std::arg(gamma[i]));
        }
        (*p)[static_cast<size_t>(m) * places_ + c] = v;
      }
    }
  }

 private:
  int places_;
  std::vector<double> omega_;
  std::vector<std::complex<double>> a_, b_;  // [place * periods + i], [i]
  std::vector<double> present_;
  long long seen_ = 0;
};

}  // namespace

void PresenceEvalOptions::Check(const io::Timeline& tl) const {
  const long long weeks = tl.minutes() / kWeek;
  HSM_CHECK(first_test_week >= 1 && first_test_week < weeks, ConfigError,
            "first_test_week must be in 1 .. ", weeks - 1, " (the timeline has ", weeks,
            " whole weeks), got ", first_test_week);
  HSM_CHECK(fremen_order >= 1 && fremen_order <= kSlotsPerWeek, ConfigError,
            "fremen_order must be in 1 .. ", kSlotsPerWeek, ", got ", fremen_order);
  HSM_CHECK(bins >= 1, ConfigError, "bins must be >= 1, got ", bins);
}

PresenceEvalResult RunPresenceEval(const io::Timeline& tl, const PresenceEvalOptions& o) {
  o.Check(tl);
  const int k = static_cast<int>(tl.location_names.size());
  HSM_CHECK(o.presence.labels.size() == k, ConfigError,
            "the presence map's labels must be the timeline's places");
  const int weeks = static_cast<int>(tl.minutes() / kWeek);
  PresenceEvalResult r;
  r.first_test_week = o.first_test_week;
  r.test_weeks = weeks - o.first_test_week;

  // One pass: each test week predicted whole by every model from the weeks before it, then
  // learnt.
  ObservedMaps maps(o.presence);
  SlotFrequencies frequency(1, k);
  Fremen fremen(k);
  Scorer s_hsm("hsm", o.bins), s_freq("frequency", o.bins), s_fremen("fremen", o.bins);
  std::vector<double> hsm_p(static_cast<size_t>(kWeek) * k), fremen_p(hsm_p.size());
  for (int w = 0; w < weeks; ++w) {
    const long long start = w * kWeek;
    if (w >= o.first_test_week) {
      maps.Advance(start * kSecondsPerMinute);  // commits the last slot visits
      for (long long m = 0; m < kWeek; ++m)
        maps.Predict(0, (start + m) * kSecondsPerMinute,
                     std::span<double>(hsm_p.data() + m * k, static_cast<size_t>(k)));
      fremen.PredictWeek(start, o.fremen_order, &fremen_p);
      for (long long m = 0; m < kWeek; ++m) {
        const int at = tl.location[start + m];
        const double t = (start + m) * kSecondsPerMinute;
        for (int c = 0; c < k; ++c) {
          const bool y = at == c;
          s_hsm.Add(hsm_p[static_cast<size_t>(m) * k + c], y);
          s_freq.Add(frequency.Probability(0, t, c), y);
          s_fremen.Add(fremen_p[static_cast<size_t>(m) * k + c], y);
        }
      }
      s_hsm.EndWeek();
      s_freq.EndWeek();
      s_fremen.EndWeek();
    }
    for (long long m = start; m < start + kWeek; ++m) {  // learn the week
      const double t = m * kSecondsPerMinute;
      const int at = tl.location[m];
      maps.Advance(t);
      maps.Observe(0, t, at);
      frequency.Observe(0, t, at);
      fremen.Learn(m, at);
    }
  }
  r.models = {s_hsm.Result(), s_freq.Result(), s_fremen.Result()};
  return r;
}

Json PresenceModelScore::ToJson() const {
  return {{"model", model},
          {"samples", samples},
          {"brier", brier},
          {"log_loss", log_loss},
          {"ece", reliability.ece},
          {"week_brier", week_brier},
          {"reliability", reliability.ToJson()}};
}

Json PresenceEvalResult::ToJson() const {
  Json m = Json::array();
  for (const auto& s : models) m.push_back(s.ToJson());
  return {{"first_test_week", first_test_week}, {"test_weeks", test_weeks}, {"models", m}};
}

}  // namespace hsm::eval
