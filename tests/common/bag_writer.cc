#include "common/bag_writer.h"

#include <rosbag/bag.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>

namespace hsm::testing {

struct BagWriter::Impl {
  rosbag::Bag bag;
};

namespace {

ros::Time RosTime(double t) { return ros::Time(t); }

}  // namespace

BagWriter::BagWriter(const std::string& path) : impl_(std::make_unique<Impl>()) {
  impl_->bag.open(path, rosbag::bagmode::Write);
}

BagWriter::~BagWriter() { Close(); }

void BagWriter::Image(const std::string& topic, double stamp, const std::string& encoding,
                      const cv::Mat& m, double record_t, bool big_endian) {
  sensor_msgs::Image im;
  im.header.stamp = RosTime(stamp);
  im.header.frame_id = "camera";
  im.width = static_cast<uint32_t>(m.cols);
  im.height = static_cast<uint32_t>(m.rows);
  im.encoding = encoding;
  im.is_bigendian = big_endian;
  im.step = static_cast<uint32_t>(m.cols * m.elemSize());
  const cv::Mat c = m.isContinuous() ? m : m.clone();
  im.data.assign(c.data, c.data + c.total() * c.elemSize());
  impl_->bag.write(topic, RosTime(record_t < 0 ? stamp : record_t), im);
}

void BagWriter::CameraInfo(const std::string& topic, double stamp, int width, int height, double fx,
                           double fy, double cx, double cy) {
  sensor_msgs::CameraInfo ci;
  ci.header.stamp = RosTime(stamp);
  ci.header.frame_id = "camera";
  ci.width = static_cast<uint32_t>(width);
  ci.height = static_cast<uint32_t>(height);
  ci.distortion_model = "plumb_bob";
  ci.D = {0, 0, 0, 0, 0};
  ci.K = {fx, 0, cx, 0, fy, cy, 0, 0, 1};
  ci.R = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  ci.P = {fx, 0, cx, 0, 0, fy, cy, 0, 0, 0, 1, 0};
  impl_->bag.write(topic, RosTime(stamp), ci);
}

void BagWriter::Close() {
  if (impl_ && impl_->bag.isOpen()) impl_->bag.close();
}

}  // namespace hsm::testing
