#include "hsm/sim/sensing.h"

#include "hsm/grid/ray.h"
#include "hsm/sim/seeds.h"
#include "hsm/sim/truth.h"

namespace hsm::sim {

uint64_t SensingSeed(uint64_t seed, Policy policy, int day, uint64_t stream) {
  const uint64_t tick_seed = Mix(Mix(seed, kSensingSalt + static_cast<uint64_t>(policy)), day);
  return stream == 0 ? tick_seed : Mix(tick_seed, stream);
}

Distribution DetectionEvidence(const std::vector<std::vector<double>>& sensing, int j) {
  const int k = static_cast<int>(sensing.size());
  Distribution ev(k);
  double sum = 0;
  for (int i = 0; i < k; ++i) sum += ev[i] = sensing[i][j];
  for (double& v : ev) v = sum > 0 ? v / sum : 1.0 / k;
  return ev;
}

Camera::Camera(const World& w, const grid::PlaceSet& places, uint64_t seed, Policy policy)
    : w_(w), places_(places), seed_(seed), policy_(policy) {}

std::vector<grid::CellId> Camera::Visible(const geometry::Pose2& pose) const {
  return grid::VisibleCells(w_.map, places_, pose, w_.robot.fov_rad, w_.robot.range_m);
}

CameraLook Camera::Look(const geometry::Pose2& pose, const std::vector<PersonDay>& people, int day,
                        long tick, double t, double sod, uint64_t stream) const {
  CameraLook look;
  io::Observation& o = look.observation;
  o.t = t;
  o.robot = "robot";
  o.pose = pose;
  o.fov_rad = w_.robot.fov_rad;
  o.range_m = w_.robot.range_m;
  look.visible = Visible(pose);
  look.occupied.assign(look.visible.size(), 0);
  const uint64_t seed = SensingSeed(seed_, policy_, day, stream);
  for (size_t v = 0; v < look.visible.size(); ++v) {
    const grid::CellId c = look.visible[v];
    for (size_t p = 0; p < people.size(); ++p) {
      auto s = SegmentAt(people[p], sod);
      if (!s || s->psl != c) continue;
      look.occupied[v] = 1;
      const double u = HashUniform01(seed, static_cast<uint64_t>(tick) * 4096 + p);
      const int j = SampleIndex(w_.robot.sensing[s->context], u);
      io::PersonObservation po;
      po.id = w_.people[p].name;
      po.x = w_.psls[c].pose.x;
      po.y = w_.psls[c].pose.y;
      po.theta = w_.psls[c].pose.theta;
      po.evidence.push_back({"S", DetectionEvidence(w_.robot.sensing, j), std::nullopt});
      po.truth = w_.labels.name(s->context);
      o.people.push_back(std::move(po));
    }
  }
  return look;
}

}  // namespace hsm::sim
