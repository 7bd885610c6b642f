#include "hsm/eval/presence_eval.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <exception>
#include <mutex>
#include <numbers>
#include <thread>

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

// hsm's presence map for week w: learns every minute before it, then predicts the week (minute
// by minute, every place: k values each).
std::vector<double> HsmWeek(const io::Timeline& tl, const PresenceEvalOptions& o, int w) {
  ObservedMaps maps(o.presence);
  const long long start = w * kWeek;
  for (long long m = 0; m < start; ++m) {
    const double t = m * kSecondsPerMinute;
    maps.Advance(t);
    maps.Observe(0, t, tl.location[m]);
  }
  maps.Advance(start * kSecondsPerMinute);  // commits the last slot visits
  const int k = maps.k();
  std::vector<double> p(static_cast<size_t>(kWeek) * k);
  for (long long m = 0; m < kWeek; ++m)
    maps.Predict(0, (start + m) * kSecondsPerMinute,
                 std::span<double>(p.data() + m * k, static_cast<size_t>(k)));
  return p;
}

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

PresenceEvalResult RunPresenceEval(const io::Timeline& tl, const PresenceEvalOptions& o,
                                   int threads) {
  o.Check(tl);
  const int k = static_cast<int>(tl.location_names.size());
  HSM_CHECK(o.presence.labels.size() == k, ConfigError,
            "the presence map's labels must be the timeline's places");
  const int weeks = static_cast<int>(tl.minutes() / kWeek);
  PresenceEvalResult r;
  r.first_test_week = o.first_test_week;
  r.test_weeks = weeks - o.first_test_week;

  // hsm: one replay per test week, `threads` at once.
  std::vector<std::vector<double>> hsm(weeks);
  {
    std::mutex mu;
    std::exception_ptr error;
    int next = o.first_test_week;
    auto worker = [&] {
      for (;;) {
        int w;
        {
          std::lock_guard<std::mutex> lock(mu);
          if (error || next >= weeks) return;
          w = next++;
        }
        try {
          hsm[w] = HsmWeek(tl, o, w);
        } catch (...) {
          std::lock_guard<std::mutex> lock(mu);
          if (!error) error = std::current_exception();
        }
      }
    };
    std::vector<std::thread> pool;
    for (int i = 0; i < std::clamp(threads, 1, r.test_weeks); ++i) pool.emplace_back(worker);
    for (auto& t : pool) t.join();
    if (error) std::rethrow_exception(error);
  }

  // Per-slot frequencies and FreMEn, in one pass: each week predicted from the weeks before it,
  // then learnt.
  std::vector<double> slot_count(static_cast<size_t>(kSlotsPerWeek) * k, 0.0);
  std::vector<double> slot_total(kSlotsPerWeek, 0.0);
  const int periods = kSlotsPerWeek;  // one week / i, i = 1 .. 168
  std::vector<double> omega(periods);
  for (int i = 0; i < periods; ++i) omega[i] = 2 * std::numbers::pi * (i + 1) / kWeek;
  std::vector<std::complex<double>> a(static_cast<size_t>(k) * periods), b(periods);
  std::vector<double> present(k, 0.0);
  long long seen = 0;

  Scorer s_hsm("hsm", o.bins), s_freq("frequency", o.bins), s_fremen("fremen", o.bins);
  std::vector<double> fremen_p(static_cast<size_t>(kWeek) * k);
  for (int w = 0; w < weeks; ++w) {
    const long long start = w * kWeek;
    if (w >= o.first_test_week) {
      // FreMEn's model of each place from the minutes so far.
      for (int c = 0; c < k; ++c) {
        const double mu = present[c] / static_cast<double>(seen);
        std::vector<std::pair<double, int>> strength(periods);
        std::vector<std::complex<double>> gamma(periods);
        for (int i = 0; i < periods; ++i) {
          gamma[i] =
              (a[static_cast<size_t>(c) * periods + i] - mu * b[i]) / static_cast<double>(seen);
          strength[i] = {std::abs(gamma[i]), i};
        }
        std::partial_sort(strength.begin(), strength.begin() + o.fremen_order, strength.end(),
                          [](const auto& x, const auto& y) { return x.first > y.first; });
        for (long long m = 0; m < kWeek; ++m) {
          double p = mu;
          for (int j = 0; j < o.fremen_order; ++j) {
            const int i = strength[j].second;
            p += 2 * std::abs(gamma[i]) *
                 std::cos(omega[i] * static_cast<double>(start + m) + std::arg(gamma[i]));
          }
          fremen_p[static_cast<size_t>(m) * k + c] = p;
        }
      }
      for (long long m = 0; m < kWeek; ++m) {
        const int at = tl.location[start + m];
        const int slot = static_cast<int>(m / 60);
        for (int c = 0; c < k; ++c) {
          const bool y = at == c;
          s_hsm.Add(hsm[w][static_cast<size_t>(m) * k + c], y);
          s_freq.Add(
              (slot_count[static_cast<size_t>(slot) * k + c] + 0.5) / (slot_total[slot] + 0.5 * k),
              y);
          s_fremen.Add(fremen_p[static_cast<size_t>(m) * k + c], y);
        }
      }
      s_hsm.EndWeek();
      s_freq.EndWeek();
      s_fremen.EndWeek();
      std::vector<double>().swap(hsm[w]);
    }
    for (long long m = start; m < start + kWeek; ++m) {  // learn the week
      const int at = tl.location[m];
      const int slot = static_cast<int>((m - start) / 60);
      slot_count[static_cast<size_t>(slot) * k + at] += 1;
      slot_total[slot] += 1;
      present[at] += 1;
      ++seen;
      for (int i = 0; i < periods; ++i) {
        const std::complex<double> z = std::polar(1.0, -omega[i] * static_cast<double>(m));
        a[static_cast<size_t>(at) * periods + i] += z;
        b[i] += z;
      }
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
