#pragma once
// Human detection in depth images (thesis §4.1.2.2, Fig. 4-4), and tracking across frames:
//   1. background subtraction: pixels farther than depth_cut_m (2 m) are dropped;
//   2. back-projection to points in the floor frame (camera intrinsics, height, pitch, roll);
//   3. a horizontal scan plane slice_m thick (1 cm) from scan_top_m (1.8 m) down to
//      scan_bottom_m (1.0 m) above the floor: the first slice holding at least
//      min_slice_points unassigned points is a head height h; the points within h +- epsilon_m
//      seed a connected-component growth (pixels within neighbour_px whose points are closer
//      than neighbour_m) to the whole body; each component is one hypothesis (components standing
//      on the same spot, or limbs beside a body, are merged into it: hsm's addition), rejected when
//      smaller than min_body_points or (with a colour image and skin_ratio_min > 0) when the share
//      of skin-coloured pixels in its upper fifth is below skin_ratio_min. The scan then goes on
//      below h with the remaining points, so several people are found.
// Range (hsm's addition): the thesis cuts at 2 m; hsm looks as far as the sensor (5 m), counts
// points by the surface they stand for and widens the growth gate with range (range_scaled),
// and rejects what is taller than a person above its seed or wider than a head at the top (the
// walls and cupboards that the 2 m cut used to remove), and what is narrower than a body seen in
// profile (slivers of furniture or of a person behind a nearer one).
// Speed (hsm's addition): with decimate > 1, steps 2-3 run on samples, every
// decimate-th pixel in u and v. Counts stay in full-resolution pixels (a sample stands for
// decimate^2 of them in min_slice_points, min_body_points and limb_max_share) and neighbour_px
// becomes ceil(neighbour_px / decimate) samples. A body's mask then holds its samples and every
// other pixel with depth (within the depth and floor cuts) whose point is within neighbour_m of a
// body sample at a corner of the pixel's grid cell (where bodies meet, of the nearest such
// sample's body), so masks, boxes and points are at full resolution. decimate 1 is the thesis'
// full-resolution scan.
// Frames: floor frame x forward (the camera's heading), y left, z up, metres, origin on the floor
// under the camera.
#include <Eigen/Core>
#include <cstdint>
#include <opencv2/core.hpp>
#include <vector>

#include "hsm/core/config.h"
#include "hsm/io/rgbd_sequence.h"

namespace hsm::perception {

struct HumanDetectionOptions {
  // Farther pixels are background: the depth sensor's range by default (hsm); the thesis cuts at
  // 2 m (with range_scaled false and the shape checks off: its detector exactly).
  double depth_cut_m = 5.0;
  double floor_cut_m = 0.05;   // points lower than this are floor, never part of a body
  double scan_top_m = 1.8;     // the scan plane's start, above the floor
  double scan_bottom_m = 1.0;  // ... and end
  double slice_m = 0.01;       // scan plane thickness (and step)
  int min_slice_points = 40;   // points in a slice that make a head hypothesis
  double epsilon_m = 0.05;     // seed band h +- epsilon
  double neighbour_m = 0.10;   // connected-component gate between neighbouring pixels' points
  // Pixels up to this far apart (Chebyshev) are neighbours: the growth bridges the one- or
  // two-pixel bands of missing depth the sensor leaves at an arm in front of the torso.
  int neighbour_px = 3;
  int min_body_points = 1500;  // smaller components are rejected
  // Components standing within merge_radius_m (floor distance) of a body found before are part
  // of it (a torso cut off from the head by an arm in front of it); one with fewer than
  // limb_max_share of that body's points within limb_radius_m whose box touches the body's
  // is a limb (an arm held out).
  double merge_radius_m = 0.3;
  double limb_radius_m = 0.7;  // an arm's reach
  double limb_max_share = 0.25;
  double skin_ratio_min = 0;  // 0: no skin check
  int decimate = 2;           // 1..4: scan and growth on every decimate-th pixel (Speed above)
  // Range scaling (hsm): the counts above (min_slice_points, min_body_points, limb_max_share) are
  // pixels of a surface at reference_range_m; a pixel at range z counts (z / reference)^2 of
  // them, i.e. counts measure surface area, so a far person's few pixels weigh what a near
  // person's many do. The growth gate neighbour_m (and the mask's) widens as max(1, z /
  // reference): neighbouring pixels lie farther apart and depth steps grow with range.
  bool range_scaled = true;
  double reference_range_m = 2.0;  // where counts are pixels and the gate is neighbour_m (> 0)
  // Shape checks (hsm; 0 = off), which a cut beyond the room's walls needs: a component with
  // points more than max_above_head_m above the slice that seeded it (a wall, a door, a shelf:
  // a person's head is the top of the body, raised hands aside) or whose seed band -- the head,
  // or each raised hand: parts apart by more than neighbour_m count apart -- spans more than
  // max_head_width_m on the floor (the top of a partition or a cupboard) is not a person.
  double max_above_head_m = 0.5;
  double max_head_width_m = 0.6;
  // A component narrower than min_body_width_m across the line of sight (its floor points'
  // extent perpendicular to the direction from the camera to its centroid) is not a whole
  // person: a body is at least its chest depth wide, seen in profile (about 0.2 m for a slim
  // adult); what is narrower is a sliver of furniture or of a person hidden behind another one
  // beside a nearer person (hsm; 0 = off).
  double min_body_width_m = 0.2;
  // Horizontal surfaces below the camera (table tops, seats, a seated person's lap) are kept out
  // of the growth, so that a desk in front of a person does not join the body (hsm).
  bool exclude_flat = true;
  void Check() const;  // ConfigError naming detection.<key>
  // The thesis' detector exactly: the 2 m cut, counts in pixels, no shape checks, flat surfaces
  // kept (the other fields at their defaults).
  static HumanDetectionOptions Thesis();
};
void ReadHumanDetectionOptions(const Config& c, HumanDetectionOptions* o);

struct HumanDetection {
  cv::Rect box;                                        // pixels
  cv::Mat mask;                                        // CV_8UC1, frame size, 255 on the body
  int points = 0;                                      // body pixels (of the mask)
  Eigen::Vector3d head = Eigen::Vector3d::Zero();      // floor frame: the seed band's centroid
  Eigen::Vector2d floor_xy = Eigen::Vector2d::Zero();  // floor frame: the body's centroid
  double head_height_m = 0;                            // h of the slice that started it
  double skin_ratio = -1;  // skin share of its upper fifth; -1: no colour image
  // The body's shape in the floor frame, metres, over every sample it owns (limbs merged in):
  double reach_m = 0;  // the largest horizontal distance of a point from floor_xy (arm extent)
  double width_m = 0;  // its extent across the line of sight (min_body_width_m's measure)
};

// The detector with its work buffers, reused from frame to frame (one per thread).
class HumanDetector {
 public:
  explicit HumanDetector(const HumanDetectionOptions& o = {});  // o.Check()
  const HumanDetectionOptions& options() const { return o_; }
  void set_options(const HumanDetectionOptions& o);  // o.Check()
  // Detections of one frame, in the order their heads were found (highest first). depth_m
  // CV_32FC1 metres of the camera's size; bgr CV_8UC3 of the same size or empty (no skin
  // check). DataError on bad inputs.
  std::vector<HumanDetection> Detect(const cv::Mat& depth_m, const cv::Mat& bgr,
                                     const io::CameraConfig& camera);

  struct Point {  // a sample's floor-frame point, metres
    float x, y, z;
  };

 private:
  // Fills each detection's reach_m and width_m from the samples it owns.
  void BodyShapes(std::vector<HumanDetection>* out) const;
  HumanDetectionOptions o_;
  // The sample grid, padded by the neighbourhood radius on every side (padding never free).
  int grid_w_ = 0, grid_h_ = 0, pad_ = 0;
  std::vector<Point> pts_;              // floor-frame point of each valid sample
  std::vector<uint8_t> free_;           // 1: a valid sample in no component yet
  std::vector<int> slice_;              // scan slice of a valid sample, -1 outside the scan
  std::vector<float> count_;            // free samples' weight per slice
  std::vector<float> weight_;           // per valid sample: full-resolution pixels it counts for
  std::vector<float> gate2_;            // per valid sample: its squared growth gate
  std::vector<std::vector<int>> bins_;  // valid samples by height (slice_m bins), raster order
  std::vector<uint16_t> owner_;         // 1 + the detection a sample belongs to, 0 none
  struct Body {
    int samples;             // its samples
    double weight;           // their weight (range-scaled pixels)
    int gu0, gv0, gu1, gv1;  // their box, grid coordinates
  };
  std::vector<Body> bodies_;  // per detection
  std::vector<int> offsets_, queue_, seeds_;
  std::vector<float> band_;  // the seed band's points along its axis (the head-width check)
  std::vector<float> col_[3], row_[3];  // back-projection: point = z (col + row) + (0, 0, h)
};

// Detections of one frame with a HumanDetector kept per thread (its buffers reused).
std::vector<HumanDetection> DetectHumans(const cv::Mat& depth_m, const cv::Mat& bgr,
                                         const io::CameraConfig& camera,
                                         const HumanDetectionOptions& o);

// Tracks over frames: each detection takes the nearest track (floor distance) within
// max_jump_m per second of elapsed time, else starts a track; tracks unseen for max_gap_s end.
// Speed |v| per track is the floor displacement over time, averaged exponentially over
// speed_window_s: E[|v|] of eq. 2.13.
struct TrackerOptions {
  double max_speed_m_s = 2.0;  // gate: farther than this per second is another person
  double gate_floor_m = 0.3;   // the gate is never smaller than this
  double max_gap_s = 1.0;
  double speed_window_s = 1.0;
  void Check() const;
};
// Reads the `tracking` section (max_speed_m_s, gate_floor_m, max_gap_s, speed_window_s).
void ReadTrackerOptions(const Config& c, TrackerOptions* o);
struct TrackedHuman {
  int track = 0;
  double speed_m_s = 0;  // E[|v|] so far (0 for a new track)
};
class HumanTracker {
 public:
  explicit HumanTracker(const TrackerOptions& o = {});
  // Assigns track ids to a frame's detections (time must increase).
  std::vector<TrackedHuman> Update(double t, const std::vector<HumanDetection>& detections);
  // Eq. 2.13: the mean of E[|v|] over the people of the last update (0 when none).
  double MeanSpeed() const { return mean_speed_; }

 private:
  struct Track {
    int id;
    Eigen::Vector2d xy;
    double t, speed;
    bool has_speed;
  };
  TrackerOptions o_;
  std::vector<Track> tracks_;
  int next_id_ = 1;
  double last_t_ = -1e300;
  double mean_speed_ = 0;
};

// Box IoU (0 when either is empty).
double BoxIou(const cv::Rect& a, const cv::Rect& b);

}  // namespace hsm::perception
