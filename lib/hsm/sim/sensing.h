#pragma once
// The robot's camera in the simulated office (thesis §4.2.1): which PSLs it sees from a pose, who
// is there, and a noisy detection of each person's context, as one observation-log pose record.
//
//  * In view: every PSL in the camera's range, field of view and line of sight
//    (grid::VisibleCells, as the replay engine computes it).
//  * Per person at a PSL in view, a detection j ~ robot.sensing[true context][.] and the evidence
//    column sensing[.][j] normalised (mapping::SimulatedClassifier's sampled mode).
//  * The draws are seeded (seeds.h): the day's stream of the policy, split into the tick's
//    observation (stream 0) and further looks in the same tick (other streams); the draw of
//    person p at tick n is HashUniform01(stream seed, n * 4096 + p).
#include <cstdint>
#include <vector>

#include "hsm/core/distribution.h"
#include "hsm/geometry/pose.h"
#include "hsm/grid/places.h"
#include "hsm/io/observation_log.h"
#include "hsm/sim/simulate_options.h"
#include "hsm/sim/world.h"

namespace hsm::sim {

// The seed of sensing stream `stream` of `policy` on `day` (seeds.h): stream 0 is the day's seed
// Mix(Mix(seed, kSensingSalt + policy), day), any other Mix(day's seed, stream).
uint64_t SensingSeed(uint64_t seed, Policy policy, int day, uint64_t stream);

// The evidence of detection j: column j of `sensing` (K x K, P(observed j | true i)) normalised;
// uniform when the column sums to 0.
Distribution DetectionEvidence(const std::vector<std::vector<double>>& sensing, int j);

// What the camera saw at one moment.
struct CameraLook {
  io::Observation observation;        // pose record; one PersonObservation per person seen
  std::vector<grid::CellId> visible;  // the PSLs in view (CellId = PSL index), sorted
  std::vector<char> occupied;         // per entry of `visible`: 1 when someone was there
};

// One policy's camera: the world's robot.fov_rad, range_m and sensing matrix, its draws seeded
// by (seed, policy).
class Camera {
 public:
  // `places`: the PSLs, CellId = PSL index (PlanningGraph::places).
  Camera(const World& w, const grid::PlaceSet& places, uint64_t seed, Policy policy);

  // The PSLs in view from `pose`, sorted.
  std::vector<grid::CellId> Visible(const geometry::Pose2& pose) const;

  // The camera at `pose` at t (sod seconds since midnight of `day`, tick `tick` of the day): the
  // people of `people` at PSLs in view, each with a detection drawn from sensing stream `stream`.
  // Records list PSLs in CellId order and, per PSL, people by index.
  CameraLook Look(const geometry::Pose2& pose, const std::vector<PersonDay>& people, int day,
                  long tick, double t, double sod, uint64_t stream) const;

 private:
  const World& w_;
  const grid::PlaceSet& places_;
  uint64_t seed_;
  Policy policy_;
};

}  // namespace hsm::sim
