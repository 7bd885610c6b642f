#pragma once
// The replay engine behind `hsm map-replay`: feeds observation-log records (or a benchmark
// timeline through a simulated classifier) into a ContextMapper.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "hsm/core/distribution.h"
#include "hsm/grid/occupancy_grid.h"
#include "hsm/grid/places.h"
#include "hsm/io/observation_log.h"
#include "hsm/io/timeline.h"
#include "hsm/mapping/context_mapper.h"

namespace hsm::mapping {

struct ReplayStats {
  long long records = 0;  // records applied
  long long fusions = 0;  // cell fusions (eq. 2.18) performed
  long long scored = 0;   // fusions with a ground-truth label
  long long correct = 0;  // ... whose posterior argmax equals it
  double log_loss = 0;    // sum of -ln P(truth) over scored fusions
  // Sum over fusions of ln of the evidence's predictive likelihood (what model choice scores
  // by; it needs no ground truth).
  double log_evidence = 0;
  double first_t = 0, last_t = 0;
  Json ToJson() const;
  // Counts of two replays together (e.g. two robots' maps merged).
  void Add(const ReplayStats& o);
};

// A simulated activity classifier as in the ECAI-2016 benchmark: confusion matrix C, row = true
// class, column = detected class.
struct SimulatedClassifier {
  enum class Mode {
    kRow,      // the benchmark's: the likelihood is the row C[true][.] (deterministic per class)
    kSampled,  // a detection j ~ C[true][.] is drawn; the likelihood is the column C[.][j]
  };
  std::vector<std::vector<double>> confusion;
  Mode mode = Mode::kRow;
  // Diagonal d, off-diagonal (1 - d) / (K - 1).
  static SimulatedClassifier Diagonal(int k, double d);
  // "0.2" / "0.8" (a diagonal), "matrix" (<timeline>/confusion.matrix) or a matrix file path.
  static SimulatedClassifier FromSpec(const std::string& spec, int k,
                                      const std::string& timeline_dir);
  void Likelihood(int truth, Rng& rng, std::span<double> out) const;
  // The same with the uniform draw u in [0, 1) given (sampled mode uses it, row mode ignores it).
  void Likelihood(int truth, double u, std::span<double> out) const;
};

class Replayer {
 public:
  // `occupancy` may be null for named places without geometry (pose records are then errors).
  Replayer(ContextMapper* mapper, const grid::PlaceSet* places,
           const grid::OccupancyGrid* occupancy);
  // Applies one record; `file` names the source in errors. Records must come in time order.
  void Apply(const io::Observation& o, const std::string& file);
  // Fuses evidence into one cell, learns the historical maps and scores against `truth` (< 0:
  // none). Returns the posterior. `about_contexts` false: the evidence is the empty-cell
  // convention, not a sensor's word on a person's context (see ContextMapper::Fuse).
  std::span<const double> FuseCell(CellId cell, double t, std::span<const LikelihoodTerm> terms,
                                   int truth, bool about_contexts = true);
  const ReplayStats& stats() const { return stats_; }
  // Checks that time does not go backwards, counts the record and commits ended slots.
  void Tick(double t, const std::string& file, long line);
  // Continues the statistics (and the time order) of an earlier run.
  double last_time() const { return last_t_; }
  void Resume(const ReplayStats& s) {
    stats_ = s;
    last_t_ = s.last_t;
  }

 private:
  void EvidenceTerms(const std::vector<io::EvidenceTerm>& ev, std::vector<LikelihoodTerm>* out,
                     std::vector<Distribution>* storage);
  std::vector<CellId> CellsNear(double x, double y, double radius_m) const;

  ContextMapper* mapper_;
  const grid::PlaceSet* places_;
  const grid::OccupancyGrid* occ_;
  ReplayStats stats_;
  double last_t_ = -1e300;
  std::vector<double> evidence_product_;
};

// Replays a timeline minute by minute: place = location, evidence = the simulated classifier's
// likelihood for the (mapped) true label; minutes whose label is excluded or "None" carry no
// classifier output and are skipped. `mapping` may be null (the dataset's own labels). A resumed
// replayer skips the minutes up to its last record; minute m's random draw depends only on
// (seed, m), so a resumed replay continues exactly as the uninterrupted one.
void ReplayTimeline(const io::Timeline& timeline, const io::LabelMapping* mapping,
                    const SimulatedClassifier& classifier, uint64_t seed, Replayer* replayer,
                    bool progress, const std::function<void()>& after_record = {});

}  // namespace hsm::mapping
