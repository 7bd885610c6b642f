#include "hsm/io/rosbag.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <opencv2/imgproc.hpp>

#include "hsm/core/error.h"
#include "hsm/core/file.h"
#include "hsm/core/limits.h"
#include "hsm/core/plugin.h"
#include "hsm/core/watched_child.h"
#include "hsm/io/plugin/rosbag_abi.h"

namespace hsm::io {
namespace {

struct BagPlugin {
  using Open = void* (*)(const char*, char*, size_t);
  using Close = void (*)(void*);
  using TopicCount = long (*)(void*);
  using Topic = int (*)(void*, long, HsmBagTopic*);
  using Stamp = int (*)(void*, long, long, double*, char*, size_t);
  using Image = int (*)(void*, long, long, HsmBagImage*, char*, size_t);
  using CameraInfo = int (*)(void*, long, long, HsmBagCameraInfo*, char*, size_t);
  using Transforms = int (*)(void*, long, long, const HsmBagTransform**, size_t*, char*, size_t);
  Open open;
  Close close;
  TopicCount topic_count;
  Topic topic;
  Stamp stamp;
  Image image;
  CameraInfo camera_info;
  Transforms transforms;
};

const BagPlugin& LoadBagPlugin() {
  static const BagPlugin p = [] {
    const PluginLibrary lib =
        OpenPlugin("libhsm_rosbag.so", "hsm_rosbag_version", HSM_ROSBAG_INTERFACE, "ROS bags");
    return BagPlugin{PluginFunction<BagPlugin::Open>(lib, "hsm_rosbag_open"),
                     PluginFunction<BagPlugin::Close>(lib, "hsm_rosbag_close"),
                     PluginFunction<BagPlugin::TopicCount>(lib, "hsm_rosbag_topic_count"),
                     PluginFunction<BagPlugin::Topic>(lib, "hsm_rosbag_topic"),
                     PluginFunction<BagPlugin::Stamp>(lib, "hsm_rosbag_stamp"),
                     PluginFunction<BagPlugin::Image>(lib, "hsm_rosbag_image"),
                     PluginFunction<BagPlugin::CameraInfo>(lib, "hsm_rosbag_camera_info"),
                     PluginFunction<BagPlugin::Transforms>(lib, "hsm_rosbag_transforms")};
  }();
  return p;
}

// The image's rows as a matrix of `type`, after checking that step and size fit; `where` names
// the message.
cv::Mat BagRows(const HsmBagImage& im, int type, const std::string& where) {
  const size_t pixel = CV_ELEM_SIZE(type);
  HSM_CHECK(im.width > 0 && im.height > 0 && im.width <= 16384 && im.height <= 16384, DataError,
            where, im.width, "x", im.height, " image (expected 1..16384 a side)");
  HSM_CHECK(im.step >= im.width * pixel, DataError, where, "step ", im.step, " bytes is less than ",
            im.width, " pixels of ", pixel, " bytes (", im.encoding, ")");
  HSM_CHECK(im.size == static_cast<size_t>(im.step) * im.height, DataError, where, im.size,
            " data bytes, expected step ", im.step, " x height ", im.height);
  HSM_CHECK(CV_ELEM_SIZE1(type) == 1 || im.is_bigendian == 0, DataError, where, "a big-endian ",
            im.encoding, " image (only little-endian 16- and 32-bit samples are read)");
  // The plugin's buffer is overwritten by the next read: clone.
  return cv::Mat(static_cast<int>(im.height), static_cast<int>(im.width), type,
                 const_cast<uint8_t*>(im.data), im.step)
      .clone();
}

// Reads every message of the bag that `reads` names (images and camera infos, or transforms) as
// the reader will: "" when all read, else what failed ("topic /x message 3: ...").
std::string ReadEveryMessage(const BagPlugin& p, const std::string& path, BagMessages reads) {
  char err[1024] = "";
  void* h = p.open(path.c_str(), err, sizeof err);
  if (!h) return std::string("\1") + err;
  std::string out;
  const long n = p.topic_count(h);
  for (long k = 0; k < n && out.empty(); ++k) {
    HsmBagTopic t{};
    if (p.topic(h, k, &t) != 0) continue;
    const std::string type = t.type;
    const bool tf = IsTransformType(type);
    const bool wanted = reads == BagMessages::kTransforms
                            ? tf
                            : type == "sensor_msgs/Image" || type == "sensor_msgs/CameraInfo";
    if (!wanted) continue;
    for (long i = 0; i < t.messages && out.empty(); ++i) {
      double stamp = 0;
      HsmBagImage im{};
      HsmBagCameraInfo ci{};
      const HsmBagTransform* ts = nullptr;
      size_t count = 0;
      const int rc = tf ? p.transforms(h, k, i, &ts, &count, err, sizeof err)
                     : p.stamp(h, k, i, &stamp, err, sizeof err) != 0 ? -1
                     : type == "sensor_msgs/Image" ? p.image(h, k, i, &im, err, sizeof err)
                                                   : p.camera_info(h, k, i, &ci, err, sizeof err);
      if (rc != 0) out = internal::Concat("topic ", t.name, " message ", i, ": ", err);
    }
  }
  p.close(h);
  return out;
}

// rosbag 1.15 can crash or loop without end on a corrupt bag (a flipped byte in a chunk or index
// record; found by flipping bytes of small bags), so the bag is read once in a child process
// first, watched as io/mesh.cc's assimp is (core/watched_child.h): a crash, a time past 60 s +
// 1 s per 10 MB or memory past what limits.max_memory_mb leaves is a DataError naming the file,
// a message rosbag refuses one naming the topic and message index. After a clean read the
// reads of this process are the same ones and safe. The cost: the image topics are read twice.
void CheckInChild(const BagPlugin& p, const std::string& path, BagMessages reads) {
  std::error_code ec;
  const double mb = static_cast<double>(std::filesystem::file_size(path, ec)) / 1e6;
  WatchedChildLimits limits;
  limits.seconds = 60 + (ec ? 0 : mb / 10);
  limits.memory_mb = std::max(256.0, MemoryLimitMb() - ResidentMemoryMb());
  const WatchedChildResult r =
      RunInWatchedChild([&] { return ReadEveryMessage(p, path, reads); }, limits, path);
  const std::string memory_hint = LimitHint("max_memory_mb", std::round(MemoryLimitMb()));
  HSM_CHECK(!r.over_time, DataError, path, ": rosbag did not finish reading it in ",
            std::lround(limits.seconds), " s (a corrupt bag?)");
  HSM_CHECK(!r.over_memory, DataError, path, ": rosbag used more than ",
            std::lround(limits.memory_mb), " MB reading it, what the memory limit leaves",
            memory_hint);
  HSM_CHECK(!r.out_of_memory, DataError, path,
            ": rosbag ran out of the memory left to it reading it", memory_hint);
  HSM_CHECK(!r.threw, DataError, path, ": ", r.exception);
  HSM_CHECK(r.ok(), DataError, path, ": rosbag crashed reading it (", r.Crash(),
            "): a corrupt bag");
  const std::string& got = r.output;
  if (!got.empty() && got[0] == '\1')
    throw DataError(path + ": not a readable ROS 1 bag (" + got.substr(1) +
                    "; a truncated or never closed bag has no index)");
  HSM_CHECK(got.empty(), DataError, path, ": ", got);
}

}  // namespace

bool IsTransformType(const std::string& type) {
  return type == "tf2_msgs/TFMessage" || type == "tf/tfMessage";
}

std::shared_ptr<RosBag> RosBag::Open(const std::string& path, BagMessages reads) {
  HSM_CHECK(FileExists(path), IoError, path, ": no such file");
  const BagPlugin& p = LoadBagPlugin();  // loaded here, before the fork: the child loads nothing
  CheckInChild(p, path, reads);
  std::shared_ptr<RosBag> b(new RosBag());
  b->path_ = path;
  char err[1024] = "";
  b->handle_ = p.open(path.c_str(), err, sizeof err);
  HSM_CHECK(b->handle_ != nullptr, DataError, path, ": not a readable ROS 1 bag (", err,
            "; a truncated or never closed bag has no index)");
  const long n = p.topic_count(b->handle_);
  for (long k = 0; k < n; ++k) {
    HsmBagTopic t{};
    if (p.topic(b->handle_, k, &t) != 0) continue;
    b->topics_.push_back({t.name, t.type, t.messages});
  }
  return b;
}

RosBag::~RosBag() {
  if (handle_) LoadBagPlugin().close(handle_);
}

const BagTopic* RosBag::Find(const std::string& topic) const {
  for (const BagTopic& t : topics_)
    if (t.name == topic) return &t;
  return nullptr;
}

std::string RosBag::TopicList() const {
  std::string s;
  for (const BagTopic& t : topics_)
    s += internal::Concat(s.empty() ? "" : ", ", t.name, " (", t.type, ", ", t.messages,
                          t.messages == 1 ? " message)" : " messages)");
  return s.empty() ? "none" : s;
}

const BagTopic& RosBag::Require(const std::string& topic, const std::string& type,
                                const std::string& role) const {
  const BagTopic* t = Find(topic);
  HSM_CHECK(t != nullptr, DataError, path_, ": no topic ", topic, " (", role, "); the bag has ",
            TopicList());
  HSM_CHECK(t->type == type, DataError, path_, ": topic ", topic, " (", role, ") is ", t->type,
            ", expected ", type);
  return *t;
}

long RosBag::IndexOf(const BagTopic& topic) const { return &topic - topics_.data(); }

std::string RosBag::Where(const BagTopic& topic, long i) const {
  return internal::Concat(path_, ": topic ", topic.name, " message ", i, ": ");
}

double RosBag::Stamp(const BagTopic& topic, long i) const {
  std::lock_guard<std::mutex> lock(mutex_);
  char err[1024] = "";
  double t = 0;
  HSM_CHECK(LoadBagPlugin().stamp(handle_, IndexOf(topic), i, &t, err, sizeof err) == 0, DataError,
            Where(topic, i), err);
  return t;
}

BagCameraInfo RosBag::CameraInfo(const BagTopic& topic, long i) const {
  std::lock_guard<std::mutex> lock(mutex_);
  char err[1024] = "";
  HsmBagCameraInfo c{};
  HSM_CHECK(LoadBagPlugin().camera_info(handle_, IndexOf(topic), i, &c, err, sizeof err) == 0,
            DataError, Where(topic, i), err);
  BagCameraInfo out;
  out.stamp = c.stamp;
  out.width = static_cast<int>(c.width);
  out.height = static_cast<int>(c.height);
  out.fx = c.k[0];
  out.fy = c.k[4];
  out.cx = c.k[2];
  out.cy = c.k[5];
  return out;
}

BagImage RosBag::ReadImage(const BagTopic& topic, long i, const ImageDecoder& decode) const {
  std::lock_guard<std::mutex> lock(mutex_);  // the plugin's buffer holds the image until decoded
  char err[1024] = "";
  HsmBagImage im{};
  const std::string where = Where(topic, i);
  HSM_CHECK(LoadBagPlugin().image(handle_, IndexOf(topic), i, &im, err, sizeof err) == 0, DataError,
            where, err);
  BagImage out;
  out.stamp = im.stamp;
  out.encoding = im.encoding;
  decode(im, where, &out);
  return out;
}

BagImage RosBag::Depth(const BagTopic& topic, long i) const {
  return ReadImage(topic, i, [](const HsmBagImage& im, const std::string& where, BagImage* out) {
    const std::string& e = out->encoding;
    if (e == "16UC1" || e == "mono16") {
      BagRows(im, CV_16UC1, where).convertTo(out->mat, CV_32F, 1.0 / 1000);
    } else if (e == "32FC1") {
      out->mat = BagRows(im, CV_32FC1, where);
      for (int y = 0; y < out->mat.rows; ++y) {
        float* row = out->mat.ptr<float>(y);
        for (int x = 0; x < out->mat.cols; ++x)
          if (!(std::isfinite(row[x]) && row[x] > 0)) row[x] = 0;
      }
    } else {
      throw DataError(where + "depth encoding '" + e +
                      "' (expected 16UC1 or mono16 millimetres, or 32FC1 metres)");
    }
  });
}

BagImage RosBag::Colour(const BagTopic& topic, long i) const {
  return ReadImage(topic, i, [](const HsmBagImage& im, const std::string& where, BagImage* out) {
    const std::string& e = out->encoding;
    if (e == "bgr8") {
      out->mat = BagRows(im, CV_8UC3, where);
    } else if (e == "rgb8") {
      cv::cvtColor(BagRows(im, CV_8UC3, where), out->mat, cv::COLOR_RGB2BGR);
    } else if (e == "bgra8") {
      cv::cvtColor(BagRows(im, CV_8UC4, where), out->mat, cv::COLOR_BGRA2BGR);
    } else if (e == "rgba8") {
      cv::cvtColor(BagRows(im, CV_8UC4, where), out->mat, cv::COLOR_RGBA2BGR);
    } else if (e == "mono8") {
      cv::cvtColor(BagRows(im, CV_8UC1, where), out->mat, cv::COLOR_GRAY2BGR);
    } else {
      throw DataError(where + "colour encoding '" + e +
                      "' (expected rgb8, bgr8, rgba8, bgra8 or mono8)");
    }
  });
}

std::vector<BagTransform> RosBag::Transforms(const BagTopic& topic, long i) const {
  std::lock_guard<std::mutex> lock(mutex_);  // the plugin's buffer holds them until copied
  char err[1024] = "";
  const HsmBagTransform* ts = nullptr;
  size_t n = 0;
  HSM_CHECK(LoadBagPlugin().transforms(handle_, IndexOf(topic), i, &ts, &n, err, sizeof err) == 0,
            DataError, Where(topic, i), err);
  std::vector<BagTransform> out(n);
  for (size_t j = 0; j < n; ++j) {
    BagTransform& t = out[j];
    t.stamp = ts[j].stamp;
    t.parent = ts[j].frame_id;
    t.child = ts[j].child_frame_id;
    for (int c = 0; c < 3; ++c) t.translation[c] = ts[j].translation[c];
    for (int c = 0; c < 4; ++c) t.rotation[c] = ts[j].rotation[c];
  }
  return out;
}

}  // namespace hsm::io
