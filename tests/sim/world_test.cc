// sim::LoadWorld / SampleDay (lib/hsm/sim/world.h): the shipped worlds (configs/worlds/), the
// thesis' Fig. 4-20 schedule, serve poses, every check of the header, and the day sampler.
#include "hsm/sim/world.h"

#include <gtest/gtest.h>
#include <stdlib.h>

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "common/test_util.h"
#include "hsm/core/error.h"
#include "hsm/grid/path_planner.h"

namespace hsm::sim {
namespace {

using hsm::testing::TempDir;
using hsm::testing::ThrowsWith;

std::string WorldsDir() { return std::string(HSM_SOURCE_DIR) + "/configs/worlds"; }

// Checks every serve pose of w: one per allowed side, traversable, reachable from the start,
// within 1 m of the point serve_distance_m to that side, facing the person.
void ExpectServePosesValid(const World& w) {
  grid::PathOptions po;
  po.robot_radius_m = w.robot.radius_m;
  const grid::PathPlanner planner(w.map, po);
  for (const Psl& p : w.psls) {
    SCOPED_TRACE(p.name);
    ASSERT_EQ(p.serve_poses.size(), p.sides.size());
    for (size_t i = 0; i < p.sides.size(); ++i) {
      const geometry::Pose2& s = p.serve_poses[i];
      const double a = p.pose.theta + (p.sides[i] == ServeSide::kLeft ? M_PI / 2 : -M_PI / 2);
      const Eigen::Vector2d ideal =
          p.pose.position() + p.serve_distance_m * Eigen::Vector2d(std::cos(a), std::sin(a));
      EXPECT_LE((s.position() - ideal).norm(), 1.0);
      EXPECT_TRUE(planner.Traversable(s.position()));
      EXPECT_TRUE(planner.Reachable(w.robot.start.position(), s.position()));
      const Eigen::Vector2d to_person = p.pose.position() - s.position();
      EXPECT_NEAR(geometry::WrapToPi(s.theta - std::atan2(to_person.y(), to_person.x())), 0, 1e-9);
    }
  }
}

TEST(ShippedWorlds, Thesis43LoadsWithTheScenario) {
  const World w = LoadWorld(WorldsDir() + "/thesis-4.3/world.yaml");
  EXPECT_EQ(w.labels, LabelSet::OfficeContexts());
  EXPECT_EQ(w.day_start_s, 13 * 3600.0);
  EXPECT_EQ(w.day_end_s, 14 * 3600.0);
  EXPECT_EQ(w.step_s, 30.0);
  for (const char* n : {"A", "B", "M", "C"}) EXPECT_TRUE(w.FindPsl(n).has_value()) << n;
  ASSERT_TRUE(w.FindServicePoint("K").has_value());
  EXPECT_EQ(w.service_points[*w.FindServicePoint("K")].items,
            (std::vector<std::string>{"coffee", "snack"}));
  ASSERT_EQ(w.calls.size(), 1u);
  const Call& c = w.calls[0];
  EXPECT_EQ(c.day, 1);
  EXPECT_EQ(c.time_s, 13 * 3600.0);
  EXPECT_EQ(c.caller, *w.FindPerson("manager"));
  EXPECT_EQ(c.to, *w.FindPerson("boss"));
  EXPECT_EQ(c.task, "deliver_document");
  EXPECT_EQ(c.priority, "normal");
  EXPECT_EQ(w.robot.speed_m_s, 0.5);
  EXPECT_EQ(w.robot.fov_rad, 1.2);
  EXPECT_EQ(w.robot.range_m, 6.0);
  ASSERT_EQ(w.robot.sensing.size(), 6u);
  EXPECT_DOUBLE_EQ(w.robot.sensing[2][2], 0.8);
  EXPECT_DOUBLE_EQ(w.robot.sensing[2][0], 0.04);
  // The robot starts in the corridor (y in [5, 7]).
  EXPECT_GT(w.robot.start.y, 5.0);
  EXPECT_LT(w.robot.start.y, 7.0);
  ExpectServePosesValid(w);
}

TEST(ShippedWorlds, Thesis43FollowsFig4_20) {
  const World w = LoadWorld(WorldsDir() + "/thesis-4.3/world.yaml");
  struct Row {
    const char* person;
    const char* psl;
    std::vector<const char*> contexts;  // 13:00, 13:20, 13:40
  };
  const std::vector<Row> rows = {
      {"manager", "A", {"concentrating", "concentrating", "relaxed"}},
      {"boss", "B", {"napping", "relaxed", "tired"}},
      {"colleague_m", "M", {"neutral", "neutral", "social"}},
      {"colleague_c", "C", {"neutral", "neutral", "social"}},
  };
  ASSERT_EQ(w.people.size(), rows.size());
  for (const Row& r : rows) {
    SCOPED_TRACE(r.person);
    const Person& p = w.people[*w.FindPerson(r.person)];
    EXPECT_EQ(p.jitter_s, 60.0);
    EXPECT_EQ(p.absent_day_probability, 0.0);
    for (int d = 0; d < 7; ++d) {
      if (d >= 5) {
        EXPECT_TRUE(p.week[d].empty());
        continue;
      }
      ASSERT_EQ(p.week[d].size(), 3u);
      for (int b = 0; b < 3; ++b) {
        const ScheduleBlock& blk = p.week[d][b];
        EXPECT_EQ(blk.from_s, 13 * 3600.0 + 1200.0 * b);
        EXPECT_EQ(blk.to_s, 13 * 3600.0 + 1200.0 * (b + 1));
        EXPECT_EQ(w.psls[blk.psl].name, r.psl);
        EXPECT_EQ(blk.contexts[w.labels.Index(r.contexts[b])], 1.0);
      }
    }
  }
}

TEST(ShippedWorlds, Thesis43ServePosesBesideThePerson) {
  const World w = LoadWorld(WorldsDir() + "/thesis-4.3/world.yaml");
  for (const Psl& p : w.psls) {
    SCOPED_TRACE(p.name);
    ASSERT_EQ(p.serve_poses.size(), 2u);  // left, right: open space on both sides
    const Eigen::Vector2d heading(std::cos(p.pose.theta), std::sin(p.pose.theta));
    for (size_t i = 0; i < 2; ++i) {
      const Eigen::Vector2d d = p.serve_poses[i].position() - p.pose.position();
      EXPECT_NEAR(d.norm(), 0.7, 0.05);        // snapped to a cell centre only
      EXPECT_NEAR(d.dot(heading), 0.0, 0.05);  // beside, not in front or behind
      const double cross = heading.x() * d.y() - heading.y() * d.x();
      EXPECT_EQ(cross > 0, p.sides[i] == ServeSide::kLeft);
    }
  }
}

TEST(ShippedWorlds, DrawnOfficeLoads) {
  const World w = LoadWorld(WorldsDir() + "/drawn-office/world.yaml");
  EXPECT_GE(w.people.size(), 8u);
  for (const Person& p : w.people) {
    EXPECT_TRUE(w.FindPsl("desk_" + p.name).has_value()) << p.name;
    EXPECT_FALSE(p.week[0].empty()) << p.name;
    EXPECT_TRUE(p.week[6].empty()) << p.name;
  }
  EXPECT_TRUE(w.FindServicePoint("K").has_value());
  EXPECT_GT(w.call_rate_per_hour, 0);
  ExpectServePosesValid(w);
}

TEST(ShippedWorlds, WillowLoads) {
  const std::string data = hsm::testing::DataDir();
  const std::string map = data + "/maps/willow/willow-full-0.05.yaml";
  if (!std::filesystem::exists(map)) GTEST_SKIP() << "map " << map << " is absent (set HSM_DATA)";
  ::setenv("HSM_DATA", data.c_str(), 1);
  const World w = LoadWorld(WorldsDir() + "/willow/world.yaml");
  EXPECT_EQ(w.map.width(), 962);
  EXPECT_EQ(w.map.height(), 1088);
  EXPECT_GE(w.people.size(), 20u);
  EXPECT_EQ(w.robot.sense_interval_s, 2.0);  // the camera also observes while driving
  int meeting = 0, sofa = 0;
  for (const Psl& p : w.psls) {
    meeting += p.name.rfind("meeting", 0) == 0;
    sofa += p.name.rfind("sofa", 0) == 0;
  }
  EXPECT_GE(meeting, 2);
  EXPECT_GE(sofa, 1);
  EXPECT_TRUE(w.FindServicePoint("K").has_value());
  for (const Person& p : w.people) {
    EXPECT_TRUE(w.FindPsl("desk_" + p.name).has_value()) << p.name;
    EXPECT_NEAR(p.absent_day_probability, 0.05, 1e-12);
    EXPECT_GE(p.jitter_s, 600.0);
    EXPECT_LE(p.jitter_s, 900.0);
  }
  ExpectServePosesValid(w);
}

// ---- Bad inputs, on a small drawn map: a 10 m x 6 m room with a closed 2 m box (a pocket the
// robot cannot reach) at x 7..9, y 3..5.
class BadWorld : public ::testing::Test {
 protected:
  void SetUp() override {
    const int w = 200, h = 120;
    std::vector<int8_t> cells(w * h, grid::OccupancyGrid::kFree);
    auto set = [&](int ix, int iy) { cells[iy * w + ix] = grid::OccupancyGrid::kOccupied; };
    for (int ix = 0; ix < w; ++ix)
      for (int iy = 0; iy < h; ++iy) {
        const bool border = ix < 3 || iy < 3 || ix >= w - 3 || iy >= h - 3;
        const bool box = ix >= 140 && ix < 180 && iy >= 60 && iy < 100 &&
                         (ix < 143 || ix >= 177 || iy < 63 || iy >= 97);
        if (border || box) set(ix, iy);
      }
    grid::SaveOccupancyGrid(grid::OccupancyGrid(w, h, 0.05, {}, cells), dir_.File("room.yaml"));
  }
  struct Parts {
    std::string top = "map: room.yaml\nday: {start: \"09:00\", end: \"17:00\"}\n";
    std::string psls = "  - {name: P, pose: [3.0, 3.0, 0.0], sides: [left, right]}\n";
    std::string service_points = "  - {name: K, pose: [5.0, 1.0, 0.0], items: [coffee]}\n";
    std::string people =
        "  - name: ann\n    weekly:\n      weekdays:\n"
        "        - {from: \"09:00\", to: \"12:00\", psl: P, contexts: {concentrating: 1.0}}\n"
        "  - name: bo\n    weekly: {}\n";
    std::string calls =
        "  - {day: 0, time: \"10:00\", caller: ann, task: deliver_document, to: bo}\n";
    std::string robot = "  start: [1.0, 1.0, 0.0]\n";
  };
  std::string Write(const Parts& p) const {
    return dir_.Write("world.yaml", p.top + "psls:\n" + p.psls + "service_points:\n" +
                                        p.service_points + "people:\n" + p.people + "calls:\n" +
                                        p.calls + "robot:\n" + p.robot);
  }
  ::testing::AssertionResult Rejects(const Parts& p, const std::vector<std::string>& parts) {
    const std::string path = Write(p);
    std::vector<std::string> with_file = parts;
    with_file.push_back("world.yaml");
    return ThrowsWith<ConfigError>([&] { LoadWorld(path); }, with_file);
  }
  TempDir dir_;
};

TEST_F(BadWorld, TheBaseWorldLoads) {
  const World w = LoadWorld(Write(Parts{}));
  EXPECT_EQ(w.psls.size(), 1u);
  EXPECT_EQ(w.people[1].week[0].size(), 0u);
  EXPECT_EQ(w.calls[0].to, 1);
  EXPECT_EQ(w.day_start_s, 9 * 3600.0);
  // Defaults: sensing diagonal 0.8, radius 0.25, all six office contexts.
  EXPECT_DOUBLE_EQ(w.robot.sensing[0][0], 0.8);
  EXPECT_EQ(w.robot.radius_m, 0.25);
  EXPECT_EQ(w.labels.size(), 6);
  ExpectServePosesValid(w);
}

TEST_F(BadWorld, UnknownKeys) {
  Parts p;
  p.top += "stepp_s: 30\n";
  EXPECT_TRUE(Rejects(p, {"stepp_s", "unknown key"}));
  p = Parts{};
  p.robot += "  speed: 1.0\n";
  EXPECT_TRUE(Rejects(p, {"robot.speed", "unknown key"}));
  p = Parts{};
  p.psls = "  - {name: P, pose: [3.0, 3.0, 0.0], side: [left]}\n";
  EXPECT_TRUE(Rejects(p, {"psls[0].side", "unknown key"}));
  p = Parts{};
  p.people =
      "  - name: ann\n    weekly:\n      weekdays:\n"
      "        - {from: \"09:00\", to: \"12:00\", psl: P, contexts: {neutral: 1}, x: 1}\n"
      "  - name: bo\n";
  EXPECT_TRUE(Rejects(p, {"weekdays[0].x", "unknown key"}));
}

TEST_F(BadWorld, PslInAWallOrUnreachable) {
  const std::string p_psl = "  - {name: P, pose: [3.0, 3.0, 0.0]}\n";
  Parts p;
  p.psls = p_psl + "  - {name: desk9, pose: [7.05, 4.0, 0.0]}\n";  // in the box's wall
  EXPECT_TRUE(Rejects(p, {"psls[1].pose", "desk9", "inside a wall"}));
  // Inside the closed box: the nearest reachable cells are outside it, behind its wall.
  p.psls = p_psl + "  - {name: pocket, pose: [8.0, 4.0, 0.0]}\n";
  EXPECT_TRUE(Rejects(p, {"psls[1].pose", "pocket", "unreachable", "line of sight"}));
  p.psls = p_psl + "  - {name: out, pose: [12.0, 4.0, 0.0]}\n";
  EXPECT_TRUE(Rejects(p, {"psls[1].pose", "out", "outside the map"}));
  // Facing -y just beside the box: the left (+x) side is the box's wall, and the nearest
  // traversable cell is right at the person.
  p.psls = p_psl + "  - {name: boxside, pose: [6.5, 4.0, -1.5708], sides: [left]}\n";
  EXPECT_TRUE(Rejects(p, {"psls[1].pose", "boxside", "left", "too close"}));
  // ... the right side is fine.
  p.psls = p_psl + "  - {name: boxside, pose: [6.5, 4.0, -1.5708], sides: [right]}\n";
  EXPECT_EQ(LoadWorld(Write(p)).psls[1].serve_poses.size(), 1u);
  // A serve point 9 m to the left, far outside the room: no traversable cell within 1 m of it.
  p.psls = p_psl + "  - {name: far, pose: [1.0, 3.0, 0.0], sides: [left], serve_distance_m: 9}\n";
  EXPECT_TRUE(Rejects(p, {"psls[1].pose", "far", "no serve pose on the left side"}));
}

TEST_F(BadWorld, ServicePointInAWallOrUnreachable) {
  Parts p;
  p.service_points = "  - {name: K, pose: [0.05, 1.0, 0.0]}\n";
  EXPECT_TRUE(Rejects(p, {"service_points[0].pose", "'K'", "not traversable"}));
  p.service_points = "  - {name: K, pose: [8.0, 4.0, 0.0]}\n";
  EXPECT_TRUE(Rejects(p, {"service_points[0].pose", "'K'", "unreachable"}));
  p.service_points = "  - {name: P, pose: [5.0, 1.0, 0.0]}\n";
  EXPECT_TRUE(Rejects(p, {"service_points[0].name", "duplicate"}));
}

TEST_F(BadWorld, RobotStartInAWall) {
  Parts p;
  p.robot = "  start: [0.05, 0.05, 0.0]\n";
  EXPECT_TRUE(Rejects(p, {"robot.start", "not traversable"}));
  p.robot = "  speed_m_s: 1\n";
  EXPECT_TRUE(Rejects(p, {"robot.start", "missing"}));
}

TEST_F(BadWorld, Sides) {
  Parts p;
  p.psls = "  - {name: P, pose: [3.0, 3.0, 0.0], sides: [behind]}\n";
  EXPECT_TRUE(Rejects(p, {"psls[0].sides", "left or right", "behind"}));
  p.psls = "  - {name: P, pose: [3.0, 3.0, 0.0], sides: []}\n";
  EXPECT_TRUE(Rejects(p, {"psls[0].sides", "at least one"}));
  p.psls = "  - {name: P, pose: [3.0, 3.0, 0.0], sides: [left, left]}\n";
  EXPECT_TRUE(Rejects(p, {"psls[0].sides", "twice"}));
}

TEST_F(BadWorld, Blocks) {
  const std::string head = "  - name: ann\n    weekly:\n";
  auto with = [&](const std::string& weekly) {
    Parts p;
    p.people = head + weekly;
    return p;
  };
  EXPECT_TRUE(Rejects(
      with("      mon:\n        - {from: \"09:00\", to: \"10:00\", psl: Q, contexts: {neutral: "
           "1}}\n"),
      {"weekly.mon[0].psl", "unknown PSL 'Q'"}));
  EXPECT_TRUE(Rejects(
      with("      mon:\n        - {from: \"10:00\", to: \"10:00\", psl: P, contexts: {neutral: "
           "1}}\n"),
      {"weekly.mon[0].to", "must be after"}));
  EXPECT_TRUE(Rejects(with("      weekdays:\n"
                           "        - {from: \"09:00\", to: \"12:00\", psl: P, contexts: "
                           "{neutral: 1}}\n"
                           "      wed:\n"
                           "        - {from: \"11:30\", to: \"13:00\", psl: P, contexts: "
                           "{neutral: 1}}\n"),
                      {"people[0].weekly", "overlapping", "wed", "09:00-12:00", "11:30-13:00"}));
  EXPECT_TRUE(
      Rejects(with("      monday:\n        - {from: \"09:00\", to: \"10:00\", psl: P, contexts: "
                   "{neutral: 1}}\n"),
              {"weekly.monday", "unknown day"}));
  EXPECT_TRUE(Rejects(
      with("      mon:\n        - {from: \"25:00\", to: \"26:00\", psl: P, contexts: {neutral: "
           "1}}\n"),
      {"weekly.mon[0].from", "outside the day"}));
  EXPECT_TRUE(Rejects(
      with("      mon:\n        - {from: \"9h\", to: \"10:00\", psl: P, contexts: {neutral: "
           "1}}\n"),
      {"weekly.mon[0].from", "expected a time"}));
  EXPECT_TRUE(Rejects(
      with("      mon:\n        - {from: \"09:00\", to: \"10:00\", psl: P, contexts: {neutral: "
           "0.5, tired: 0.4}}\n"),
      {"weekly.mon[0].contexts", "sum to 0.9"}));
  EXPECT_TRUE(Rejects(
      with("      mon:\n        - {from: \"09:00\", to: \"10:00\", psl: P, contexts: {neutral: "
           "1.5, tired: -0.5}}\n"),
      {"contexts.tired", ">= 0"}));
  EXPECT_TRUE(Rejects(
      with("      mon:\n        - {from: \"09:00\", to: \"10:00\", psl: P, contexts: {bored: "
           "1}}\n"),
      {"contexts.bored", "unknown context"}));
  EXPECT_TRUE(Rejects(with("      mon:\n        - {from: \"09:00\", to: \"10:00\", psl: P}\n"),
                      {"weekly.mon[0].contexts", "missing"}));
  Parts p;
  p.people = "  - name: ann\n    jitter_min: -1\n";
  EXPECT_TRUE(Rejects(p, {"people[0].jitter_min", ">= 0"}));
  p.people = "  - name: ann\n    absent_day_probability: 1.5\n";
  EXPECT_TRUE(Rejects(p, {"people[0].absent_day_probability", "[0, 1]"}));
  p.people = "  - name: ann\n  - name: ann\n";
  EXPECT_TRUE(Rejects(p, {"people[1].name", "duplicate"}));
}

TEST_F(BadWorld, Calls) {
  Parts p;
  p.calls = "  - {day: 0, time: \"10:00\", caller: zed, task: deliver_document}\n";
  EXPECT_TRUE(Rejects(p, {"calls[0].caller", "unknown person 'zed'"}));
  p.calls = "  - {day: 0, time: \"10:00\", caller: ann, task: deliver_document, to: zed}\n";
  EXPECT_TRUE(Rejects(p, {"calls[0].to", "unknown person 'zed'"}));
  p.calls = "  - {day: 0, time: \"10:00\", caller: ann, task: make_tea}\n";
  EXPECT_TRUE(Rejects(p, {"calls[0].task", "unknown task 'make_tea'", "serve_coffee"}));
  p.calls = "  - {day: 0, time: \"10:00\", caller: ann, task: serve_coffee, priority: urgent}\n";
  EXPECT_TRUE(Rejects(p, {"calls[0].priority", "urgent"}));
  p.calls = "  - {day: -1, time: \"10:00\", caller: ann, task: serve_coffee}\n";
  EXPECT_TRUE(Rejects(p, {"calls[0].day", ">= 0"}));
  // Times as seconds; calls sorted by (day, time).
  p.calls =
      "  - {day: 2, time: 36000, caller: ann, task: serve_coffee}\n"
      "  - {day: 1, time: \"16:30\", caller: bo, task: serve_coffee, priority: emergent}\n";
  const World w = LoadWorld(Write(p));
  ASSERT_EQ(w.calls.size(), 2u);
  EXPECT_EQ(w.calls[0].day, 1);
  EXPECT_EQ(w.calls[0].time_s, 16.5 * 3600);
  EXPECT_EQ(w.calls[0].to, -1);
  EXPECT_EQ(w.calls[1].time_s, 36000.0);
}

TEST_F(BadWorld, Sensing) {
  Parts p;
  p.robot = "  start: [1.0, 1.0, 0.0]\n  sensing: {matrix: [[1, 0], [0, 1]]}\n";
  EXPECT_TRUE(Rejects(p, {"robot.sensing.matrix", "needs 6 rows"}));
  p.top += "labels: [a, b]\n";
  p.people = "  - name: ann\n  - name: bo\n";
  p.robot = "  start: [1.0, 1.0, 0.0]\n  sensing: {matrix: [[1, 0], [0.5, 0.4]]}\n";
  EXPECT_TRUE(Rejects(p, {"robot.sensing.matrix", "row 1", "sums to 0.9"}));
  p.robot = "  start: [1.0, 1.0, 0.0]\n  sensing: {matrix: [[1, 0], [0, 1, 0]]}\n";
  EXPECT_TRUE(Rejects(p, {"robot.sensing.matrix", "row 1 needs 2"}));
  p.robot = "  start: [1.0, 1.0, 0.0]\n  sensing: {diagonal: 0.8, matrix: [[1, 0], [0, 1]]}\n";
  EXPECT_TRUE(Rejects(p, {"robot.sensing", "exactly one"}));
  p.robot = "  start: [1.0, 1.0, 0.0]\n  sensing: 1.2\n";
  EXPECT_TRUE(Rejects(p, {"robot.sensing", "[0, 1]"}));
  p.robot = "  start: [1.0, 1.0, 0.0]\n  sensing: 0.9\n";
  World w = LoadWorld(Write(p));
  ASSERT_EQ(w.robot.sensing.size(), 2u);
  EXPECT_DOUBLE_EQ(w.robot.sensing[0][0], 0.9);
  EXPECT_DOUBLE_EQ(w.robot.sensing[0][1], 0.1);
  EXPECT_DOUBLE_EQ(w.robot.sensing[1][0], 0.1);
  EXPECT_DOUBLE_EQ(w.robot.sensing[1][1], 0.9);
  p.robot = "  start: [1.0, 1.0, 0.0]\n  sensing: {matrix: [[0.7, 0.3], [0.2, 0.8]]}\n";
  w = LoadWorld(Write(p));
  EXPECT_EQ(w.robot.sensing, (std::vector<std::vector<double>>{{0.7, 0.3}, {0.2, 0.8}}));
}

TEST_F(BadWorld, SenseInterval) {
  Parts p;
  EXPECT_EQ(LoadWorld(Write(p)).robot.sense_interval_s, 0.0);  // only at the ticks
  p.robot = "  start: [1.0, 1.0, 0.0]\n  sense_interval_s: -1\n";
  EXPECT_TRUE(Rejects(p, {"robot.sense_interval_s", "must be >= 0", "-1"}));
  p.robot = "  start: [1.0, 1.0, 0.0]\n  sense_interval_s: .nan\n";
  EXPECT_TRUE(Rejects(p, {"robot.sense_interval_s"}));
  p.robot = "  start: [1.0, 1.0, 0.0]\n  sense_interval_s: 2.5\n";
  EXPECT_EQ(LoadWorld(Write(p)).robot.sense_interval_s, 2.5);
}

TEST_F(BadWorld, MissingFiles) {
  EXPECT_TRUE(ThrowsWith<IoError>([&] { LoadWorld(dir_.File("nope.yaml")); }, {"nope.yaml"}));
  Parts p;
  p.top = "map: absent.yaml\n";
  const std::string path = Write(p);
  EXPECT_TRUE(ThrowsWith<IoError>([&] { LoadWorld(path); }, {"world.yaml", "absent.yaml"}));
}

TEST_F(BadWorld, HsmDataPrefixExpandsTheEnvironment) {
  Parts p;
  p.top = "map: $HSM_DATA/room.yaml\n";
  const std::string path = Write(p);
  const char* old = std::getenv("HSM_DATA");
  const std::string saved = old ? old : "";
  ::setenv("HSM_DATA", dir_.path().c_str(), 1);
  const World w = LoadWorld(path);
  EXPECT_EQ(w.map_yaml, dir_.File("room.yaml"));
  ::setenv("HSM_DATA", (dir_.path() + "/elsewhere").c_str(), 1);
  EXPECT_TRUE(ThrowsWith<IoError>([&] { LoadWorld(path); }, {"elsewhere/room.yaml", "HSM_DATA"}));
  if (old) {
    ::setenv("HSM_DATA", saved.c_str(), 1);
  } else {
    ::unsetenv("HSM_DATA");
  }
}

// ---- SampleDay.

TEST(SampleDay, DeterministicPerSeedAndDay) {
  const World w = LoadWorld(WorldsDir() + "/drawn-office/world.yaml");
  auto same = [](const std::vector<PersonDay>& a, const std::vector<PersonDay>& b) {
    if (a.size() != b.size()) return false;
    for (size_t i = 0; i < a.size(); ++i) {
      if (a[i].absent != b[i].absent || a[i].segments.size() != b[i].segments.size()) return false;
      for (size_t j = 0; j < a[i].segments.size(); ++j) {
        const Segment &x = a[i].segments[j], &y = b[i].segments[j];
        if (x.from_s != y.from_s || x.to_s != y.to_s || x.psl != y.psl || x.context != y.context)
          return false;
      }
    }
    return true;
  };
  const auto d3 = SampleDay(w, 3, 42);
  SampleDay(w, 2, 42);
  EXPECT_TRUE(same(d3, SampleDay(w, 3, 42)));
  EXPECT_FALSE(same(d3, SampleDay(w, 3, 43)));
  EXPECT_FALSE(same(d3, SampleDay(w, 10, 42)));  // also a Thursday, another day
  // Sorted, non-overlapping, positive lengths.
  for (const PersonDay& pd : d3)
    for (size_t j = 0; j < pd.segments.size(); ++j) {
      EXPECT_LT(pd.segments[j].from_s, pd.segments[j].to_s);
      if (j > 0) {
        EXPECT_LE(pd.segments[j - 1].to_s, pd.segments[j].from_s);
      }
    }
}

TEST(SampleDay, ThesisJitterAndSharedEdges) {
  const World w = LoadWorld(WorldsDir() + "/thesis-4.3/world.yaml");
  const int manager = *w.FindPerson("manager");
  double sum = 0, sum2 = 0;
  int n = 0;
  for (int day = 0; day < 700; ++day) {
    const auto days = SampleDay(w, day, 7);
    const PersonDay& pd = days[manager];
    EXPECT_FALSE(pd.absent);
    if (day % 7 >= 5) {
      EXPECT_TRUE(pd.segments.empty());
      continue;
    }
    ASSERT_EQ(pd.segments.size(), 3u);
    // Touching blocks share their jittered edge: no gap, no overlap.
    EXPECT_EQ(pd.segments[0].to_s, pd.segments[1].from_s);
    EXPECT_EQ(pd.segments[1].to_s, pd.segments[2].from_s);
    EXPECT_EQ(pd.segments[0].context, w.labels.Index("concentrating"));
    EXPECT_EQ(pd.segments[2].context, w.labels.Index("relaxed"));
    const double e = pd.segments[1].from_s - (13 * 3600 + 1200);
    sum += e;
    sum2 += e * e;
    ++n;
  }
  ASSERT_EQ(n, 500);
  const double mean = sum / n, sd = std::sqrt(sum2 / n - mean * mean);
  EXPECT_NEAR(mean, 0.0, 10.0);  // 60 s / sqrt(500) = 2.7 s standard error
  EXPECT_NEAR(sd, 60.0, 8.0);
}

TEST(SampleDay, AbsenceContextsClippingAndAt) {
  TempDir dir;
  std::vector<int8_t> cells(100 * 100, grid::OccupancyGrid::kFree);
  grid::SaveOccupancyGrid(grid::OccupancyGrid(100, 100, 0.05, {}, cells), dir.File("m.yaml"));
  const std::string path = dir.Write(
      "w.yaml",
      "map: m.yaml\npsls:\n  - {name: P, pose: [2.5, 2.5, 0]}\n  - {name: Q, pose: [1.5, 1.5, "
      "0]}\n"
      "people:\n"
      "  - name: away\n    absent_day_probability: 0.3\n    weekly:\n      daily:\n"
      "        - {from: \"09:00\", to: \"10:00\", psl: P, contexts: {relaxed: 0.8, tired: 0.2}}\n"
      "  - name: wild\n    jitter_min: 60\n    weekly:\n      daily:\n"
      "        - {from: \"09:00\", to: \"09:20\", psl: P, contexts: {neutral: 1}}\n"
      "        - {from: \"09:20\", to: \"09:40\", psl: Q, contexts: {social: 1}}\n"
      "        - {from: \"10:00\", to: \"10:10\", psl: P, contexts: {tired: 1}}\n"
      "robot:\n  start: [0.5, 0.5, 0]\n");
  const World w = LoadWorld(path);
  int absent = 0, relaxed = 0, present = 0;
  const int kDays = 2000;
  for (int day = 0; day < kDays; ++day) {
    const auto days = SampleDay(w, day, 1);
    if (days[0].absent) {
      ++absent;
      EXPECT_TRUE(days[0].segments.empty());
      EXPECT_FALSE(days[0].At(9.5 * 3600).has_value());
    } else {
      ++present;
      relaxed += days[0].segments.at(0).context == w.labels.Index("relaxed");
      const auto s = days[0].At(9.5 * 3600);  // no jitter: exactly the block
      ASSERT_TRUE(s.has_value());
      EXPECT_EQ(s->psl, 0);
      EXPECT_FALSE(days[0].At(10 * 3600).has_value());  // [from, to)
      EXPECT_TRUE(days[0].At(9 * 3600).has_value());
    }
    // Jitter of 60 min on 10..20-minute blocks: clipped, still ordered with positive lengths.
    const auto& seg = days[1].segments;
    ASSERT_EQ(seg.size(), 3u);
    EXPECT_EQ(seg[0].to_s, seg[1].from_s);
    for (size_t j = 0; j < 3; ++j) EXPECT_GT(seg[j].to_s - seg[j].from_s, 0.0);
    EXPECT_LT(seg[1].to_s, seg[2].from_s);  // the gap of 20 minutes keeps >= 10 % of itself
  }
  EXPECT_NEAR(absent / double(kDays), 0.3, 0.035);  // binomial sd 0.010
  EXPECT_NEAR(relaxed / double(present), 0.8, 0.035);
}

}  // namespace
}  // namespace hsm::sim
