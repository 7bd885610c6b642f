#include "hsm/sim/simulate_options.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "hsm/core/error.h"

namespace hsm::sim {
namespace {

double ParseClock(const std::string& s, const std::string& where) {
  int h = 0, m = 0;
  char c = 0;
  std::istringstream in(s);
  if ((in >> h >> c >> m) && c == ':' && in.peek() == EOF && h >= 0 && h < 24 && m >= 0 && m < 60)
    return h * 3600.0 + m * 60.0;
  throw ConfigError(where + "expected \"HH:MM\", got '" + s + "'");
}

}  // namespace

const char* PolicyName(Policy p) {
  switch (p) {
    case Policy::kHsm:
      return "hsm";
    case Policy::kPassive:
      return "passive";
    case Policy::kNoHistory:
      return "no-history";
    case Policy::kOracle:
      return "oracle";
  }
  return "?";
}

std::vector<Policy> ParsePolicies(const std::string& s) {
  if (s == "all") return {Policy::kHsm, Policy::kPassive, Policy::kNoHistory, Policy::kOracle};
  std::vector<Policy> out;
  std::stringstream in(s);
  std::string name;
  while (std::getline(in, name, ',')) {
    bool found = false;
    for (Policy p : {Policy::kHsm, Policy::kPassive, Policy::kNoHistory, Policy::kOracle})
      if (name == PolicyName(p)) {
        HSM_CHECK(std::find(out.begin(), out.end(), p) == out.end(), UsageError, "--policy '", s,
                  "': ", name, " is listed twice");
        out.push_back(p);
        found = true;
      }
    if (!found)
      throw UsageError("--policy '" + s +
                       "': expected all, or a comma-separated list of hsm, passive, no-history, "
                       "oracle");
  }
  if (out.empty() || s.back() == ',') throw UsageError("--policy '" + s + "': an empty name");
  return out;
}

void SimulateOptions::Check() const {
  HSM_CHECK(days >= 1, ConfigError, "simulate.days must be >= 1, got ", days);
  HSM_CHECK(threads >= 1, ConfigError, "simulate.threads must be >= 1, got ", threads);
  HSM_CHECK(!policies.empty(), ConfigError, "simulate.policies is empty");
  HSM_CHECK(horizon >= 1 && horizon <= 32, ConfigError, "simulate.horizon must be in 1..32, got ",
            horizon);
  HSM_CHECK(std::isfinite(forecast_window_s) && forecast_window_s >= 0, ConfigError,
            "simulate.forecast_window_s must be >= 0, got ", forecast_window_s);
  HSM_CHECK(max_candidates >= 1 && max_candidates <= 63, ConfigError,
            "simulate.max_candidates must be in 1..63, got ", max_candidates);
  HSM_CHECK(std::isfinite(entropy_threshold) && entropy_threshold >= 0, ConfigError,
            "simulate.entropy_threshold must be >= 0 (nats), got ", entropy_threshold);
  HSM_CHECK(mode_entropy == "forecast" || mode_entropy == "instant" || mode_entropy == "local",
            ConfigError, "simulate.mode_entropy must be forecast, instant or local, got '",
            mode_entropy, "'");
  HSM_CHECK(std::isfinite(presence_slot_s) && presence_slot_s > 0 && presence_slot_s <= 86400,
            ConfigError, "simulate.presence_slot_s must be in (0, 86400], got ", presence_slot_s);
  HSM_CHECK(std::isfinite(presence_prior_present) && presence_prior_present > 0, ConfigError,
            "simulate.presence_prior_present must be > 0, got ", presence_prior_present);
  HSM_CHECK(std::isfinite(presence_prior_absent) && presence_prior_absent > 0, ConfigError,
            "simulate.presence_prior_absent must be > 0, got ", presence_prior_absent);
  HSM_CHECK(std::isfinite(presence_pooling_ticks) && presence_pooling_ticks > 0, ConfigError,
            "simulate.presence_pooling_ticks must be > 0, got ", presence_pooling_ticks);
  HSM_CHECK(
      std::isfinite(call_evidence_floor) && call_evidence_floor > 0 && call_evidence_floor <= 1,
      ConfigError, "simulate.call_evidence_floor must be in (0, 1], got ", call_evidence_floor);
  HSM_CHECK(std::isfinite(presence_memory_s) && presence_memory_s > 0, ConfigError,
            "simulate.presence_memory_s must be > 0, got ", presence_memory_s);
  HSM_CHECK(std::isfinite(repeat_cooldown_s) && repeat_cooldown_s >= 0, ConfigError,
            "simulate.repeat_cooldown_s must be >= 0, got ", repeat_cooldown_s);
  HSM_CHECK(std::isfinite(dwell_s) && dwell_s > 0, ConfigError,
            "simulate.dwell_s must be > 0, got ", dwell_s);
  HSM_CHECK(std::isfinite(min_utility) && min_utility >= 0, ConfigError,
            "simulate.min_utility must be >= 0, got ", min_utility);
  HSM_CHECK(arrival_looks >= 1 && arrival_looks <= 16, ConfigError,
            "simulate.arrival_looks must be in 1..16, got ", arrival_looks);
  HSM_CHECK(std::isfinite(arrival_wait_s) && arrival_wait_s >= 0, ConfigError,
            "simulate.arrival_wait_s must be >= 0, got ", arrival_wait_s);
  HSM_CHECK(std::isfinite(arrival_defer_s) && arrival_defer_s > 0, ConfigError,
            "simulate.arrival_defer_s must be > 0, got ", arrival_defer_s);
  HSM_CHECK(std::isfinite(arrival_switch_margin) && arrival_switch_margin >= 0, ConfigError,
            "simulate.arrival_switch_margin must be >= 0, got ", arrival_switch_margin);
  for (double t : snapshot_times_s)
    HSM_CHECK(std::isfinite(t) && t >= 0 && t <= 86400, ConfigError, "simulate.snapshot_times: ", t,
              " is not a time of day in seconds");
}

Json SimulateOptions::ToJson() const {
  Json p = Json::array();
  for (Policy x : policies) p.push_back(PolicyName(x));
  return {{"days", days},
          {"seed", seed},
          {"policies", p},
          {"horizon", horizon},
          {"forecast_window_s", forecast_window_s},
          {"max_candidates", max_candidates},
          {"entropy_threshold", entropy_threshold},
          {"mode_entropy", mode_entropy},
          {"presence_slot_s", presence_slot_s},
          {"presence_prior_present", presence_prior_present},
          {"presence_prior_absent", presence_prior_absent},
          {"presence_pooling_ticks", presence_pooling_ticks},
          {"presence_memory_s", presence_memory_s},
          {"presence_history", presence_history},
          {"call_evidence_floor", call_evidence_floor},
          {"repeat_cooldown_s", repeat_cooldown_s},
          {"dwell_s", dwell_s},
          {"min_utility", min_utility},
          {"arrival_check", arrival_check},
          {"arrival_defer_s", arrival_defer_s},
          {"arrival_wait_s", arrival_wait_s},
          {"arrival_looks", arrival_looks},
          {"arrival_switch_margin", arrival_switch_margin},
          {"snapshot_times_s", snapshot_times_s}};
}

void ReadSimulateOptions(const Config& c, SimulateOptions* o) {
  c.Get("days", &o->days);
  c.Get("horizon", &o->horizon);
  c.Get("forecast_window_s", &o->forecast_window_s);
  c.Get("max_candidates", &o->max_candidates);
  c.Get("entropy_threshold", &o->entropy_threshold);
  c.Get("mode_entropy", &o->mode_entropy);
  c.Get("presence_slot_s", &o->presence_slot_s);
  c.Get("presence_prior_present", &o->presence_prior_present);
  c.Get("presence_prior_absent", &o->presence_prior_absent);
  c.Get("presence_pooling_ticks", &o->presence_pooling_ticks);
  c.Get("presence_memory_s", &o->presence_memory_s);
  c.Get("presence_history", &o->presence_history);
  c.Get("call_evidence_floor", &o->call_evidence_floor);
  c.Get("repeat_cooldown_s", &o->repeat_cooldown_s);
  c.Get("dwell_s", &o->dwell_s);
  c.Get("min_utility", &o->min_utility);
  c.Get("arrival_check", &o->arrival_check);
  c.Get("arrival_defer_s", &o->arrival_defer_s);
  c.Get("arrival_wait_s", &o->arrival_wait_s);
  c.Get("arrival_looks", &o->arrival_looks);
  c.Get("arrival_switch_margin", &o->arrival_switch_margin);
  std::vector<std::string> times;
  if (c.Get("snapshot_times", &times)) {
    o->snapshot_times_s.clear();
    for (const auto& s : times)
      o->snapshot_times_s.push_back(ParseClock(s, c.Where("snapshot_times")));
  }
}

}  // namespace hsm::sim
