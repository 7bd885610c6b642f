#include "hsm/mapping/context_mapper.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

#include "hsm/core/error.h"

namespace hsm::mapping {

namespace {

// Historical maps are shared between candidates when they would learn the same thing: same
// periodicity and historical options (and, for Bayes maps, which predict a slot with the
// transition model, the same stay probability). Spectral maps only use the floor and commit.
bool SameMap(const PeriodicityOptions& pa, const MappingOptions& a, const PeriodicityOptions& pb,
             const MappingOptions& b) {
  const HistoricalOptions &ha = a.historical, &hb = b.historical;
  if (!(pa == pb) || ha.floor != hb.floor || ha.commit != hb.commit) return false;
  if (pa.spectral()) return true;
  return ha.method == hb.method && ha.learning_rate == hb.learning_rate &&
         ha.forgetting == hb.forgetting && ha.prior_count == hb.prior_count &&
         (ha.method != "bayes" || a.transition.stay_probability == b.transition.stay_probability);
}

}  // namespace

ContextMapper::ContextMapper(const MappingOptions& options)
    : o_(options),
      k_(options.labels.size()),
      instant_(k_),
      post_(k_),
      pred_(k_),
      tmp_(k_),
      lik_(k_) {
  o_.Check();
  // One head per candidate; one candidate (a lone configured one, or the options as they are)
  // is a single model.
  std::vector<CandidateOptions> candidates = UsableCandidates(o_);
  if (candidates.empty()) {
    candidates.resize(1);
    candidates[0].name = "default";
  }
  std::vector<MappingOptions> per_head;
  for (const auto& c : candidates) per_head.push_back(CandidateMappingOptions(o_, c));
  // The maps' owners: the first candidate to need each distinct map.
  std::vector<std::pair<int, int>> map_owner;  // (head, periodicity index)
  for (size_t m = 0; m < per_head.size(); ++m) {
    auto h = std::make_unique<Head>();
    h->name = candidates[m].name;
    h->options = per_head[m];
    h->transition = TransitionModel(h->options.transition, h->options.labels);
    if (per_head.size() == 1) {
      h->instant = &instant_;
    } else {
      h->own_instant = std::make_unique<InstantMap>(k_);
      h->instant = h->own_instant.get();
    }
    for (size_t q = 0; q < h->options.periodicities.size(); ++q) {
      const PeriodicityOptions& p = h->options.periodicities[q];
      int found = -1;
      for (size_t i = 0; i < map_owner.size() && found < 0; ++i) {
        const MappingOptions& owner = per_head[map_owner[i].first];
        if (SameMap(owner.periodicities[map_owner[i].second], owner, p, h->options))
          found = static_cast<int>(i);
      }
      if (found < 0) {
        found = static_cast<int>(historical_.size());
        map_owner.emplace_back(static_cast<int>(m), static_cast<int>(q));
        historical_.emplace_back(Periodicity(p), k_, h->options.historical, &h->transition);
      }
      h->maps.push_back(found);
      h->weights.push_back(h->options.fusion.PeriodicWeight(p.name));
    }
    h->prior_in_transition_mode =
        h->options.fusion.periodic_mode == "transition" && h->options.fusion.temporal_weight > 0;
    heads_.push_back(std::move(h));
  }
  dataset_scores_.assign(heads_.size(), 0.0);
  memo_.p.resize(historical_.size() * k_);
  memo_.state.resize(historical_.size());
  head_post_.resize(heads_.size() * k_);
  weights_.resize(heads_.size());
  log_z_.resize(heads_.size());
  prior_w_.resize(heads_.size());
}

long long ContextMapper::StepsBetween(const Head& h, double from, double to) const {
  if (to <= from) return 0;
  const double n = std::floor((to - from) / h.options.fusion.step_s + 1e-9);
  // Far beyond convergence the prediction is stationary; the cap keeps the cast defined.
  return n >= static_cast<double>(kMaxSteps) ? kMaxSteps : static_cast<long long>(n);
}

namespace {

// acc *= max(p, floor)^w elementwise: one factor of eq. 2.18 in the probability domain (the
// log-sum of eq. 2.18 exponentiated), rescaled when it nears underflow. w == 1, the usual
// weight, costs one multiply per context instead of a log and an exp.
// Returns ln of the factor the product was divided by (0 when it was not rescaled).
double MultiplyTerm(std::span<double> acc, std::span<const double> p, double w, double floor) {
  double m = 0;
  const size_t k = acc.size();
  if (w == 1.0) {
    for (size_t e = 0; e < k; ++e) m = std::max(m, acc[e] *= std::max(p[e], floor));
  } else {
    for (size_t e = 0; e < k; ++e) m = std::max(m, acc[e] *= std::pow(std::max(p[e], floor), w));
  }
  if (m > 0 && m < 1e-150) {
    for (double& v : acc) v /= m;
    return std::log(m);
  }
  return 0.0;
}

}  // namespace

double ContextMapper::FuseHead(Head& h, CellId cell, double t, std::span<const double> lik,
                               std::span<double> post, PriorMemo* memo) {
  // The candidate's prior P_m(E^(t) | past): temporal and periodic terms of eq. 2.18.
  std::fill(post.begin(), post.end(), 1.0);
  const int idx = h.instant->Find(cell);
  double state_t = t;
  bool same_timestamp = false, prior_in_transition = false;
  if (idx >= 0) {
    const double* prev = h.instant->At(idx);
    same_timestamp = h.instant->fused_time_at(idx) == t;
    const double w = h.options.fusion.temporal_weight;
    const long long n = StepsBetween(h, h.instant->state_time_at(idx), t);
    // After a capped gap the state simply refers to now.
    state_t = n == kMaxSteps ? t : h.instant->state_time_at(idx) + n * h.options.fusion.step_s;
    if (w > 0 || same_timestamp) {
      const double wt = same_timestamp ? 1.0 : w;
      if (!same_timestamp && h.prior_in_transition_mode && HeadPrior(h, cell, t, tmp_, memo)) {
        // hsm's prior-informed transition: stay with p per step, otherwise move to the context
        // the historical maps expect now; the periodic term is then inside the temporal one.
        PriorInformedPrediction(h, std::span<const double>(prev, k_), tmp_, n, pred_);
        prior_in_transition = true;
      } else {
        // Temporal term: sum_f T(E | f) E^(t-1)(f), with T applied once per elapsed step.
        h.transition.PredictSteps(std::span<const double>(prev, k_), pred_, n);
      }
      MultiplyTerm(post, pred_, wt, 1e-300);
    }
  }
  // Periodic terms, once per timestamp: prod_Q P(E | M_Q^{q(t)})^theta_Q.
  if (!same_timestamp && !prior_in_transition && HeadPrior(h, cell, t, tmp_, memo))
    MultiplyTerm(post, tmp_, 1.0, 1e-300);
  // Times the evidence, normalised (eq. 2.19). Z = (sum of prior x evidence) / (sum of prior) is
  // the predictive likelihood of the evidence.
  double prior_sum = 0, z = 0;
  for (int e = 0; e < k_; ++e) {
    prior_sum += post[e];
    z += post[e] *= lik[e];
  }
  if (z > 0) {
    for (double& v : post) v /= z;  // a division: 1 / z may overflow when z is subnormal
    z /= prior_sum;
  } else {
    Normalize(post);  // prior and evidence share nothing representable: uniform, as eq. 2.19
  }
  // The smallest normal double instead of 0, so a score never becomes -inf.
  z = std::max(z, std::numeric_limits<double>::min());
  if (idx >= 0)
    h.instant->SetAt(idx, post, state_t, t);
  else
    h.instant->Set(cell, post, state_t, t);
  return z;
}

const double* ContextMapper::Scores(CellId cell) const {
  if (o_.model_choice.scope == "dataset") return dataset_scores_.data();
  auto it = score_index_.find(cell);
  return it == score_index_.end() ? nullptr : scores_.data() + it->second;
}

double* ContextMapper::MutableScores(CellId cell) {
  auto it = score_index_.find(cell);
  if (it == score_index_.end()) {
    it = score_index_.emplace(cell, scores_.size()).first;
    scores_.insert(scores_.end(), heads_.size(), 0.0);
  }
  return scores_.data() + it->second;
}

void ContextMapper::CandidateWeights(CellId cell, std::span<double> out) const {
  WeightsFromScores(Scores(cell), out);
}

void ContextMapper::WeightsFromScores(const double* s, std::span<double> out) const {
  const int n = candidates();
  // No scores (a place never scored) weigh the candidates equally, as Fuse does; select then
  // takes the first.
  if (o_.model_choice.combine == "select") {
    std::fill(out.begin(), out.end(), 0.0);
    out[s ? std::max_element(s, s + n) - s : 0] = 1.0;
  } else if (!s) {
    std::fill(out.begin(), out.end(), 1.0 / n);
  } else {
    std::copy(s, s + n, out.begin());
    NormalizeLog(out);
  }
}

std::span<const double> ContextMapper::Fuse(CellId cell, double t,
                                            std::span<const LikelihoodTerm> evidence, bool score) {
  // Evidence terms (human-object, posture, human-human, ...): prod_s P(E | s)^theta_s, kept
  // with its scale so the predictive likelihood is the real one.
  std::fill(lik_.begin(), lik_.end(), 1.0);
  double log_scale = 0;
  const double lf = o_.fusion.likelihood_floor;
  for (const auto& term : evidence)
    if (term.weight != 0) log_scale += MultiplyTerm(lik_, term.p, term.weight, lf);
  const int n = candidates();
  if (n == 1) {
    // The logarithm is taken only when asked for (last_log_evidence).
    last_z_ = FuseHead(*heads_[0], cell, t, lik_, post_);
    last_log_scale_ = log_scale;
    return post_;
  }
  // Model choice: every candidate fuses in its own way and scores the evidence by ln Z_m.
  std::fill(memo_.state.begin(), memo_.state.end(), 0);
  for (int m = 0; m < n; ++m)
    log_z_[m] = std::log(
        FuseHead(*heads_[m], cell, t, lik_,
                 std::span<double>(head_post_.data() + static_cast<size_t>(m) * k_, k_), &memo_));
  // The candidates' weights before this evidence, exp(lambda S_m): forgetting flattens what
  // older evidence says. A place never scored starts from equal weights.
  const double keep = o_.model_choice.forgetting;
  // Scored evidence creates the place's scores (zero, as for a place never scored) with one
  // lookup; the data set's scores stand for every place with scope "dataset".
  double* place = score ? MutableScores(cell) : nullptr;
  const double* s = o_.model_choice.scope == "dataset" ? dataset_scores_.data()
                    : place                            ? place
                                                       : Scores(cell);
  for (int m = 0; m < n; ++m) {
    prior_w_[m] = s ? keep * s[m] : 0.0;
    weights_[m] = prior_w_[m] + log_z_[m];  // ln of the weights after it, unnormalised
  }
  // ln of the averaged predictive likelihood, sum_m P(m | past) Z_m.
  last_z_ = 1.0;
  last_log_scale_ = LogSumExp(weights_) - LogSumExp(prior_w_) + log_scale;
  if (place) {
    for (int m = 0; m < n; ++m) {
      place[m] = keep * place[m] + log_z_[m];
      dataset_scores_[m] = keep * dataset_scores_[m] + log_z_[m];
    }
  }
  // The weights after this evidence, as CandidateWeights gives them from now on: average,
  // P(m | past, evidence) (= exp of the updated scores, normalised); select, the best of them;
  // unscored evidence leaves the weights as they were.
  if (score && o_.model_choice.combine == "average")
    NormalizeLog(weights_);
  else
    CandidateWeights(cell, weights_);
  std::fill(post_.begin(), post_.end(), 0.0);
  for (int m = 0; m < n; ++m) {
    const double* pm = head_post_.data() + static_cast<size_t>(m) * k_;
    for (int e = 0; e < k_; ++e) post_[e] += weights_[m] * pm[e];
  }
  const int idx = instant_.Find(cell);
  if (idx >= 0)
    instant_.SetAt(idx, post_, t, t);
  else
    instant_.Set(cell, post_, t, t);
  return post_;
}

void ContextMapper::Learn(CellId cell, double t, std::span<const double> estimate) {
  for (auto& h : historical_) h.Update(cell, t, estimate);
}

void ContextMapper::Advance(double t) {
  for (auto& h : historical_) h.Advance(t);
}

void ContextMapper::FlushHistorical() {
  for (auto& h : historical_) h.FlushAll();
}

void ContextMapper::PriorInformedPrediction(const Head& h, std::span<const double> prev,
                                            std::span<const double> prior, long long n,
                                            std::span<double> out) const {
  const double pn = std::pow(h.options.transition.stay_probability, static_cast<double>(n));
  for (int e = 0; e < k_; ++e) out[e] = pn * prev[e] + (1 - pn) * prior[e];
}

bool ContextMapper::HeadPrior(const Head& h, CellId cell, double t, std::span<double> out,
                              PriorMemo* memo) const {
  Scratch pr(k_);
  bool any = false;
  for (size_t i = 0; i < h.maps.size(); ++i) {
    const double w = h.weights[i];
    if (w == 0) continue;
    std::span<double> p = pr.span();
    bool has;
    if (memo) {  // a map shared by several candidates answers once
      const int q = h.maps[i];
      p = std::span<double>(memo->p.data() + static_cast<size_t>(q) * k_, k_);
      if (memo->state[q] == 0) memo->state[q] = historical_[q].Prior(cell, t, p) ? 1 : 2;
      has = memo->state[q] == 1;
    } else {
      has = historical_[h.maps[i]].Prior(cell, t, p);
    }
    if (!has) continue;
    if (!any) std::fill(out.begin(), out.end(), 1.0);
    any = true;
    MultiplyTerm(out, p, w, 1e-300);
  }
  if (any) Normalize(out);
  return any;
}

bool ContextMapper::Averaged(HeadFn fn, CellId cell, double t, std::span<double> out) const {
  const int n = candidates();
  if (n == 1) return (this->*fn)(*heads_[0], cell, t, out, nullptr);
  PriorMemo memo;
  memo.p.resize(historical_.size() * k_);
  memo.state.assign(historical_.size(), 0);
  // sum_m w_m f_m over the candidates whose f_m exists (weights renormalised over them).
  Scratch w(n), one(k_);
  CandidateWeights(cell, w.span());
  double total = 0;
  std::fill(out.begin(), out.end(), 0.0);
  for (int m = 0; m < n; ++m) {
    if (w[m] == 0 || !(this->*fn)(*heads_[m], cell, t, one.span(), &memo)) continue;
    total += w[m];
    for (int e = 0; e < k_; ++e) out[e] += w[m] * one[e];
  }
  if (total <= 0) return false;
  for (double& v : out) v /= total;
  return true;
}

bool ContextMapper::PeriodicPrior(CellId cell, double t, std::span<double> out) const {
  return Averaged(&ContextMapper::HeadPrior, cell, t, out);
}

bool ContextMapper::HeadEstimate(const Head& h, CellId cell, double t, std::span<double> out,
                                 PriorMemo* memo) const {
  const int idx = h.instant->Find(cell);
  Scratch prior(k_);
  const bool has_prior = HeadPrior(h, cell, t, prior.span(), memo);
  if (idx >= 0) {
    const double* prev = h.instant->At(idx);
    if (h.instant->fused_time_at(idx) == t) {  // the stored estimate already holds this timestamp
      std::copy(prev, prev + k_, out.begin());
      return true;
    }
    const double w = h.options.fusion.temporal_weight;
    if (w > 0) {
      // As Fuse with no evidence: the temporal term (weight theta_phi), times the periodic
      // prior unless the prior is already inside the prediction.
      const long long n = StepsBetween(h, h.instant->state_time_at(idx), t);
      Scratch pred(k_);
      const bool prior_inside = h.prior_in_transition_mode && has_prior;
      if (prior_inside)
        PriorInformedPrediction(h, std::span<const double>(prev, k_), prior.span(), n, pred.span());
      else
        h.transition.PredictSteps(std::span<const double>(prev, k_), pred.span(), n);
      std::fill(out.begin(), out.end(), 1.0);
      MultiplyTerm(out, pred.span(), w, 1e-300);
      if (has_prior && !prior_inside) MultiplyTerm(out, prior.span(), 1.0, 1e-300);
      Normalize(out);
      return true;
    }
  }
  if (!has_prior) return false;
  std::copy(prior.data(), prior.data() + k_, out.begin());
  return true;
}

bool ContextMapper::Estimate(CellId cell, double t, std::span<double> out) const {
  return Averaged(&ContextMapper::HeadEstimate, cell, t, out);
}

bool ContextMapper::Predict(CellId cell, double t, int n_steps, std::span<double> out) const {
  HSM_CHECK(n_steps >= 0, ConfigError, "prediction steps must be >= 0, got ", n_steps);
  return Estimate(cell, t + n_steps * o_.fusion.step_s, out);
}

std::vector<CellId> ContextMapper::KnownCells() const {
  std::set<CellId> s;
  for (CellId c : instant_.Cells()) s.insert(c);
  for (const auto& h : historical_)
    for (CellId c : h.Cells()) s.insert(c);
  std::vector<CellId> v(s.begin(), s.end());
  return v;
}

Json ContextMapper::ModelChoiceToJson(const std::function<std::string(CellId)>& name,
                                      bool with_state) const {
  const int n = candidates();
  if (n == 1) return nullptr;
  Json names = Json::array();
  for (const auto& h : heads_) names.push_back(h->name);
  // Every cell that a candidate has a state of or that has scores (a cell only ever fused with
  // unscored evidence has states and no scores).
  std::set<CellId> cells;
  for (const auto& [c, off] : score_index_) cells.insert(c);
  for (const auto& h : heads_)
    for (CellId c : h->instant->Cells()) cells.insert(c);
  Json cj = Json::object();
  std::vector<double> w(n);
  for (CellId c : cells) {
    CandidateWeights(c, w);
    Json& cell = cj[name(c)];
    cell = {{"chosen", heads_[std::max_element(w.begin(), w.end()) - w.begin()]->name},
            {"weights", w}};
    if (!with_state) continue;
    Json states = Json::array();
    for (const auto& h : heads_) {
      const int idx = h->instant->Find(c);
      if (idx < 0) {
        states.push_back(nullptr);
        continue;
      }
      const double* p = h->instant->At(idx);
      states.push_back({{"state_t", h->instant->state_time_at(idx)},
                        {"fused_t", h->instant->fused_time_at(idx)},
                        {"p", std::vector<double>(p, p + k_)}});
    }
    auto it = score_index_.find(c);
    cell["scores"] = it == score_index_.end()
                         ? Json()
                         : Json(std::vector<double>(scores_.data() + it->second,
                                                    scores_.data() + it->second + n));
    cell["states"] = states;
  }
  WeightsFromScores(dataset_scores_.data(), w);
  return {{"candidates", names},
          {"dataset_scores", dataset_scores_},
          {"dataset_weights", w},
          {"cells", cj}};
}

void ContextMapper::ModelChoiceFromJson(const Json& j,
                                        const std::function<CellId(const std::string&)>& id,
                                        const std::string& where) {
  const int n = candidates();
  if (n == 1) {
    HSM_CHECK(j.is_null(), DataError, where, ": model choice state for options without one");
    return;
  }
  HSM_CHECK(j.is_object(), DataError, where, ": the options name ", n,
            " candidate models but the file has no model choice state");
  const auto names = j.at("candidates").get<std::vector<std::string>>();
  HSM_CHECK(static_cast<int>(names.size()) == n, DataError, where, ": file has ", names.size(),
            " candidate models, options name ", n);
  for (int m = 0; m < n; ++m)
    HSM_CHECK(names[m] == heads_[m]->name, DataError, where, ": candidate ", m, " is '", names[m],
              "' in the file, '", heads_[m]->name, "' in its options");
  auto scores = [&](const Json& v, const std::string& what) {
    auto s = v.get<std::vector<double>>();
    HSM_CHECK(static_cast<int>(s.size()) == n, DataError, where, ": ", what, " has ", s.size(),
              " scores for ", n, " candidates");
    for (double x : s)
      HSM_CHECK(std::isfinite(x), DataError, where, ": ", what, " has a score that is not finite");
    return s;
  };
  dataset_scores_ = scores(j.at("dataset_scores"), "the data set");
  for (const auto& [cname, cj] : j.at("cells").items()) {
    const CellId c = id(cname);
    if (!cj.at("scores").is_null()) {
      const auto s = scores(cj.at("scores"), "cell " + cname);
      std::copy(s.begin(), s.end(), MutableScores(c));
    }
    const Json& states = cj.at("states");
    HSM_CHECK(states.is_array() && static_cast<int>(states.size()) == n, DataError, where,
              ": cell ", cname, " needs one state per candidate");
    for (int m = 0; m < n; ++m) {
      if (states[m].is_null()) continue;
      const auto p = states[m].at("p").get<std::vector<double>>();
      HSM_CHECK(static_cast<int>(p.size()) == k_, DataError, where, ": cell ", cname, " candidate ",
                names[m], " has ", p.size(), " values, expected ", k_);
      CheckDistribution(p, 1e-6, where + ": cell " + cname + " candidate " + names[m] + ": ");
      heads_[m]->instant->Set(c, p, states[m].at("state_t").get<double>(),
                              states[m].at("fused_t").get<double>());
    }
  }
}

void ContextMapper::MergeModelChoice(const ContextMapper& other) {
  const int n = candidates();
  if (n == 1) return;
  HSM_CHECK(other.candidates() == n, ConfigError, "cannot merge maps with different candidates");
  for (int m = 0; m < n; ++m) dataset_scores_[m] += other.dataset_scores_[m];
  for (const auto& [c, off] : other.score_index_) {
    double* s = MutableScores(c);
    for (int m = 0; m < n; ++m) s[m] += other.scores_[off + m];
  }
  for (int m = 0; m < n; ++m) heads_[m]->instant->MergeNewer(*other.heads_[m]->instant);
}

}  // namespace hsm::mapping
