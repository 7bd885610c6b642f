#pragma once
// RGB-D sequences in the TUM RGB-D benchmark layout (Sturm et al. 2012), read and written:
//
//   <dir>/rgb.txt     "timestamp filename" per line (seconds, path relative to <dir>); lines
//   <dir>/depth.txt   starting with '#' and blank lines are comments
//   <dir>/rgb/*.png   8-bit colour (3 channels; 1-channel grey is read as grey, 4 drops alpha)
//   <dir>/depth/*.png 16-bit single channel, depth_scale units per metre (TUM: 5000), 0 = none
//   <dir>/camera.yaml optional, hsm's addition: the `camera:` section below, so a sequence
//                     written by hsm (e.g. `hsm render`) carries its intrinsics and pose
//
// Association as TUM's associate.py: all (rgb, depth) pairs closer than max_difference_s are
// taken greedily by increasing time difference, each image at most once; frames are then in
// rgb time order.
//
// A ROS 1 bag is the other source of the same frames (OpenRgbdBag): the depth and colour
// sensor_msgs/Image topics' messages take the place of the two lists, their header stamps the
// place of the timestamps, with the same association.
//
// The camera: pinhole intrinsics, the depth scale and the camera's pose above the floor (height
// of the optical centre, pitch down and roll) for back-projecting depth to floor coordinates.
#include <functional>
#include <memory>
#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <vector>

#include "hsm/core/config.h"
#include "hsm/core/json.h"
#include "hsm/io/pcd.h"
#include "hsm/io/rosbag.h"

namespace hsm::io {

struct CameraConfig {
  // Kinect v1 defaults (TUM's "ROS default" intrinsics).
  double fx = 525.0, fy = 525.0;   // focal lengths, pixels, > 0
  double cx = 319.5, cy = 239.5;   // principal point, pixels
  int width = 640, height = 480;   // image size, pixels, > 0
  double depth_scale = 5000;       // depth PNG units per metre, > 0
  double height_m = 1.0;           // optical centre above the floor, metres, > 0
  double pitch_deg = 0;            // downward tilt of the optical axis, degrees, (-90, 90)
  double roll_deg = 0;             // rotation about the optical axis, degrees, (-90, 90)
  double max_difference_s = 0.02;  // rgb / depth association window, seconds, > 0
  // ConfigError naming the `camera.<key>` at fault (zero or negative focal length, ...).
  void Check() const;
  Json ToJson() const;
};

// The `camera:` section of a config (keys = the field names above); Finish() on the caller.
void ReadCameraConfig(const Config& c, CameraConfig* out);
// <dir>/camera.yaml when it exists (its `camera:` section, every key checked), else `fallback`.
CameraConfig CameraConfigOfSequence(const std::string& dir, const CameraConfig& fallback = {});

struct RgbdFrame {
  double t_rgb = 0, t_depth = 0;              // seconds
  std::string rgb_path, depth_path;           // as listed, relative to the sequence folder
  long rgb_message = -1, depth_message = -1;  // a bag's: the messages' indices in their topics
  // "frame 12 (t 1305031102.175304)": how errors name the frame.
  std::string Name(size_t index) const;
};

struct RgbdSequence {
  std::string dir;  // the folder, or the bag file
  CameraConfig camera;
  std::vector<RgbdFrame> frames;         // associated, in rgb time order
  int rgb_listed = 0, depth_listed = 0;  // entries in rgb.txt / depth.txt (a bag's messages)
  int rgb_unmatched = 0, depth_unmatched = 0;
  // A bag's: the bag and its image topics (null for a folder).
  std::shared_ptr<const RosBag> bag;
  const BagTopic* rgb_topic = nullptr;
  const BagTopic* depth_topic = nullptr;
  std::vector<std::string> warnings;  // what the caller should tell (e.g. no camera info)
};

// Reads and associates rgb.txt and depth.txt. IoError for a missing list; DataError naming file
// and line for an unparsable line (not two fields, a timestamp that is not a finite number, an
// empty or absolute file name) or timestamps repeated within one list. No frames associated is a
// DataError too (the lists are empty or never within max_difference_s of each other).
RgbdSequence OpenRgbdSequence(const std::string& dir, const CameraConfig& camera);

// The topics of a bag's RGB-D sequence.
struct RgbdBagTopics {
  std::string depth, rgb;  // sensor_msgs/Image
  // sensor_msgs/CameraInfo; "" = the depth topic's sibling camera_info (its last path element
  // replaced: /camera/depth/image_raw -> /camera/depth/camera_info), "none" = none
  std::string camera_info;
};
// The camera_info topic beside an image topic.
std::string SiblingCameraInfoTopic(const std::string& image_topic);

// A bag's RGB-D sequence: the depth and colour topics' messages associated by their header
// stamps as the lists of a folder are (so messages recorded out of stamp order are taken in
// stamp order; a stamp repeated within a topic, or a zero stamp, is a DataError naming topic and
// messages). The intrinsics and image size come from the first message of the camera info
// topic; when the bag has no such topic (or it is "none") they are `camera`'s, with a warning
// in `warnings`; a camera info topic named explicitly must exist. The pose above the floor,
// max_difference_s and depth_scale (unused: a bag's encodings give the units) are `camera`'s.
// IoError for a missing file; DataError naming the bag for an unreadable bag, a missing topic
// (listing the bag's topics and types), a topic of another type, a camera info message without
// focal lengths, no frame associated.
RgbdSequence OpenRgbdBag(const std::string& path, const RgbdBagTopics& topics,
                         const CameraConfig& camera);

struct RgbdImages {
  cv::Mat rgb;          // CV_8UC3, BGR, camera.height x camera.width
  cv::Mat depth_m;      // CV_32FC1, metres; 0 where the sensor gave no depth
  int valid_depth = 0;  // pixels with depth > 0
};

// Loads frame `i`. DataError naming the frame and file: a missing or undecodable file, a depth
// PNG that is not 16-bit single channel (e.g. 8-bit), rgb and depth of different sizes or not the
// camera's size, a frame with no valid depth pixel. A bag's frame: the same checks, naming the
// bag, frame, topic and message index (an unreadable message, an encoding of rosbag.h's list).
RgbdImages LoadRgbdFrame(const RgbdSequence& seq, size_t i);

// A frame as an organised cloud in the camera's optical frame (x right, y down, z forward,
// metres): pixel (u, v) with depth z becomes ((u - cx) z / fx, (v - cy) z / fy, z), its colour
// the rgb pixel's; pixels without depth are NaN points.
PointCloud RgbdToCloud(const RgbdImages& images, const CameraConfig& camera);

// Calls fn(i, images) for every frame in order. With skip_bad a frame whose loading throws a
// DataError is skipped and counted (its message kept), otherwise the error propagates.
struct FrameScan {
  long long loaded = 0, skipped = 0;
  std::vector<std::string> skipped_reasons;  // one per skipped frame
};
FrameScan ForEachRgbdFrame(const RgbdSequence& seq, bool skip_bad,
                           const std::function<void(size_t, const RgbdImages&)>& fn);

// The person mask of frame i that `hsm render` writes beside a sequence (<dir>/mask/<rgb timestamp
// %.6f>.png: 0 background, person ids 1, 2, ...), nullopt when the sequence has none; DataError
// when it is not an 8-bit single-channel PNG of `size`.
std::optional<cv::Mat> LoadRenderMask(const RgbdSequence& seq, size_t i, cv::Size size);

// depth in metres (CV_32FC1; <= 0 or non-finite = no depth) to the 16-bit PNG encoding:
// round(d * depth_scale), 0 for none, clamped to 65535 (beyond 13.1 m at 5000 per metre).
cv::Mat EncodeDepth(const cv::Mat& depth_m, double depth_scale);

// Writes a sequence in the same layout; images go to disk as they come, the lists and
// camera.yaml (atomically) at Close(). Timestamps must increase; images must be the camera's
// size (DataError otherwise). A writer not closed leaves no lists behind.
class RgbdSequenceWriter {
 public:
  RgbdSequenceWriter(const std::string& dir, const CameraConfig& camera);
  ~RgbdSequenceWriter() = default;
  RgbdSequenceWriter(const RgbdSequenceWriter&) = delete;
  RgbdSequenceWriter& operator=(const RgbdSequenceWriter&) = delete;
  // bgr: CV_8UC3 (or CV_8UC1 grey); depth_m: CV_32FC1 metres. Both named after t ("%.6f").
  void Write(double t, const cv::Mat& bgr, const cv::Mat& depth_m);
  void Close();
  int frames() const { return static_cast<int>(times_.size()); }

 private:
  std::string dir_;
  CameraConfig camera_;
  std::vector<double> times_;
  bool closed_ = false;
};

}  // namespace hsm::io
