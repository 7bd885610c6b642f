// Depth human detection at office ranges (0.8-5 m) on renders: people at 1-5 m from the camera,
// alone and several at once, in profile, partly hidden by a desk, with a cupboard, a partition and
// walls in range as hard negatives; scored with the detection metric of `hsm extract rgbd` (box IoU
// >= 0.5 with the mask's box, one to one). The thesis' detector (2 m cut, fixed counts, no
// shape checks) against the defaults. HSM_DEBUG_RANGE=1 prints every frame's boxes and matches.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <vector>

#include "hsm/eval/detection_eval.h"
#include "hsm/perception/depth_human_detection.h"
#include "hsm/sim/rgbd_render.h"

namespace hsm::eval {
namespace {

constexpr double kCameraX = 6.0;  // camera at (6, 0), 1.3 m up, looking along -x

// A person `range` metres in front of the camera, `side` metres to its left.
sim::JointsWorld At(double range, double side, double height = 1.65, double reach = 0) {
  return sim::StandingPose(kCameraX - range, side, height, reach);
}

struct RangeScene {
  std::vector<sim::JointsWorld> people;
  std::vector<sim::Box> extra;  // furniture of this frame
};

sim::Box Desk(double range, double side) {  // 0.74 m high, 1.2 m wide, 0.6 m deep
  return {"desk",
          {kCameraX - range - 0.3, side - 0.6, 0},
          {kCameraX - range + 0.3, side + 0.6, 0.74},
          0.55};
}

std::vector<RangeScene> Scenes() {
  std::vector<RangeScene> s;
  const double heights[] = {1.55, 1.65, 1.75, 1.6, 1.8, 1.5, 1.7, 1.65, 1.6};
  int k = 0;
  for (double r : {1.0, 1.5, 2.0, 2.5, 3.0, 3.5, 4.0, 4.5, 4.9})
    s.push_back({{At(r, 0.2 * (k % 3 - 1), heights[k++])}, {}});
  // In profile, the narrowest a body is seen.
  for (double r : {1.5, 3.0, 4.5})
    s.push_back({{sim::Turned(At(r, 0.3 * (r - 3.0), 1.6 + 0.05 * r), M_PI / 2)}, {}});
  // Several at once, one behind another, an arm held out.
  s.push_back({{At(1.5, 0.4), At(3.8, -0.5, 1.75)}, {}});
  s.push_back({{At(1.2, -0.3, 1.6), At(3.5, 0.6, 1.7)}, {}});
  s.push_back({{At(2.0, 0.5, 1.7, 0.45), At(2.8, -0.6), At(4.6, 0.1, 1.8)}, {}});
  s.push_back({{At(1.8, -0.2), At(3.2, 0.9, 1.55), At(4.2, -1.0, 1.7)}, {}});
  // Partly hidden: a desk between the camera and the person, the legs behind it.
  s.push_back({{At(2.0, 0.0)}, {Desk(1.5, 0.0)}});
  s.push_back({{At(3.5, 0.3, 1.7)}, {Desk(3.0, 0.3)}});
  s.push_back({{At(4.5, -0.2)}, {Desk(4.0, -0.2)}});
  s.push_back({{At(2.5, -0.5), At(4.0, 0.6)}, {Desk(3.5, 0.6)}});
  // Furniture alone.
  s.push_back({{}, {Desk(2.0, 0.0)}});
  return s;
}

sim::OfficeScene Room(const std::vector<sim::Box>& extra) {
  sim::OfficeScene room;
  // Side walls 2.2 m to either side, a back wall beyond the sensor's range, a cupboard 1.9 m
  // tall and a 1.5 m partition in range.
  room.boxes = {{"wall_left", {0, 2.2, 0}, {kCameraX, 2.3, 2.6}, 0.8},
                {"wall_right", {0, -2.3, 0}, {kCameraX, -2.2, 2.6}, 0.8},
                {"wall_back", {-0.1, -2.3, 0}, {0, 2.3, 2.6}, 0.75},
                {"cupboard", {kCameraX - 3.6, 1.5, 0}, {kCameraX - 3.0, 2.2, 1.9}, 0.5},
                {"partition", {kCameraX - 4.3, -2.2, 0}, {kCameraX - 4.2, -1.2, 1.5}, 0.6}};
  room.boxes.insert(room.boxes.end(), extra.begin(), extra.end());
  return room;
}

DetectionScore Score(const perception::HumanDetectionOptions& o, double truth_cut_m) {
  io::CameraConfig cam;
  cam.height_m = 1.3;
  const Eigen::Isometry3d pose = sim::LookAt({kCameraX, 0, 1.3}, {0, 0, 1.3});
  DetectionScore score;
  uint64_t frame = 0;
  for (const RangeScene& sc : Scenes()) {
    const sim::RenderedFrame r = sim::RenderFrame(cam, pose, sc.people, sim::BodyShape{},
                                                  Room(sc.extra), sim::DepthSensor{}, 11, frame++);
    const auto d = perception::DetectHumans(r.depth_m, {}, cam, o);
    std::vector<cv::Rect> boxes;
    for (const auto& x : d) boxes.push_back(x.box);
    const std::vector<TruthPerson> truth = TruthFromMask(r.mask, r.depth_m, truth_cut_m, 200);
    const DetectionMatch m = MatchDetections(boxes, truth, 0.5);
    if (std::getenv("HSM_DEBUG_RANGE")) {
      std::printf("frame %llu:", (unsigned long long)(frame - 1));
      for (size_t t = 0; t < truth.size(); ++t)
        std::printf(" T%zu[%d,%d %dx%d]%s", t, truth[t].box.x, truth[t].box.y, truth[t].box.width,
                    truth[t].box.height, m.truth_matched[t] ? "ok" : "MISS");
      for (size_t i = 0; i < d.size(); ++i)
        std::printf(" D[%d,%d %dx%d h%.2f iou%.2f]", d[i].box.x, d[i].box.y, d[i].box.width,
                    d[i].box.height, d[i].head_height_m, m.iou[i]);
      std::printf("\n");
    }
    score.AddFrame(boxes.size(), truth, m);
  }
  return score;
}

TEST(DetectionRange, EveryPersonAtOfficeRangesWithTheDefaults) {
  const DetectionScore hsm = Score({}, 5.0);
  const DetectionScore old = Score(perception::HumanDetectionOptions::Thesis(), 2.0);
  perception::HumanDetectionOptions no_width;
  no_width.min_body_width_m = 0;
  const DetectionScore wide = Score(no_width, 5.0);
  std::printf(
      "range 1-5 m: defaults precision %.3f recall %.3f (%lld people, %lld detections); "
      "without min_body_width_m %.3f / %.3f; thesis precision %.3f recall %.3f (recall within "
      "2 m %.3f)\n",
      hsm.precision(), hsm.recall(), hsm.truth, hsm.detections, wide.precision(), wide.recall(),
      old.precision(), old.recall(), old.recall_in_range());
  // Measured 1.000 / 0.963 (27 people): one person hidden behind a nearer one is missed. Without
  // the width check, slivers of a partly hidden person and of a cupboard beside a nearer person
  // were detected too (0.929 / 0.963).
  EXPECT_GE(hsm.precision(), 0.95);
  EXPECT_GE(hsm.recall(), 0.95);
  EXPECT_LT(wide.precision(), hsm.precision());
  EXPECT_LT(old.recall(), 0.6);  // the 2 m cut misses everyone farther away
}

}  // namespace
}  // namespace hsm::eval
