#include "common/bag_writer.h"

#include <rosbag/bag.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <tf2_msgs/TFMessage.h>

// ROS 1's older tf/tfMessage: tf2_msgs/TFMessage's fields and md5 under another type name, as
// bags recorded with the tf package (openni_tracker's) hold it.
namespace hsm::testing {
struct Tf1Message {
  tf2_msgs::TFMessage m;
};
}  // namespace hsm::testing
namespace ros::message_traits {
template <>
struct MD5Sum<hsm::testing::Tf1Message> {
  static const char* value() { return MD5Sum<tf2_msgs::TFMessage>::value(); }
  static const char* value(const hsm::testing::Tf1Message&) { return value(); }
};
template <>
struct DataType<hsm::testing::Tf1Message> {
  static const char* value() { return "tf/tfMessage"; }
  static const char* value(const hsm::testing::Tf1Message&) { return value(); }
};
template <>
struct Definition<hsm::testing::Tf1Message> {
  static const char* value() { return Definition<tf2_msgs::TFMessage>::value(); }
  static const char* value(const hsm::testing::Tf1Message&) { return value(); }
};
}  // namespace ros::message_traits
namespace ros::serialization {
template <>
struct Serializer<hsm::testing::Tf1Message> {
  template <typename Stream>
  inline static void write(Stream& s, const hsm::testing::Tf1Message& t) {
    s.next(t.m);
  }
  template <typename Stream>
  inline static void read(Stream& s, hsm::testing::Tf1Message& t) {
    s.next(t.m);
  }
  inline static uint32_t serializedLength(const hsm::testing::Tf1Message& t) {
    return serializationLength(t.m);
  }
};
}  // namespace ros::serialization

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

void BagWriter::Transforms(const std::string& topic, double record_t,
                           const std::vector<Transform>& ts, bool tf1_type) {
  tf2_msgs::TFMessage m;
  for (const Transform& t : ts) {
    geometry_msgs::TransformStamped g;
    g.header.stamp = RosTime(t.stamp);
    g.header.frame_id = t.parent;
    g.child_frame_id = t.child;
    g.transform.translation.x = t.x;
    g.transform.translation.y = t.y;
    g.transform.translation.z = t.z;
    g.transform.rotation.w = 1;
    m.transforms.push_back(g);
  }
  if (tf1_type)
    impl_->bag.write(topic, RosTime(record_t), Tf1Message{m});
  else
    impl_->bag.write(topic, RosTime(record_t), m);
}

void BagWriter::Close() {
  if (impl_ && impl_->bag.isOpen()) impl_->bag.close();
}

}  // namespace hsm::testing
