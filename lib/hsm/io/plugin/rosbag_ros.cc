// libhsm_rosbag.so: ROS 1 bags read by Debian's rosbag_storage (no ROS installation needed),
// behind the C interface of rosbag_abi.h that io/rosbag.cc loads. A shared library of its own so
// that only a command given a bag loads rosbag, boost and the ROS serialisation libraries.
//
// Every exception rosbag throws (rosbag::BagException and its subclasses for unreadable,
// truncated or unindexed files; ros::serialization errors for a message shorter than its type)
// is caught here and returned as a message.
#include <console_bridge/console.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <tf2_msgs/TFMessage.h>

#include <cstdio>
#include <cstring>
#include <exception>
#include <map>
#include <memory>
#include <new>
#include <string>
#include <vector>

#include "hsm/io/plugin/rosbag_abi.h"

namespace {

void BagMessage(char* err, size_t len, const std::string& what) {
  if (err && len > 0) std::snprintf(err, len, "%s", what.c_str());
}

// An opened bag: every message of every topic, in the bag's (receive time) order per topic.
struct OpenBag {
  rosbag::Bag bag;
  std::vector<std::string> names, types;
  std::vector<std::vector<rosbag::MessageInstance>> messages;  // per topic
  sensor_msgs::Image image;  // the last image read (HsmBagImage::data points into it)
  tf2_msgs::TFMessage tf;    // the last transform message read, and its transforms
  std::vector<HsmBagTransform> transforms;
};

// Runs fn, turning any exception into a message and -1.
template <typename F>
int Guarded(char* err, size_t len, F&& fn) {
  try {
    fn();
    return 0;
  } catch (const std::bad_alloc&) {
    BagMessage(err, len, "out of memory");
  } catch (const std::exception& e) {
    BagMessage(err, len, e.what());
  } catch (...) {
    BagMessage(err, len, "unknown error in rosbag");
  }
  return -1;
}

// Message i of topic k, or an exception naming what is out of range.
const rosbag::MessageInstance& At(const OpenBag& b, long k, long i) {
  if (k < 0 || static_cast<size_t>(k) >= b.messages.size())
    throw std::out_of_range("no topic " + std::to_string(k));
  const auto& m = b.messages[static_cast<size_t>(k)];
  if (i < 0 || static_cast<size_t>(i) >= m.size())
    throw std::out_of_range("no message " + std::to_string(i) + " (the topic has " +
                            std::to_string(m.size()) + ")");
  return m[static_cast<size_t>(i)];
}

// instantiate<T>, or an exception naming the type the message has.
template <typename T>
boost::shared_ptr<T> Instantiate(const rosbag::MessageInstance& m, const char* want) {
  boost::shared_ptr<T> p = m.instantiate<T>();
  if (!p)
    throw std::runtime_error("the message is " + m.getDataType() + " (md5 " + m.getMD5Sum() +
                             "), not " + want);
  return p;
}

double Seconds(const ros::Time& t) { return t.sec + 1e-9 * t.nsec; }

}  // namespace

extern "C" {

__attribute__((visibility("default"))) int hsm_rosbag_version() { return HSM_ROSBAG_INTERFACE; }

// Opens a bag and indexes its messages per topic; a handle, or null (message in err).
__attribute__((visibility("default"))) void* hsm_rosbag_open(const char* path, char* err,
                                                             size_t err_len) {
  // rosbag's libraries log what they refuse through console_bridge to stderr ("Error: Received
  // an invalid TCPROS header..."); the reason comes back in err, named with the file, instead.
  console_bridge::setLogLevel(console_bridge::CONSOLE_BRIDGE_LOG_NONE);
  std::unique_ptr<OpenBag> b;
  const int rc = Guarded(err, err_len, [&] {
    b = std::make_unique<OpenBag>();
    b->bag.open(path, rosbag::bagmode::Read);
    rosbag::View view(b->bag);
    std::map<std::string, size_t> index;
    for (const rosbag::ConnectionInfo* c : view.getConnections()) {
      if (index.emplace(c->topic, b->names.size()).second) {
        b->names.push_back(c->topic);
        b->types.push_back(c->datatype);
        b->messages.emplace_back();
      }
    }
    for (const rosbag::MessageInstance& m : view) b->messages[index.at(m.getTopic())].push_back(m);
  });
  return rc == 0 ? b.release() : nullptr;
}

__attribute__((visibility("default"))) void hsm_rosbag_close(void* h) {
  delete static_cast<OpenBag*>(h);
}

__attribute__((visibility("default"))) long hsm_rosbag_topic_count(void* h) {
  return static_cast<long>(static_cast<const OpenBag*>(h)->names.size());
}

// Topic k's name, type and message count; -1 for no such topic.
__attribute__((visibility("default"))) int hsm_rosbag_topic(void* h, long k, HsmBagTopic* out) {
  const auto* b = static_cast<const OpenBag*>(h);
  if (k < 0 || static_cast<size_t>(k) >= b->names.size()) return -1;
  const size_t j = static_cast<size_t>(k);
  std::snprintf(out->name, sizeof out->name, "%s", b->names[j].c_str());
  std::snprintf(out->type, sizeof out->type, "%s", b->types[j].c_str());
  out->messages = static_cast<long>(b->messages[j].size());
  return 0;
}

// The header stamp of message i of topic k (a message type that starts with std_msgs/Header),
// read from the serialised bytes alone: uint32 seq, uint32 sec, uint32 nsec.
__attribute__((visibility("default"))) int hsm_rosbag_stamp(void* h, long k, long i, double* stamp,
                                                            char* err, size_t err_len) {
  return Guarded(err, err_len, [&] {
    const rosbag::MessageInstance& m = At(*static_cast<const OpenBag*>(h), k, i);
    const uint32_t size = m.size();
    if (size < 12)
      throw std::runtime_error("the message is " + std::to_string(size) +
                               " bytes, too short for a std_msgs/Header");
    std::vector<uint8_t> buf(size);
    ros::serialization::OStream s(buf.data(), size);
    m.write(s);
    uint32_t sec = 0, nsec = 0;
    std::memcpy(&sec, buf.data() + 4, 4);  // little-endian on disk, as on x86 and ARM
    std::memcpy(&nsec, buf.data() + 8, 4);
    *stamp = sec + 1e-9 * nsec;
  });
}

// Message i of topic k as a sensor_msgs/Image.
__attribute__((visibility("default"))) int hsm_rosbag_image(void* h, long k, long i,
                                                            HsmBagImage* out, char* err,
                                                            size_t err_len) {
  auto* b = static_cast<OpenBag*>(h);
  return Guarded(err, err_len, [&] {
    b->image = *Instantiate<sensor_msgs::Image>(At(*b, k, i), "sensor_msgs/Image");
    const sensor_msgs::Image& im = b->image;
    if (im.encoding.size() >= sizeof out->encoding)
      throw std::runtime_error("encoding '" + im.encoding.substr(0, 60) + "...' is too long");
    out->stamp = Seconds(im.header.stamp);
    out->width = im.width;
    out->height = im.height;
    out->step = im.step;
    out->is_bigendian = im.is_bigendian;
    std::snprintf(out->encoding, sizeof out->encoding, "%s", im.encoding.c_str());
    out->data = im.data.data();
    out->size = im.data.size();
  });
}

// Message i of topic k as a sensor_msgs/CameraInfo.
__attribute__((visibility("default"))) int hsm_rosbag_camera_info(void* h, long k, long i,
                                                                  HsmBagCameraInfo* out, char* err,
                                                                  size_t err_len) {
  const auto* b = static_cast<const OpenBag*>(h);
  return Guarded(err, err_len, [&] {
    const auto ci = Instantiate<sensor_msgs::CameraInfo>(At(*b, k, i), "sensor_msgs/CameraInfo");
    out->stamp = Seconds(ci->header.stamp);
    out->width = ci->width;
    out->height = ci->height;
    for (int j = 0; j < 9; ++j) out->k[j] = ci->K[j];
  });
}

// Message i of topic k as a tf2_msgs/TFMessage (tf/tfMessage has the same definition and md5):
// *n transforms at *out.
__attribute__((visibility("default"))) int hsm_rosbag_transforms(void* h, long k, long i,
                                                                 const HsmBagTransform** out,
                                                                 size_t* n, char* err,
                                                                 size_t err_len) {
  auto* b = static_cast<OpenBag*>(h);
  return Guarded(err, err_len, [&] {
    b->tf = *Instantiate<tf2_msgs::TFMessage>(At(*b, k, i), "tf2_msgs/TFMessage");
    b->transforms.clear();
    for (const geometry_msgs::TransformStamped& t : b->tf.transforms) {
      const auto& v = t.transform.translation;
      const auto& q = t.transform.rotation;
      b->transforms.push_back({Seconds(t.header.stamp),
                               t.header.frame_id.c_str(),
                               t.child_frame_id.c_str(),
                               {v.x, v.y, v.z},
                               {q.x, q.y, q.z, q.w}});
    }
    *out = b->transforms.data();
    *n = b->transforms.size();
  });
}

}  // extern "C"
