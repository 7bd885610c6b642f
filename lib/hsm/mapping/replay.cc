#include "hsm/mapping/replay.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "hsm/core/error.h"
#include "hsm/core/limits.h"
#include "hsm/core/progress.h"
#include "hsm/grid/ray.h"

namespace hsm::mapping {

Json ReplayStats::ToJson() const {
  return {{"records", records},
          {"fusions", fusions},
          {"scored", scored},
          {"correct", correct},
          {"accuracy", scored ? static_cast<double>(correct) / scored : 0.0},
          {"mean_log_loss", scored ? log_loss / scored : 0.0},
          {"mean_log_evidence", fusions ? log_evidence / fusions : 0.0},
          {"first_t", first_t},
          {"last_t", last_t}};
}

void ReplayStats::Add(const ReplayStats& o) {
  if (records == 0) {
    first_t = o.first_t;
    last_t = o.last_t;
  } else if (o.records > 0) {
    first_t = std::min(first_t, o.first_t);
    last_t = std::max(last_t, o.last_t);
  }
  records += o.records;
  fusions += o.fusions;
  scored += o.scored;
  correct += o.correct;
  log_loss += o.log_loss;
  log_evidence += o.log_evidence;
}

SimulatedClassifier SimulatedClassifier::Diagonal(int k, double d) {
  HSM_CHECK(d >= 0 && d <= 1, ConfigError, "classifier diagonal must be in [0, 1], got ", d);
  SimulatedClassifier c;
  const double off = k > 1 ? (1 - d) / (k - 1) : 0;
  c.confusion.assign(k, std::vector<double>(k, off));
  for (int i = 0; i < k; ++i) c.confusion[i][i] = k > 1 ? d : 1.0;
  return c;
}

SimulatedClassifier SimulatedClassifier::FromSpec(const std::string& spec, int k,
                                                  const std::string& timeline_dir) {
  if (spec == "matrix") {
    SimulatedClassifier c;
    c.confusion = io::LoadMatrix(timeline_dir + "/confusion.matrix", k);
    return c;
  }
  char* end = nullptr;
  const double d = std::strtod(spec.c_str(), &end);
  if (end && *end == '\0' && !spec.empty()) return Diagonal(k, d);
  SimulatedClassifier c;
  c.confusion = io::LoadMatrix(spec, k);
  return c;
}

void SimulatedClassifier::Likelihood(int truth, Rng& rng, std::span<double> out) const {
  Likelihood(truth, mode == Mode::kRow ? 0.0 : rng.Uniform01(), out);
}

void SimulatedClassifier::Likelihood(int truth, double u, std::span<double> out) const {
  const int k = static_cast<int>(confusion.size());
  if (mode == Mode::kRow) {
    for (int e = 0; e < k; ++e) out[e] = confusion[truth][e];
  } else {
    const int j = SampleIndex(confusion[truth], u);
    for (int e = 0; e < k; ++e) out[e] = confusion[e][j];
  }
  Normalize(out);
}

Replayer::Replayer(ContextMapper* mapper, const grid::PlaceSet* places,
                   const grid::OccupancyGrid* occupancy)
    : mapper_(mapper), places_(places), occ_(occupancy), evidence_product_(mapper->k()) {}

void Replayer::EvidenceTerms(const std::vector<io::EvidenceTerm>& ev,
                             std::vector<LikelihoodTerm>* out, std::vector<Distribution>* storage) {
  const auto& o = mapper_->options();
  storage->reserve(storage->size() + 2 * ev.size());  // spans into storage stay valid
  for (const auto& term : ev) {
    const double w = o.fusion.SourceWeight(term.source);
    if (term.dist) out->push_back({w, *term.dist});
    if (term.value) {
      storage->emplace_back(mapper_->k());
      o.logistic.Predict(term.source, *term.value, storage->back());  // eq. 2.5
      out->push_back({w, storage->back()});
    }
  }
}

std::span<const double> Replayer::FuseCell(CellId cell, double t,
                                           std::span<const LikelihoodTerm> terms, int truth,
                                           bool about_contexts) {
  const int k = mapper_->k();
  std::span<const double> post = mapper_->Fuse(cell, t, terms, about_contexts);
  ++stats_.fusions;
  if (about_contexts) stats_.log_evidence += mapper_->last_log_evidence();
  if (truth >= 0) {
    ++stats_.scored;
    if (Argmax(post) == truth) ++stats_.correct;
    stats_.log_loss -= std::log(std::max(post[truth], 1e-300));
  }
  if (mapper_->options().historical_update_from == "posterior") {
    mapper_->Learn(cell, t, post);
  } else {
    std::fill(evidence_product_.begin(), evidence_product_.end(), 0.0);
    for (const auto& term : terms)
      for (int e = 0; e < k; ++e)
        evidence_product_[e] +=
            term.weight * std::log(std::max(term.p[e], mapper_->options().fusion.likelihood_floor));
    NormalizeLog(evidence_product_);
    mapper_->Learn(cell, t, evidence_product_);
  }
  return post;
}

std::vector<CellId> Replayer::CellsNear(double x, double y, double radius_m) const {
  // Nearby region NR(x, y, R) of eq. 2.1 over the map's cells (centre within R, line of sight).
  std::vector<CellId> out = grid::NearbyPlaces(*occ_, *places_, Eigen::Vector2d(x, y), radius_m);
  // A person always informs the grid cell they stand in, even when R is below the cell size.
  if (out.empty() && places_->kind() == grid::PlaceSet::Kind::kGrid)
    if (auto c = places_->CellAt(x, y)) out.push_back(*c);
  return out;
}

void Replayer::Tick(double t, const std::string& file, long line) {
  HSM_CHECK(t >= last_t_, DataError, Where(file, line), "timestamp ", t,
            " goes backwards (previous ", last_t_, ")");
  if (stats_.records == 0) stats_.first_t = t;
  last_t_ = t;
  stats_.last_t = t;
  ++stats_.records;
  mapper_->Advance(t);
  if ((stats_.records & 4095) == 0)  // the maps grow with the places observed: a clear error
    CheckMemory(internal::Concat("replaying ", file, " (record ", stats_.records, ", maps of ",
                                 mapper_->instant().size(), " places)"));
}

void Replayer::Apply(const io::Observation& o, const std::string& file) {
  Tick(o.t, file, o.line);
  const LabelSet& labels = mapper_->options().labels;
  std::vector<LikelihoodTerm> terms;
  std::vector<Distribution> storage;
  if (o.place) {
    auto cell = places_->Find(*o.place);
    HSM_CHECK(cell.has_value(), DataError, Where(file, o.line), "unknown place '", *o.place, "'");
    try {
      EvidenceTerms(o.evidence, &terms, &storage);
    } catch (const ConfigError& e) {
      throw DataError(Where(file, o.line) + e.what());
    }
    const int truth = o.truth ? labels.Index(*o.truth, Where(file, o.line)) : -1;
    FuseCell(*cell, o.t, terms, truth);
    return;
  }
  // A camera observation: people's evidence goes to the cells of their nearby regions; visible
  // cells with nobody in them get the configured empty-cell likelihood, if any.
  HSM_CHECK(occ_ != nullptr, DataError, Where(file, o.line),
            "a pose record needs an occupancy map (--map) for line of sight");
  std::vector<CellId> visible = grid::VisibleCells(*occ_, *places_, *o.pose, o.fov_rad, o.range_m);
  std::map<CellId, std::vector<LikelihoodTerm>> per_cell;
  std::map<CellId, int> truth_of;
  storage.reserve(64);
  std::vector<std::vector<Distribution>> person_storage(o.people.size());
  for (size_t i = 0; i < o.people.size(); ++i) {
    const auto& p = o.people[i];
    std::vector<LikelihoodTerm> pt;
    try {
      EvidenceTerms(p.evidence, &pt, &person_storage[i]);
    } catch (const ConfigError& e) {
      throw DataError(Where(file, o.line) + e.what());
    }
    const int truth = p.truth ? labels.Index(*p.truth, Where(file, o.line)) : -1;
    for (CellId c : CellsNear(p.x, p.y, mapper_->options().observation.nearby_radius_m)) {
      auto& v = per_cell[c];
      v.insert(v.end(), pt.begin(), pt.end());
      if (truth >= 0) truth_of[c] = truth;
    }
  }
  const auto& empty = mapper_->options().observation.empty_cell;
  std::set<CellId> nobody;  // cells whose only evidence is the empty-cell likelihood
  if (empty)
    for (CellId c : visible)
      if (!per_cell.count(c)) {
        per_cell[c].push_back({1.0, *empty});
        nobody.insert(c);
      }
  for (auto& [c, v] : per_cell) {
    auto it = truth_of.find(c);
    FuseCell(c, o.t, v, it == truth_of.end() ? -1 : it->second, !nobody.count(c));
  }
}

void ReplayTimeline(const io::Timeline& tl, const io::LabelMapping* mapping,
                    const SimulatedClassifier& classifier, uint64_t seed, Replayer* replayer,
                    bool progress, const std::function<void()>& after_record) {
  const int k = static_cast<int>(classifier.confusion.size());
  std::vector<double> lik(k);
  const bool resumed = replayer->stats().records > 0;
  const double resume_after = replayer->last_time();
  Progress bar("map-replay " + tl.dir, progress ? tl.minutes() : 0);
  const long long n = tl.minutes();
  const std::string file = tl.dir + "/activity.min";
  for (long long m = 0; m < n; ++m) {
    if ((m & 4095) == 0) bar.Update(m);
    int truth = tl.activity[m];
    if (tl.none_activity && truth == *tl.none_activity) continue;
    if (mapping) truth = mapping->index[truth];
    if (truth < 0) continue;
    const double t = m * kSecondsPerMinute;
    if (resumed && t <= resume_after) continue;  // already in the resumed map
    replayer->Tick(t, file, m + 1);
    classifier.Likelihood(truth, HashUniform01(seed, static_cast<uint64_t>(m)), lik);
    LikelihoodTerm term{1.0, lik};
    replayer->FuseCell(tl.location[m], t, std::span<const LikelihoodTerm>(&term, 1), truth);
    if (after_record) after_record();
  }
  bar.Finish();
}

}  // namespace hsm::mapping
