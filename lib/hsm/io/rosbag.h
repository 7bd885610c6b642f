#pragma once
// ROS 1 bags (format 2.0), read through libhsm_rosbag.so (plugin/rosbag_ros.cc, Debian's
// rosbag_storage; loaded on first use, so only a command given a bag pays for it).
//
// A bag is listed as its topics (name, message type, count); message i of a topic is its i-th in
// the bag's order (the recording's receive time), read as a sensor_msgs/Image, a
// sensor_msgs/CameraInfo or just its header stamp. Images decode to OpenCV matrices:
//   depth  16UC1 (mono16): millimetres, depth_m = value / 1000, 0 = none;
//          32FC1: metres, NaN, inf and <= 0 = none (0 in depth_m)
//   colour rgb8, bgr8, rgba8, bgra8, mono8 -> CV_8UC3 BGR
// Any other encoding, a big-endian 16- or 32-bit image (the flag means nothing for 8-bit ones), or
// a step / data size that does not fit the width, height and encoding is a DataError naming the
// bag, topic, message index and what was found.
#include <array>
#include <functional>
#include <memory>
#include <mutex>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

struct HsmBagImage;  // io/plugin/rosbag_abi.h

namespace hsm::io {

struct BagTopic {
  std::string name, type;
  long messages = 0;
};

struct BagCameraInfo {
  double stamp = 0;
  int width = 0, height = 0;
  double fx = 0, fy = 0, cx = 0, cy = 0;  // K[0], K[4], K[2], K[5]
};

// The decoded image and its header stamp (seconds).
struct BagImage {
  double stamp = 0;
  std::string encoding;
  cv::Mat mat;  // CV_32FC1 metres for depth, CV_8UC3 BGR for colour
};

// One transform of a transform message: header stamp (seconds), parent and child frame,
// translation (metres) and rotation (quaternion x, y, z, w).
struct BagTransform {
  double stamp = 0;
  std::string parent, child;
  std::array<double, 3> translation{};
  std::array<double, 4> rotation{0, 0, 0, 1};
};

// The messages a reader of the bag takes: the images and camera infos (an RGB-D sequence), or
// the transforms (skeletons).
enum class BagMessages { kImages, kTransforms };

// True for the two names of the transform message: tf2_msgs/TFMessage and tf/tfMessage.
bool IsTransformType(const std::string& type);

class RosBag {
 public:
  // Opens a bag, after reading every message of the kind `reads` names once in a child
  // process (rosbag can crash or hang on a corrupt bag; rosbag.cc says more). IoError when the file
  // does not exist or the plugin cannot be loaded; DataError naming the file when rosbag cannot
  // read it (not a bag, truncated, never closed, corrupt: crashed or took too long), and the topic
  // and message index when one message cannot be read.
  static std::shared_ptr<RosBag> Open(const std::string& path,
                                      BagMessages reads = BagMessages::kImages);
  ~RosBag();
  RosBag(const RosBag&) = delete;
  RosBag& operator=(const RosBag&) = delete;

  const std::string& path() const { return path_; }
  const std::vector<BagTopic>& topics() const { return topics_; }
  const BagTopic* Find(const std::string& topic) const;  // null when absent
  // The topic, or a DataError naming what it is for (`role`, e.g. "--depth-topic") and listing
  // the bag's topics with their types when it is absent, or naming its type when it is not
  // `type`.
  const BagTopic& Require(const std::string& topic, const std::string& type,
                          const std::string& role) const;
  // "/a (sensor_msgs/Image, 20 messages), /b (...)"; "none" for a bag without messages.
  std::string TopicList() const;

  // Message i of a topic (DataError naming bag, topic and index when it cannot be read).
  double Stamp(const BagTopic& topic, long i) const;
  BagCameraInfo CameraInfo(const BagTopic& topic, long i) const;
  BagImage Depth(const BagTopic& topic, long i) const;
  BagImage Colour(const BagTopic& topic, long i) const;
  std::vector<BagTransform> Transforms(const BagTopic& topic, long i) const;

 private:
  RosBag() = default;
  // "<bag>: topic /x message 3: "
  std::string Where(const BagTopic& topic, long i) const;
  long IndexOf(const BagTopic& topic) const;
  // Message i of an image topic, its stamp and encoding filled and its pixels decoded by
  // `decode` (from the plugin's buffer, under the lock; `where` prefixes its errors).
  using ImageDecoder =
      std::function<void(const HsmBagImage& im, const std::string& where, BagImage* out)>;
  BagImage ReadImage(const BagTopic& topic, long i, const ImageDecoder& decode) const;
  std::string path_;
  void* handle_ = nullptr;
  std::vector<BagTopic> topics_;
  mutable std::mutex mutex_;  // the plugin's handle keeps the last image read
};

}  // namespace hsm::io
