#pragma once
// The simulated office of `hsm simulate` / `hsm plan` (thesis §4.2.1, §4.3): a world file (YAML)
// with an occupancy map, people staying locations (PSLs), service points, people with weekly
// schedules of contexts per PSL, scripted calls, and the robot.
//
// World file (every key below; unknown keys are errors; times "HH:MM" or seconds since midnight):
//
//   labels: [concentrating, tired, relaxed, napping, social, neutral]   # optional, default these
//   map: office.yaml                 # ROS map_server YAML, relative to the world file; a
//                                    # leading `$HSM_DATA/` is the HSM_DATA environment variable
//                                    # (default ../shared/data, relative to the working folder)
//   day: {start: "13:00", end: "14:00"}   # the simulated part of every day
//   step_s: 60                       # simulation tick, seconds
//   psls:                            # people staying locations
//     - {name: A, pose: [x, y, theta], sides: [left, right], serve_distance_m: 0.7}
//   service_points:
//     - {name: K, pose: [x, y, theta], items: [coffee, snacks]}
//   people:
//     - name: manager
//       jitter_min: 2                # std. dev. of block edges, minutes (>= 0)
//       absent_day_probability: 0.0  # a whole day away, [0, 1]
//       weekly:                      # day-of-week keys: mon..sun, or weekdays / weekend / daily
//         weekdays:
//           - {from: "13:00", to: "13:20", psl: A, contexts: {concentrating: 1.0}}
//           - {from: "13:40", to: "14:00", psl: A, contexts: {relaxed: 0.8, tired: 0.2}}
//   calls:                           # scripted calls for service (passive mode serves them)
//     - {day: 1, time: "13:00", caller: manager, task: deliver_document, to: boss,
//        priority: normal}
//   call_rate_per_hour: 0.0          # random calls: each present person calls at this rate
//   robot:
//     start: [x, y, theta]
//     speed_m_s: 0.5
//     radius_m: 0.25                 # for the inflated map of the path planner
//     fov_rad: 1.2
//     range_m: 5.0
//     sense_interval_s: 0            # camera observations while driving, every this many
//                                    # seconds (0: only at the ticks, step_s apart)
//     sensing: 0.8 | {diagonal: 0.8} | {matrix: [[...K...], ...]}   # P(observed | true), rows
//                                    # (default diagonal 0.8; off-diagonal (1 - d) / (K - 1))
//
// Checks (ConfigError naming file and key unless said otherwise): a PSL or service point inside
// a wall or unreachable from the robot's start on the inflated map; sides other than left/right
// or none; a schedule block whose PSL is unknown, whose `to` is not after `from`, or that
// overlaps another block of the same person on the same day; context probabilities that are
// negative or do not sum to 1 (within 1e-6); unknown contexts, people, tasks; a sensing matrix
// of the wrong size or rows not summing to 1. Blocks outside the simulated day are allowed
// (they simply never show).
//
// Details of LoadWorld: `sides` defaults to [left, right]. A serve pose is the point
// serve_distance_m to the person's left / right (perpendicular to the heading), snapped with
// PathPlanner::NearestFree within 1 m to a traversable cell reachable from the robot's start; it
// is a ConfigError naming the PSL and side when there is none, when the snapped pose has no line
// of sight to the person, or when it lies closer than serve_distance_m / 2 to the person (no room
// on that side). A PSL's own point must be a free cell of the map (a person is not in a wall); a
// service point must be traversable and reachable. PSL and service point names share one
// namespace. Tasks are those of planning::BehaviourTable::Thesis(). Calls are sorted by (day,
// time). Day keys add up (weekdays + wed gives Wednesday both lists; an overlap is an error).
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "hsm/core/distribution.h"
#include "hsm/core/labels.h"
#include "hsm/geometry/pose.h"
#include "hsm/grid/occupancy_grid.h"

namespace hsm::sim {

enum class ServeSide { kLeft, kRight };  // the person's left / right; never from behind

struct Psl {
  std::string name;
  geometry::Pose2 pose;           // where the person is, facing theta (map frame)
  std::vector<ServeSide> sides;   // allowed sides, non-empty
  double serve_distance_m = 0.7;  // the robot stops this far to the allowed side
  // The robot's serving poses, one per allowed side (computed by LoadWorld, snapped to the
  // nearest traversable cell of the inflated map, facing the person).
  std::vector<geometry::Pose2> serve_poses;
};

struct ServicePoint {
  std::string name;
  geometry::Pose2 pose;            // where the robot stands to fetch
  std::vector<std::string> items;  // e.g. coffee, snacks
};

struct ScheduleBlock {
  double from_s = 0, to_s = 0;  // seconds since midnight, from < to
  int psl = -1;                 // index into World::psls
  Distribution contexts;        // P(context) of the block (label-set order), sums to 1
};

struct Person {
  std::string name;
  std::array<std::vector<ScheduleBlock>, 7> week;  // Monday = 0 .. Sunday = 6, sorted by from_s
  double jitter_s = 0;                             // std. dev. of block edges, seconds
  double absent_day_probability = 0;
};

struct Call {
  int day = 0;        // 0-based simulated day
  double time_s = 0;  // seconds since midnight
  int caller = -1;    // index into World::people
  std::string task;   // a task of the behaviour table, e.g. deliver_document, serve_coffee
  int to = -1;        // receiver (deliveries), index into people; -1 = the caller
  std::string priority = "normal";  // normal | important | emergent
};

struct RobotSpec {
  geometry::Pose2 start;
  double speed_m_s = 0.5;
  double radius_m = 0.25;
  double fov_rad = 1.2;
  double range_m = 5.0;
  // Seconds between camera observations while the robot drives (0: only at the world's ticks,
  // step_s apart). Standing still, the robot observes at the ticks (and on arriving at a task's
  // target).
  double sense_interval_s = 0;
  std::vector<std::vector<double>> sensing;  // K x K, P(observed j | true i), rows sum to 1
};

struct World {
  std::string path;  // the world file
  LabelSet labels;
  std::string map_yaml;  // resolved path
  grid::OccupancyGrid map;
  double day_start_s = 0, day_end_s = 86400;  // simulated part of each day
  double step_s = 60;
  std::vector<Psl> psls;
  std::vector<ServicePoint> service_points;
  std::vector<Person> people;
  std::vector<Call> calls;
  double call_rate_per_hour = 0;
  RobotSpec robot;

  std::optional<int> FindPsl(const std::string& name) const;
  std::optional<int> FindPerson(const std::string& name) const;
  std::optional<int> FindServicePoint(const std::string& name) const;
};

// Loads and checks a world file (see above). IoError when a file is missing.
World LoadWorld(const std::string& yaml_path);

// One person's realised day: where they are and in which true context, minute by minute
// segments. Day d's weekday is d % 7 (day 0 is a Monday).
struct Segment {
  double from_s = 0, to_s = 0;  // seconds since midnight
  int psl = -1;
  int context = -1;  // index into the label set
};
struct PersonDay {
  bool absent = false;
  std::vector<Segment> segments;  // sorted, non-overlapping; outside them the person is away
  // The true context and PSL at time t (seconds since midnight); nullopt when away.
  std::optional<Segment> At(double t_s) const;
};

// Samples every person's day d: block edges jittered (N(0, jitter), clipped so blocks keep their
// order and a positive length), one context drawn per block from its distribution, the whole day
// absent with absent_day_probability. Deterministic in (seed, d): the same day is the same
// whatever other days were sampled.
// Details: each distinct edge time of the weekday's blocks is jittered once (two touching blocks
// keep touching), then clipped to within 45 % of the gap to its neighbouring edges and to
// [0, 24 h], so every block and gap keeps >= 10 % of its length. One Rng per (seed, day, person).
std::vector<PersonDay> SampleDay(const World& w, int day, uint64_t seed);

}  // namespace hsm::sim
