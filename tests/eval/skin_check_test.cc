// The skin check of the depth detector (thesis §4.1.2.2: a hypothesis is a person when enough of
// the upper fifth of its box is skin-coloured) on colour renders: people of every Monk skin tone
// at 1.5 / 3 / 4.5 m, facing the camera, in profile and seen from behind, and person-sized
// things that the depth detector takes for people (a coat on a coat stand, a floor lamp, a
// wooden filing cabinet). Prints each group's skin ratios and what a threshold keeps; asserts
// what the measurement found, so a change to the renderer or the rule that alters it fails.
// HSM_DEBUG_SKIN=1 prints every detection.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <string>
#include <vector>

#include "hsm/eval/detection_eval.h"
#include "hsm/perception/depth_human_detection.h"
#include "hsm/sim/rgbd_render.h"

namespace hsm::eval::skin_check {
namespace {

constexpr double kCameraX = 6.0;  // camera at (6, 0), 1.3 m up, looking along -x

sim::OfficeScene Room() {
  sim::OfficeScene room;
  const sim::Rgb wall{0.85, 0.83, 0.78};
  room.boxes = {{"wall_left", {0, 2.2, 0}, {kCameraX, 2.3, 2.6}, 0.8, wall},
                {"wall_right", {0, -2.3, 0}, {kCameraX, -2.2, 2.6}, 0.8, wall},
                {"wall_back", {-0.1, -2.3, 0}, {0, 2.3, 2.6}, 0.75, wall}};
  return room;
}

// Person-sized furniture at `range` m in front of the camera.
std::vector<sim::Box> CoatStand(double range, const sim::Rgb& coat) {
  const double x = kCameraX - range;
  return {{"pole", {x - 0.02, -0.02, 0}, {x + 0.02, 0.02, 1.75}, 0.4, {0.3, 0.3, 0.3}},
          {"coat", {x - 0.15, -0.25, 0.75}, {x + 0.15, 0.25, 1.55}, 0.5, coat},
          {"hat", {x - 0.12, -0.12, 1.55}, {x + 0.12, 0.12, 1.70}, 0.5, coat}};
}
std::vector<sim::Box> FloorLamp(double range) {
  const double x = kCameraX - range;
  return {{"pole", {x - 0.03, -0.03, 0}, {x + 0.03, 0.03, 1.45}, 0.4, {0.2, 0.2, 0.2}},
          {"shade", {x - 0.2, -0.2, 1.45}, {x + 0.2, 0.2, 1.75}, 0.8, {0.93, 0.88, 0.74}}};
}
std::vector<sim::Box> Cabinet(double range) {
  const double x = kCameraX - range;
  return {{"cabinet", {x - 0.3, -0.22, 0}, {x + 0.3, 0.22, 1.35}, 0.55, {0.55, 0.38, 0.22}}};
}

struct Case {
  std::string group;  // "front", "profile", "back" or a furniture name
  std::vector<sim::JointsWorld> people;
  std::vector<sim::Appearance> looks;
  std::vector<sim::Box> furniture;
};

std::vector<Case> Cases() {
  std::vector<Case> out;
  const std::pair<const char*, double> turns[] = {
      {"front", 0}, {"profile", M_PI / 2}, {"back", M_PI}};
  uint64_t seed = 0;
  for (int tone = 0; tone < 10; ++tone)
    for (double range : {1.5, 3.0, 4.5})
      for (const auto& [group, yaw] : turns) {
        sim::Appearance look = sim::AppearanceFromSeed(++seed);
        look.skin = sim::SkinTone(tone);
        out.push_back(
            {group, {sim::Turned(sim::StandingPose(kCameraX - range, 0), yaw)}, {look}, {}});
      }
  const sim::Rgb coats[] = {{0.15, 0.15, 0.17}, {0.60, 0.45, 0.30}, {0.75, 0.55, 0.42}};
  for (double range : {1.5, 3.0, 4.5}) {
    for (const sim::Rgb& c : coats) out.push_back({"coat stand", {}, {}, CoatStand(range, c)});
    out.push_back({"floor lamp", {}, {}, FloorLamp(range)});
    out.push_back({"cabinet", {}, {}, Cabinet(range)});
  }
  return out;
}

struct Measured {
  std::map<std::string, std::vector<double>> ratios;  // per group: detected things' skin ratios
  std::map<std::string, int> shown;                   // per group: cases rendered
  std::vector<double> tone_front;                     // per skin tone: mean front ratio
};

Measured Measure() {
  io::CameraConfig cam;
  cam.height_m = 1.3;
  const Eigen::Isometry3d pose = sim::LookAt({kCameraX, 0, 1.3}, {0, 0, 1.3});
  Measured m;
  m.tone_front.assign(10, 0.0);
  uint64_t frame = 0;
  int k = 0;
  for (const Case& c : Cases()) {
    sim::OfficeScene room = Room();
    room.boxes.insert(room.boxes.end(), c.furniture.begin(), c.furniture.end());
    const sim::RenderedFrame r = sim::RenderFrame(cam, pose, c.people, sim::BodyShape{}, room,
                                                  sim::DepthSensor{}, 5, frame++, c.looks);
    const auto d = perception::DetectHumans(r.depth_m, r.bgr, cam, {});
    ++m.shown[c.group];
    // A person's case: its detection matching the truth; furniture: every detection.
    std::vector<cv::Rect> boxes;
    for (const auto& x : d) boxes.push_back(x.box);
    const std::vector<TruthPerson> truth = TruthFromMask(r.mask, r.depth_m, 5.0, 200);
    const DetectionMatch match = MatchDetections(boxes, truth, 0.5);
    for (size_t i = 0; i < d.size(); ++i) {
      if (!c.people.empty() && match.truth_of[i] < 0) continue;
      m.ratios[c.group].push_back(d[i].skin_ratio);
      if (c.group == "front") m.tone_front[k / 9] += d[i].skin_ratio / 3;
      if (std::getenv("HSM_DEBUG_SKIN"))
        std::printf("case %d %s: box %dx%d skin %.3f\n", k, c.group.c_str(), d[i].box.width,
                    d[i].box.height, d[i].skin_ratio);
    }
    ++k;
  }
  return m;
}

double Share(const std::vector<double>& v, double threshold) {  // the share at or above it
  if (v.empty()) return 0;
  return static_cast<double>(
             std::count_if(v.begin(), v.end(), [&](double x) { return x >= threshold; })) /
         v.size();
}

TEST(SkinCheck, WhatTheThresholdKeepsOnColourRenders) {
  const Measured m = Measure();
  const double thresholds[] = {0.02, 0.05, 0.1, 0.2, 0.3};
  std::printf("skin check | detected | mean ratio | kept at 0.02 / 0.05 / 0.1 / 0.2 / 0.3\n");
  for (const auto& [group, v] : m.ratios) {
    double mean = 0;
    for (double x : v) mean += x / v.size();
    std::printf("%-10s | %zu / %d | %.3f |", group.c_str(), v.size(), m.shown.at(group), mean);
    for (double t : thresholds) std::printf(" %.2f", Share(v, t));
    std::printf("\n");
  }
  std::printf("front mean ratio per Monk tone:");
  for (double x : m.tone_front) std::printf(" %.2f", x);
  std::printf("\n");
  // The depth detector finds every person in every pose (30 each) and every piece of furniture.
  for (const char* g : {"front", "profile", "back"}) ASSERT_EQ(m.ratios.at(g).size(), 30u) << g;
  for (const char* g : {"coat stand", "floor lamp", "cabinet"})
    ASSERT_EQ(m.ratios.at(g).size(), static_cast<size_t>(m.shown.at(g))) << g;
  // The darkest Monk tone facing the camera is not skin to the rule (shaded, its Cr falls below
  // the box), while the middle tones are.
  EXPECT_LT(m.tone_front[9], 0.1);
  for (int tone = 1; tone <= 7; ++tone) EXPECT_GT(m.tone_front[tone], 0.2) << tone;
  // Brown and blond hair are skin to the rule: most people seen from behind pass.
  EXPECT_GT(Share(m.ratios.at("back"), 0.05), 0.5);
  // No threshold separates people from furniture: at each, at least a tenth of the people are
  // dropped while at most a third of the furniture (the dark coats) is rejected; hence the
  // check is off by default.
  std::vector<double> people, furniture;
  for (const auto& [group, v] : m.ratios) {
    std::vector<double>& to =
        group == "front" || group == "profile" || group == "back" ? people : furniture;
    to.insert(to.end(), v.begin(), v.end());
  }
  for (double t : thresholds) {
    EXPECT_GE(1 - Share(people, t), 0.1) << t;
    EXPECT_LE(1 - Share(furniture, t), 0.34) << t;
  }
}

}  // namespace
}  // namespace hsm::eval::skin_check
