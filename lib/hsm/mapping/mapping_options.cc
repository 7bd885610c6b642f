#include "hsm/mapping/mapping_options.h"

#include <cmath>
#include <type_traits>

#include "hsm/core/error.h"
#include "hsm/core/file.h"

namespace hsm::mapping {

double FusionOptions::SourceWeight(const std::string& source) const {
  auto it = source_weights.find(source);
  return it == source_weights.end() ? default_source_weight : it->second;
}

double FusionOptions::PeriodicWeight(const std::string& name) const {
  auto it = periodic_weights.find(name);
  return it == periodic_weights.end() ? 1.0 : it->second;
}

void MappingOptions::Check() const {
  const int k = labels.size();
  HSM_CHECK(k >= 1, ConfigError, "mapping.labels: need at least one label");
  transition.Check();
  historical.Check(k);
  HSM_CHECK(historical_update_from == "posterior" || historical_update_from == "evidence",
            ConfigError, "historical.update_from must be posterior or evidence, got '",
            historical_update_from, "'");
  for (const auto& p : periodicities) p.Check();
  for (size_t i = 0; i < periodicities.size(); ++i)
    for (size_t j = i + 1; j < periodicities.size(); ++j)
      HSM_CHECK(periodicities[i].name != periodicities[j].name, ConfigError,
                "periodicities: name '", periodicities[i].name, "' appears twice");
  HSM_CHECK(fusion.step_s > 0 && std::isfinite(fusion.step_s), ConfigError,
            "fusion.step_s must be > 0, got ", fusion.step_s);
  HSM_CHECK(fusion.periodic_mode == "product" || fusion.periodic_mode == "transition", ConfigError,
            "fusion.periodic_mode must be product or transition, got '", fusion.periodic_mode, "'");
  HSM_CHECK(fusion.temporal_weight >= 0, ConfigError, "fusion.temporal_weight must be >= 0");
  HSM_CHECK(fusion.likelihood_floor > 0 && fusion.likelihood_floor < 1, ConfigError,
            "fusion.likelihood_floor must be in (0, 1)");
  for (const auto& [name, w] : fusion.periodic_weights) {
    bool found = false;
    for (const auto& p : periodicities) found |= p.name == name;
    HSM_CHECK(found, ConfigError, "fusion.periodic_weights: no periodicity named '", name, "'");
    HSM_CHECK(w >= 0, ConfigError, "fusion.periodic_weights.", name, " must be >= 0");
  }
  for (const auto& [name, w] : fusion.source_weights)
    HSM_CHECK(w >= 0, ConfigError, "fusion.source_weights.", name, " must be >= 0");
  HSM_CHECK(observation.nearby_radius_m > 0, ConfigError,
            "observation.nearby_radius_m must be > 0");
  if (observation.empty_cell) {
    HSM_CHECK(static_cast<int>(observation.empty_cell->size()) == k, ConfigError,
              "observation.empty_cell has ", observation.empty_cell->size(),
              " values for a label set of ", k);
    CheckDistribution(*observation.empty_cell, 1e-6, "observation.empty_cell: ");
  }
  HSM_CHECK(logistic.sources().empty() || logistic.k() == k, ConfigError, "the logistic model has ",
            logistic.k(), " contexts for a label set of ", k);
  const ModelChoiceOptions& mc = model_choice;
  HSM_CHECK(mc.forgetting > 0 && mc.forgetting <= 1, ConfigError,
            "model_choice.forgetting must be in (0, 1], got ", mc.forgetting);
  HSM_CHECK(mc.scope == "place" || mc.scope == "dataset", ConfigError,
            "model_choice.scope must be place or dataset, got '", mc.scope, "'");
  HSM_CHECK(mc.combine == "average" || mc.combine == "select", ConfigError,
            "model_choice.combine must be average or select, got '", mc.combine, "'");
  for (size_t i = 0; i < mc.candidates.size(); ++i) {
    const CandidateOptions& c = mc.candidates[i];
    HSM_CHECK(!c.name.empty(), ConfigError, "model_choice.candidates[", i, "]: needs a name");
    for (size_t j = 0; j < i; ++j)
      HSM_CHECK(mc.candidates[j].name != c.name, ConfigError, "model_choice.candidates: name '",
                c.name, "' appears twice");
    try {
      CandidateMappingOptions(*this, c).Check();
    } catch (const ConfigError& e) {
      throw ConfigError(internal::Concat("model_choice.candidates.", c.name, ": ", e.what()));
    }
  }
}

std::vector<CandidateOptions> DefaultCandidates() {
  std::vector<CandidateOptions> c;
  for (const char* kind : {"slots", "spectral"}) {
    for (double scale : {1.0, 10.0, 100.0}) {
      CandidateOptions o;
      o.name = internal::Concat(kind == std::string("slots") ? "stay" : "spectral", " x",
                                static_cast<int>(scale));
      o.periodicity_kind = kind;
      if (scale != 1) o.stay_scale = scale;
      c.push_back(std::move(o));
    }
  }
  return c;
}

std::vector<CandidateOptions> UsableCandidates(const MappingOptions& o) {
  const bool spectral = std::any_of(o.periodicities.begin(), o.periodicities.end(),
                                    [](const PeriodicityOptions& p) { return p.spectral(); });
  std::vector<CandidateOptions> c;
  for (const auto& cand : o.model_choice.candidates)
    if (spectral || cand.periodicity_kind != "spectral") c.push_back(cand);
  return c;
}

std::vector<PeriodicityOptions> DefaultPeriodicities() {
  std::vector<PeriodicityOptions> p = ThesisPeriodicities();
  p.push_back(SpectralPeriodicity());
  return p;
}

MappingOptions CandidateMappingOptions(const MappingOptions& base, const CandidateOptions& c) {
  MappingOptions o = base;
  o.model_choice = ModelChoiceOptions();
  o.model_choice.candidates.clear();
  HSM_CHECK(!(c.periodicities && c.periodicity_kind), ConfigError,
            "set periodicities or periodicity_kind, not both");
  if (c.periodicity_kind) {
    HSM_CHECK(*c.periodicity_kind == "slots" || *c.periodicity_kind == "spectral", ConfigError,
              "periodicity_kind must be slots or spectral, got '", *c.periodicity_kind, "'");
    std::erase_if(o.periodicities, [&](const PeriodicityOptions& p) {
      return p.spectral() != (*c.periodicity_kind == "spectral");
    });
  }
  if (c.periodicities) {
    o.periodicities.clear();
    for (const auto& name : *c.periodicities) {
      bool found = false;
      for (const auto& p : base.periodicities)
        if (p.name == name) {
          o.periodicities.push_back(p);
          found = true;
        }
      HSM_CHECK(found, ConfigError, "periodicities: no periodicity named '", name, "'");
    }
  }
  // Weights of periodicities the candidate does not use would name unknown periodicities.
  if (c.periodicities || c.periodicity_kind)
    std::erase_if(o.fusion.periodic_weights, [&](const auto& kv) {
      for (const auto& p : o.periodicities)
        if (p.name == kv.first) return false;
      return true;
    });
  if (c.method) o.historical.method = *c.method;
  if (c.learning_rate) o.historical.learning_rate = *c.learning_rate;
  if (c.forgetting) o.historical.forgetting = *c.forgetting;
  if (c.prior_count) o.historical.prior_count = *c.prior_count;
  if (c.periodic_mode) o.fusion.periodic_mode = *c.periodic_mode;
  if (c.temporal_weight) o.fusion.temporal_weight = *c.temporal_weight;
  if (c.stay_probability) o.transition.stay_probability = *c.stay_probability;
  if (c.stay_scale) {
    HSM_CHECK(*c.stay_scale > 0 && std::isfinite(*c.stay_scale), ConfigError,
              "transition.stay_scale must be > 0, got ", *c.stay_scale);
    o.transition.stay_probability = 1 - (1 - o.transition.stay_probability) / *c.stay_scale;
  }
  return o;
}

namespace {

Distribution ReadLabelDistribution(const Config& c, const LabelSet& labels) {
  Distribution d(labels.size(), 0.0);
  for (const auto& kv : c.node()) {
    const std::string name = kv.first.as<std::string>();
    auto i = labels.Find(name);
    HSM_CHECK(i.has_value(), ConfigError, c.Where(name), "not a label of the label set");
    double v = 0;
    c.Get(name, &v);
    HSM_CHECK(v >= 0 && std::isfinite(v), ConfigError, c.Where(name), "must be >= 0");
    d[*i] = v;
  }
  double sum = 0;
  for (double v : d) sum += v;
  HSM_CHECK(sum > 0, ConfigError, c.Where(""), "needs a positive weight");
  // Normalise only when needed: re-normalising a normalised vector can change its last bit,
  // and a map file's options must read back exactly (resume, merge).
  if (std::abs(sum - 1.0) > 1e-12) Normalize(d);
  return d;
}

}  // namespace

PeriodicityOptions SpectralPeriodicity() {
  PeriodicityOptions p;
  p.name = "rhythms";
  p.kind = "spectral";
  p.period_s = 4 * kSecondsPerWeek;
  p.slot_s = 900.0;
  return p;  // shortest_s 6 h, max_components 4, order_window_s a week: the struct's defaults
}

std::vector<PeriodicityOptions> ThesisPeriodicities() {
  return {{"day", kSecondsPerDay, 900.0, 0.0}, {"week", kSecondsPerWeek, 900.0, 0.0}};
}

MappingOptions SingleModelOptions() {
  MappingOptions o;
  o.model_choice.candidates.clear();
  o.periodicities = ThesisPeriodicities();
  return o;
}

MappingOptions ReadMappingOptions(const Config& c, const std::string& base_dir,
                                  const LabelSet* data_labels, const MappingOptions* defaults) {
  MappingOptions o = defaults ? *defaults : MappingOptions();
  std::vector<std::string> labels;
  if (c.Get("labels", &labels)) o.labels = LabelSet(labels);
  if (data_labels) {
    HSM_CHECK(labels.empty() || o.labels == *data_labels, ConfigError, c.Where("labels"),
              "differ from the data's labels, which this command uses");
    o.labels = *data_labels;
  }
  const int k = o.labels.size();

  Config t = c.Child("transition");
  t.Get("stay_probability", &o.transition.stay_probability);
  t.Get("boost", &o.transition.boost);
  std::vector<std::vector<std::string>> edges;
  if (t.Get("boost_edges", &edges)) {
    o.transition.boost_edges.clear();
    o.transition.edges_from_config = true;
    for (const auto& e : edges) {
      HSM_CHECK(e.size() == 2, ConfigError, t.Where("boost_edges"), "each edge is [from, to]");
      o.transition.boost_edges.emplace_back(e[0], e[1]);
    }
  }

  if (c.Has("periodicities")) {
    o.periodicities.clear();
    for (const Config& p : c.List("periodicities")) {
      std::string kind = "slots";
      p.Get("kind", &kind);
      // A spectral entry's unset keys are the default spectral map's (name "rhythms").
      PeriodicityOptions po = kind == "spectral" ? SpectralPeriodicity() : PeriodicityOptions{};
      po.kind = kind;
      p.Get("name", &po.name);
      p.Get("period_s", &po.period_s);
      p.Get("slot_s", &po.slot_s);
      p.Get("offset_s", &po.offset_s);
      if (po.spectral()) {  // the spectral keys mean nothing to a slot map
        p.Get("shortest_s", &po.shortest_s);
        p.Get("max_components", &po.max_components);
        p.Get("order_window_s", &po.order_window_s);
      }
      o.periodicities.push_back(po);
    }
  }

  Config h = c.Child("historical");
  h.Get("method", &o.historical.method);
  h.Get("learning_rate", &o.historical.learning_rate);
  h.Get("floor", &o.historical.floor);
  h.Get("forgetting", &o.historical.forgetting);
  h.Get("prior_count", &o.historical.prior_count);
  h.Get("commit", &o.historical.commit);
  h.Get("update_from", &o.historical_update_from);

  Config f = c.Child("fusion");
  f.Get("temporal_weight", &o.fusion.temporal_weight);
  f.Get("default_source_weight", &o.fusion.default_source_weight);
  f.Get("source_weights", &o.fusion.source_weights);
  f.Get("periodic_weights", &o.fusion.periodic_weights);
  f.Get("periodic_mode", &o.fusion.periodic_mode);
  f.Get("step_s", &o.fusion.step_s);
  f.Get("likelihood_floor", &o.fusion.likelihood_floor);

  Config ob = c.Child("observation");
  ob.Get("nearby_radius_m", &o.observation.nearby_radius_m);
  if (ob.Has("empty_cell"))
    o.observation.empty_cell = ReadLabelDistribution(ob.Child("empty_cell"), o.labels);

  o.logistic = perception::LogisticModel(k);
  if (c.Has("logistic")) o.logistic = perception::LogisticModel::FromConfig(c.Child("logistic"), k);
  // One model file or a list of them (e.g. a fitted H model and the Table 2-1 object prior);
  // a source in several files takes the last one's parameters.
  if (c.Has("logistic_model")) {
    std::string one;
    if (c.node()["logistic_model"].IsSequence())
      c.Get("logistic_model", &o.logistic_model_paths);
    else if (c.Get("logistic_model", &one) && !one.empty())
      o.logistic_model_paths = {one};
  }
  for (std::string path : o.logistic_model_paths) {
    if (!path.empty() && path[0] != '/') path = JoinPath(base_dir, path);
    perception::LogisticModel m = perception::LogisticModel::FromJsonFile(path, o.labels);
    for (const auto& [src, p] : m.sources()) o.logistic.Set(src, p);
  }
  Config mc = c.Child("model_choice");
  mc.Get("forgetting", &o.model_choice.forgetting);
  mc.Get("scope", &o.model_choice.scope);
  mc.Get("combine", &o.model_choice.combine);
  if (mc.Has("candidates")) {
    o.model_choice.candidates.clear();
    for (const Config& cc : mc.List("candidates")) {
      CandidateOptions co;
      cc.Get("name", &co.name);
      auto opt = [&](const Config& sec, const std::string& key, auto* out) {
        typename std::remove_reference_t<decltype(*out)>::value_type v;
        if (sec.Get(key, &v)) *out = v;
      };
      opt(cc, "periodicities", &co.periodicities);
      opt(cc, "periodicity_kind", &co.periodicity_kind);
      Config ch = cc.Child("historical");
      opt(ch, "method", &co.method);
      opt(ch, "learning_rate", &co.learning_rate);
      opt(ch, "forgetting", &co.forgetting);
      opt(ch, "prior_count", &co.prior_count);
      Config cf = cc.Child("fusion");
      opt(cf, "periodic_mode", &co.periodic_mode);
      opt(cf, "temporal_weight", &co.temporal_weight);
      Config ct = cc.Child("transition");
      opt(ct, "stay_probability", &co.stay_probability);
      opt(ct, "stay_scale", &co.stay_scale);
      o.model_choice.candidates.push_back(co);
    }
  }
  o.Check();
  return o;
}

namespace {

Json CandidateOptionsToJson(const CandidateOptions& c) {
  Json j = {{"name", c.name}};
  if (c.periodicities) j["periodicities"] = *c.periodicities;
  if (c.periodicity_kind) j["periodicity_kind"] = *c.periodicity_kind;
  if (c.method) j["historical"]["method"] = *c.method;
  if (c.learning_rate) j["historical"]["learning_rate"] = *c.learning_rate;
  if (c.forgetting) j["historical"]["forgetting"] = *c.forgetting;
  if (c.prior_count) j["historical"]["prior_count"] = *c.prior_count;
  if (c.periodic_mode) j["fusion"]["periodic_mode"] = *c.periodic_mode;
  if (c.temporal_weight) j["fusion"]["temporal_weight"] = *c.temporal_weight;
  if (c.stay_probability) j["transition"]["stay_probability"] = *c.stay_probability;
  if (c.stay_scale) j["transition"]["stay_scale"] = *c.stay_scale;
  return j;
}

}  // namespace

Json MappingOptions::ToJson() const {
  Json edges = Json::array();
  // Only the edges in effect for this label set (defaults for other labels are dropped).
  for (const auto& [a, b] : transition.boost_edges)
    if (labels.Find(a) && labels.Find(b)) edges.push_back({a, b});
  Json per = Json::array();
  for (const auto& p : periodicities) {
    per.push_back({{"name", p.name},
                   {"period_s", p.period_s},
                   {"slot_s", p.slot_s},
                   {"offset_s", p.offset_s}});
    if (p.spectral()) {
      per.back()["kind"] = p.kind;
      per.back()["shortest_s"] = p.shortest_s;
      per.back()["max_components"] = p.max_components;
      per.back()["order_window_s"] = p.order_window_s;
    }
  }
  Json ob = {{"nearby_radius_m", observation.nearby_radius_m}};
  if (observation.empty_cell) {
    Json ec = Json::object();
    for (int i = 0; i < labels.size(); ++i)
      if ((*observation.empty_cell)[i] > 0) ec[labels.name(i)] = (*observation.empty_cell)[i];
    ob["empty_cell"] = ec;
  }
  Json candidates = Json::array();
  for (const auto& c : UsableCandidates(*this)) candidates.push_back(CandidateOptionsToJson(c));
  const Json mc = {{"candidates", candidates},
                   {"forgetting", model_choice.forgetting},
                   {"scope", model_choice.scope},
                   {"combine", model_choice.combine}};
  return {{"labels", labels.names()},
          {"transition",
           {{"stay_probability", transition.stay_probability},
            {"boost", transition.boost},
            {"boost_edges", edges}}},
          {"periodicities", per},
          {"historical",
           {{"method", historical.method},
            {"learning_rate", historical.learning_rate},
            {"floor", historical.floor},
            {"forgetting", historical.forgetting},
            {"prior_count", historical.prior_count},
            {"commit", historical.commit},
            {"update_from", historical_update_from}}},
          {"fusion",
           {{"temporal_weight", fusion.temporal_weight},
            {"default_source_weight", fusion.default_source_weight},
            {"source_weights", fusion.source_weights},
            {"periodic_weights", fusion.periodic_weights},
            {"periodic_mode", fusion.periodic_mode},
            {"step_s", fusion.step_s},
            {"likelihood_floor", fusion.likelihood_floor}}},
          {"observation", ob},
          {"logistic", logistic.ToJson()},
          {"model_choice", mc}};
}

MappingOptions MappingOptionsFromJson(const Json& j, const std::string& where) {
  // The JSON written by ToJson() is also valid YAML (YAML 1.2 is a superset of JSON).
  Config c = Config::Parse(j.dump(), where + " (options)");
  // Files from before model choice existed hold one model's options.
  const MappingOptions single = SingleModelOptions();
  MappingOptions o =
      ReadMappingOptions(c, ".", nullptr, j.contains("model_choice") ? nullptr : &single);
  c.Finish();
  return o;
}

}  // namespace hsm::mapping
