#pragma once
// Human detection in depth images (thesis §4.1.2.2, Fig. 4-4), and tracking across frames:
//   1. background subtraction: pixels farther than depth_cut_m (2 m) are dropped;
//   2. back-projection to points in the floor frame (camera intrinsics, height, pitch, roll);
//   3. a horizontal scan plane slice_m thick (1 cm) from scan_top_m (1.8 m) down to
//      scan_bottom_m (1.0 m) above the floor: the first slice holding at least
//      min_slice_points unassigned points is a head height h; the points within h +- epsilon_m
//      seed a connected-component growth (8-neighbour pixels whose points are closer than
//      neighbour_m) to the whole body; each component is one hypothesis, rejected when smaller
//      than min_body_points or (with a colour image and skin_ratio_min > 0) when the share of
//      skin-coloured pixels in its upper fifth is below skin_ratio_min. The scan then goes on
//      below h with the remaining points, so several people are found.
// Frames: floor frame x forward (the camera's heading), y left, z up, metres, origin on the floor
// under the camera.
#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <vector>

#include "hsm/core/config.h"
#include "hsm/io/rgbd_sequence.h"

namespace hsm::perception {

struct HumanDetectionOptions {
  double depth_cut_m = 2.0;    // farther pixels are background
  double floor_cut_m = 0.05;   // points lower than this are floor, never part of a body
  double scan_top_m = 1.8;     // the scan plane's start, above the floor
  double scan_bottom_m = 1.0;  // ... and end
  double slice_m = 0.01;       // scan plane thickness (and step)
  int min_slice_points = 40;   // points in a slice that make a head hypothesis
  double epsilon_m = 0.05;     // seed band h +- epsilon
  double neighbour_m = 0.06;   // connected-component gate between neighbouring pixels' points
  int min_body_points = 1500;  // smaller components are rejected
  double skin_ratio_min = 0;   // 0: no skin check
  void Check() const;          // ConfigError naming detection.<key>
};
void ReadHumanDetectionOptions(const Config& c, HumanDetectionOptions* o);

struct HumanDetection {
  cv::Rect box;                                        // pixels
  cv::Mat mask;                                        // CV_8UC1, frame size, 255 on the body
  int points = 0;                                      // body pixels
  Eigen::Vector3d head = Eigen::Vector3d::Zero();      // floor frame: the seed band's centroid
  Eigen::Vector2d floor_xy = Eigen::Vector2d::Zero();  // floor frame: the body's centroid
  double head_height_m = 0;                            // h of the slice that started it
  double skin_ratio = -1;                              // -1: not checked
};

// Detections of one frame, in the order their heads were found (highest first).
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
