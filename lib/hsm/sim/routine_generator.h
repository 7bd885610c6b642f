#pragma once
// The embedded default data of hsm: a small drawn office (occupancy grid, desks, meeting room,
// kitchen, sofa), a few people's seeded weekday/weekend routines of office contexts over weeks,
// and a robot patrolling with a camera, observing people through a noisy posture classifier.
// Written as an ECAI-2016-format timeline per person and as one hsm observation log, so the demo
// runs with no external data.
#include <cstdint>
#include <string>
#include <vector>

#include "hsm/core/config.h"
#include "hsm/geometry/pose.h"
#include "hsm/grid/occupancy_grid.h"
#include "hsm/grid/places.h"
#include "hsm/io/timeline.h"

namespace hsm::sim {

// A rhythm planted into the office (for testing rhythm discovery): one more person, "r<i>",
// who is at `place` in `context` during the first `duty` of every cycle of `period_h` hours
// (counted from `phase_h`), weekends included, and for the rest of the cycle in context
// `otherwise` there, or outside when `otherwise` is empty.
struct PlantedRhythm {
  double period_h = 8;
  double duty = 0.5;
  double phase_h = 0;
  std::string place = "meeting_room";  // a place of the drawn office
  std::string context = "social";      // an office context
  std::string otherwise;               // an office context, or empty
};

struct OfficeRoutineOptions {
  int people = 4;                        // 1..8, one desk each
  int days = 28;                         // day 0 is a Monday
  double jitter_min = 10.0;              // std. dev. of routine block edges, minutes
  double absent_day_probability = 0.05;  // a person stays away for a whole working day
  double classifier_diagonal = 0.7;      // the simulated posture classifier's accuracy
  double robot_fov_rad = 1.6;            // camera horizontal field of view, radians (wide angle)
  double robot_range_m = 7.0;            // camera range, metres
  int robot_dwell_min = 2;               // minutes at each patrol waypoint
  std::vector<PlantedRhythm> rhythms;    // none by default
  uint64_t seed = 1;
  void Check() const;
};

// Reads OfficeRoutineOptions from a config section (keys: the field names above except seed);
// unknown keys are ConfigErrors after Finish().
void ReadOfficeRoutineOptions(const Config& c, OfficeRoutineOptions* o);

struct OfficeWorld {
  grid::OccupancyGrid map;
  std::vector<grid::Place> places;         // desk_0.., meeting_room, kitchen, sofa (with poses)
  std::vector<geometry::Pose2> waypoints;  // the robot's patrol, in order
};

// The drawn office: 24 m x 14 m at 0.05 m, four offices, a corridor, a meeting room, a kitchen
// with a sofa and an open-plan area.
OfficeWorld DrawOffice(int people);

// One timeline per person (then one per planted rhythm): activities = None (absent, no ground
// truth) + the six office contexts; locations = the world's places + "outside".
std::vector<io::Timeline> GenerateRoutines(const OfficeRoutineOptions& o, const OfficeWorld& w);

// Writes <dir>/office.yaml + office.pgm, places.yaml, observations.jsonl (the patrol log) and
// timelines/<person>/ folders. Returns the number of observation records.
long long WriteOfficeDataset(const OfficeRoutineOptions& o, const std::string& dir);

}  // namespace hsm::sim
