#pragma once
// Writes small ROS 1 bags for the tests with Debian's rosbag itself (bag_writer.cc, compiled as
// C++17: the ROS message headers use std::allocator<void>::rebind, gone in C++20). No ROS type
// in this header, so C++20 tests can include it.
#include <memory>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace hsm::testing {

class BagWriter {
 public:
  explicit BagWriter(const std::string& path);
  ~BagWriter();
  BagWriter(const BagWriter&) = delete;
  BagWriter& operator=(const BagWriter&) = delete;
  // A sensor_msgs/Image with header stamp `stamp` (seconds), recorded at `record_t` (< 0: the
  // stamp); its bytes are `m`'s rows (continuous), step = cols x element size.
  void Image(const std::string& topic, double stamp, const std::string& encoding, const cv::Mat& m,
             double record_t = -1, bool big_endian = false);
  // A sensor_msgs/CameraInfo with K = fx 0 cx / 0 fy cy / 0 0 1.
  void CameraInfo(const std::string& topic, double stamp, int width, int height, double fx,
                  double fy, double cx, double cy);
  // One transform of a tf2_msgs/TFMessage: header stamp and frame, child frame, translation
  // (metres) and the identity rotation.
  struct Transform {
    double stamp = 0;
    std::string parent, child;
    double x = 0, y = 0, z = 0;
  };
  // A tf2_msgs/TFMessage (or, with `tf1_type`, the same fields as ROS 1's older tf/tfMessage)
  // recorded at `record_t`.
  void Transforms(const std::string& topic, double record_t, const std::vector<Transform>& ts,
                  bool tf1_type = false);
  void Close();  // writes the index; the destructor closes too

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace hsm::testing
