#pragma once
// Planes of an organised point cloud and the large structures they are (thesis §2.3.2: "plane
// fitting with rules for large structures such as desks and cubicles"): PCL's organised
// multi-plane segmentation (integral-image normals, then connected regions of similar normals
// and plane offsets, refined), each plane then named by rules on its geometry.
//
// "Up": the camera's tilt is not given (an organised cloud is in the camera's optical frame: x
// right, y down, z forward). Up is taken from the largest plane whose normal, pointing to the
// camera's side, lies within max_up_tilt_deg of the optical frame's -y (a camera held roughly
// level, looking ahead or down): a surface below the camera faces up, while a wall ahead of a
// camera looking down, or a ceiling, faces down. With no such plane, up stays -y.
//
// Rules, with heights measured along up from the floor when there is one, else from the camera
// (then heights are negative):
//   horizontal  normal within horizontal_tol_deg of up;
//   vertical    normal within vertical_tol_deg of perpendicular to up;
//   floor       the lowest horizontal plane, when it lies at least min_floor_drop_m below the
//               camera (a robot's or a person's camera is 1 m up or more; a tabletop seen from
//               above lies closer);
//   table       a horizontal plane (not the floor) of at least min_table_area_m2 whose height
//               above the floor is within [table_min_height_m, table_max_height_m] (desks,
//               tables, counters), or, with no floor in view, the largest horizontal plane below
//               the camera (a tabletop seen from above: the supporting surface);
//               A desk under clutter shows too little of its top for a plane: the up-facing
//               points at table heights that no floor or table plane holds, binned in 5 cm
//               cells across and 4 cm in height, make a table where touching cells of two
//               points or more cover min_table_area_m2 across (Plane::cluttered);
//   wall        a vertical plane of at least min_wall_area_m2;
//   other       the rest (shelves, seats, boxes' faces...).
// The thresholds follow furniture standards (EN 527 desks 0.62-0.85 m; counters to 1.1 m), not
// a data set.
#include <Eigen/Core>
#include <string>
#include <string_view>
#include <vector>

#include "hsm/core/config.h"
#include "hsm/core/json.h"
#include "hsm/io/pcd.h"

namespace hsm::perception {

enum class PlaneKind { kFloor, kWall, kTable, kOther };
std::string_view PlaneKindName(PlaneKind k);  // "floor", "wall", "table", "other"

struct PlaneOptions {
  // Segmentation (PCL). Thresholds that depend on the sensor's noise grow with range as it does
  // (a depth camera's error grows with the square of range).
  int min_inliers = 1000;              // points of a plane (> 0)
  double angular_threshold_deg = 5.0;  // neighbouring normals of one plane differ by less (> 0)
  // Offsets of one plane's points differ by less than this times z^2 (z in metres: 2 cm at 1 m,
  // 50 cm at 5 m; PCL's depth-dependent rule), and coplanar regions cut apart by objects merge
  // under the same bound (> 0).
  double distance_threshold_m = 0.02;
  double max_depth_change_m = 0.02;   // normal estimation: larger steps are edges (PCL's factor)
  double normal_smoothing_px = 10.0;  // normal estimation window, pixels (> 0)
  // Largest curvature (the smallest eigenvalue's share of a region's scatter) of a plane: PCL's
  // 0.001 suits near, clean surfaces; a Kinect's walls at 4-5 m reach 0.01-0.05 (> 0).
  double max_curvature = 0.05;
  // Rules.
  double max_up_tilt_deg = 60;      // the up plane's normal from the optical -y, at most
  double horizontal_tol_deg = 15;   // normal from up, at most
  double vertical_tol_deg = 15;     // normal from perpendicular to up, at most
  double min_floor_drop_m = 1.0;    // a floor lies at least this far below the camera
  double table_min_height_m = 0.4;  // table / desk surfaces above the floor
  double table_max_height_m = 1.1;
  double min_table_area_m2 = 0.1;
  double min_wall_area_m2 = 0.5;
  void Check() const;  // ConfigError naming planes.<key>
  Json ToJson() const;
};
// Reads a config's planes section (absent keys keep their defaults).
void ReadPlaneOptions(const Config& c, PlaneOptions* o);

struct Plane {
  PlaneKind kind = PlaneKind::kOther;
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();  // unit, pointing to the camera's side
  double offset = 0;                                 // n . x + offset = 0 for the plane's points x
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  double height_m = 0;  // the centroid above the floor (or the camera), along up
  double area_m2 = 0;  // its points' area: sum of (z / f)^2 / cos(incidence); cluttered: its cells'

  Eigen::Vector2d extent_m = Eigen::Vector2d::Zero();  // the two principal extents in the plane
  std::vector<int> inliers;                            // point indices (row * width + column)
  // A table found from the up-facing points at one height (a desk under clutter), not fitted
  // as a plane by the segmentation.
  bool cluttered = false;
};

struct PlaneSegmentation {
  std::vector<Plane> planes;  // largest first
  Eigen::Vector3d up = Eigen::Vector3d(0, -1, 0);
  bool up_from_plane = false;  // up came from a horizontal plane (else the default -y)
  bool floor = false;          // a floor was found (heights are above it)
  int table = -1;              // index of the table plane of the largest area, -1 none
};

// Per pixel of an organised cloud: the surface normal from the neighbours k pixels away on either
// side (k = max(2, round(3 z)): the baseline grows with range as the depth noise does per metre
// of baseline), oriented along `up`; zero where a neighbour is missing or a depth step lies
// between (neighbours further apart than a surface seen at 10 degrees from grazing puts them).
// With `only`, just at its points (zero elsewhere).
std::vector<Eigen::Vector3f> SurfaceNormals(const io::PointCloud& cloud, const Eigen::Vector3d& up,
                                            double focal_px,
                                            const std::vector<int>* only = nullptr);

// Planes of an organised cloud (DataError when it is not organised or has no valid point);
// focal_px: the camera's focal length in pixels (for areas).
PlaneSegmentation SegmentPlanes(const io::PointCloud& cloud, const PlaneOptions& o,
                                double focal_px = 525.0);

}  // namespace hsm::perception
