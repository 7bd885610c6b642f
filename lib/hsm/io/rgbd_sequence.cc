#include "hsm/io/rgbd_sequence.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <map>
#include <opencv2/imgproc.hpp>
#include <sstream>
#include <utility>

#include "hsm/core/error.h"
#include "hsm/core/file.h"
#include "hsm/io/image.h"

namespace hsm::io {

void CameraConfig::Check() const {
  auto positive = [](double v) { return std::isfinite(v) && v > 0; };
  HSM_CHECK(positive(fx), ConfigError, "camera.fx (focal length, pixels) must be > 0, got ", fx);
  HSM_CHECK(positive(fy), ConfigError, "camera.fy (focal length, pixels) must be > 0, got ", fy);
  HSM_CHECK(width > 0 && width <= 16384, ConfigError, "camera.width must be in 1..16384, got ",
            width);
  HSM_CHECK(height > 0 && height <= 16384, ConfigError, "camera.height must be in 1..16384, got ",
            height);
  HSM_CHECK(std::isfinite(cx), ConfigError, "camera.cx must be finite, got ", cx);
  HSM_CHECK(std::isfinite(cy), ConfigError, "camera.cy must be finite, got ", cy);
  HSM_CHECK(positive(depth_scale), ConfigError,
            "camera.depth_scale (PNG units per metre) must be > 0, got ", depth_scale);
  HSM_CHECK(positive(height_m), ConfigError, "camera.height_m must be > 0 (metres), got ",
            height_m);
  HSM_CHECK(std::isfinite(pitch_deg) && std::abs(pitch_deg) < 90, ConfigError,
            "camera.pitch_deg must be in (-90, 90), got ", pitch_deg);
  HSM_CHECK(std::isfinite(roll_deg) && std::abs(roll_deg) < 90, ConfigError,
            "camera.roll_deg must be in (-90, 90), got ", roll_deg);
  HSM_CHECK(positive(max_difference_s), ConfigError,
            "camera.max_difference_s must be > 0 (seconds), got ", max_difference_s);
}

Json CameraConfig::ToJson() const {
  return {{"fx", fx},
          {"fy", fy},
          {"cx", cx},
          {"cy", cy},
          {"width", width},
          {"height", height},
          {"depth_scale", depth_scale},
          {"height_m", height_m},
          {"pitch_deg", pitch_deg},
          {"roll_deg", roll_deg},
          {"max_difference_s", max_difference_s}};
}

void ReadCameraConfig(const Config& c, CameraConfig* o) {
  c.Get("fx", &o->fx);
  c.Get("fy", &o->fy);
  c.Get("cx", &o->cx);
  c.Get("cy", &o->cy);
  c.Get("width", &o->width);
  c.Get("height", &o->height);
  c.Get("depth_scale", &o->depth_scale);
  c.Get("height_m", &o->height_m);
  c.Get("pitch_deg", &o->pitch_deg);
  c.Get("roll_deg", &o->roll_deg);
  c.Get("max_difference_s", &o->max_difference_s);
}

CameraConfig CameraConfigOfSequence(const std::string& dir, const CameraConfig& fallback) {
  const std::string path = JoinPath(dir, "camera.yaml");
  if (!FileExists(path)) return fallback;
  const Config c = Config::LoadFile(path);
  CameraConfig cam = fallback;
  ReadCameraConfig(c.Child("camera"), &cam);
  c.Finish();
  try {
    cam.Check();
  } catch (const ConfigError& e) {
    throw ConfigError(path + ": " + e.what());
  }
  return cam;
}

std::string RgbdFrame::Name(size_t index) const {
  char buf[96];
  std::snprintf(buf, sizeof buf, "frame %zu (t %.6f)", index, t_rgb);
  return buf;
}

namespace {

struct Entry {
  double t;
  std::string file;
};

// One TUM list: "timestamp filename" lines, '#' comments.
std::vector<Entry> ReadList(const std::string& path) {
  HSM_CHECK(FileExists(path), IoError, path, ": no such file (a TUM RGB-D folder has rgb.txt and ",
            "depth.txt)");
  std::ifstream in(path);
  HSM_CHECK(in.good(), IoError, path, ": cannot be read");
  std::vector<Entry> out;
  std::map<double, long> seen;
  std::string line;
  long n = 0;
  while (std::getline(in, line)) {
    ++n;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const size_t first = line.find_first_not_of(" \t");
    if (first == std::string::npos || line[first] == '#') continue;
    std::istringstream fields(line);
    std::string ts, file, extra;
    fields >> ts >> file;
    const std::string where = path + ":" + std::to_string(n) + ": ";
    HSM_CHECK(!file.empty() && !(fields >> extra), DataError, where,
              "expected \"timestamp filename\", got '", line, "'");
    double t = 0;
    size_t used = 0;
    try {
      t = std::stod(ts, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    HSM_CHECK(used == ts.size() && std::isfinite(t), DataError, where, "timestamp '", ts,
              "' is not a finite number");
    HSM_CHECK(file[0] != '/', DataError, where, "file name '", file,
              "' must be relative to the sequence folder");
    auto [it, fresh] = seen.emplace(t, n);
    HSM_CHECK(fresh, DataError, where, "timestamp ", ts, " repeats line ", it->second);
    out.push_back({t, file});
  }
  return out;
}

// A frame's image (or mask); a DataError "<what>: not a readable image: <why>" when it is no PNG.
cv::Mat ReadFrameImage(const std::string& path, const std::string& what) {
  return DecodePngBytes(ReadTextFile(path), what + ": not a readable image");
}

}  // namespace

namespace {

// TUM's associate.py: candidate (rgb, depth) pairs within the window (both sorted, a sliding
// window keeps this O(n log n + pairs)), taken greedily by increasing difference, each at most
// once; the pairs (indices into the two lists) in rgb time order.
std::vector<std::pair<size_t, size_t>> AssociateStamps(const std::vector<double>& rgb,
                                                       const std::vector<double>& depth, double w) {
  std::vector<size_t> ri(rgb.size()), di(depth.size());
  for (size_t i = 0; i < ri.size(); ++i) ri[i] = i;
  for (size_t i = 0; i < di.size(); ++i) di[i] = i;
  std::sort(ri.begin(), ri.end(), [&](size_t a, size_t b) { return rgb[a] < rgb[b]; });
  std::sort(di.begin(), di.end(), [&](size_t a, size_t b) { return depth[a] < depth[b]; });
  struct Pair {
    double diff;
    size_t r, d;
  };
  std::vector<Pair> pairs;
  size_t lo = 0;
  for (size_t r : ri) {
    while (lo < di.size() && depth[di[lo]] < rgb[r] - w) ++lo;
    for (size_t k = lo; k < di.size() && depth[di[k]] <= rgb[r] + w; ++k)
      pairs.push_back({std::abs(rgb[r] - depth[di[k]]), r, di[k]});
  }
  std::stable_sort(pairs.begin(), pairs.end(), [](const Pair& a, const Pair& b) {
    return a.diff != b.diff ? a.diff < b.diff : (a.r != b.r ? a.r < b.r : a.d < b.d);
  });
  std::vector<char> r_used(rgb.size(), 0), d_used(depth.size(), 0);
  std::vector<std::pair<size_t, size_t>> out;
  for (const Pair& p : pairs) {
    if (r_used[p.r] || d_used[p.d]) continue;
    r_used[p.r] = d_used[p.d] = 1;
    out.emplace_back(p.r, p.d);
  }
  std::sort(out.begin(), out.end(),
            [&](const auto& a, const auto& b) { return rgb[a.first] < rgb[b.first]; });
  return out;
}

}  // namespace

RgbdSequence OpenRgbdSequence(const std::string& dir, const CameraConfig& camera) {
  camera.Check();
  RgbdSequence seq;
  seq.dir = dir;
  seq.camera = camera;
  const std::vector<Entry> rgb = ReadList(JoinPath(dir, "rgb.txt"));
  const std::vector<Entry> depth = ReadList(JoinPath(dir, "depth.txt"));
  seq.rgb_listed = static_cast<int>(rgb.size());
  seq.depth_listed = static_cast<int>(depth.size());
  std::vector<double> rt, dt;
  for (const Entry& e : rgb) rt.push_back(e.t);
  for (const Entry& e : depth) dt.push_back(e.t);
  const double w = camera.max_difference_s;
  for (const auto& [r, d] : AssociateStamps(rt, dt, w))
    seq.frames.push_back({rgb[r].t, depth[d].t, rgb[r].file, depth[d].file});
  seq.rgb_unmatched = seq.rgb_listed - static_cast<int>(seq.frames.size());
  seq.depth_unmatched = seq.depth_listed - static_cast<int>(seq.frames.size());
  HSM_CHECK(!seq.frames.empty(), DataError, dir, ": no rgb / depth pair within ", w,
            " s (rgb.txt lists ", seq.rgb_listed, ", depth.txt ", seq.depth_listed, ")");
  return seq;
}

std::string SiblingCameraInfoTopic(const std::string& image_topic) {
  const size_t slash = image_topic.rfind('/');
  return slash == std::string::npos ? "camera_info"
                                    : image_topic.substr(0, slash + 1) + "camera_info";
}

namespace {

// The header stamps of a topic's messages; a zero (unset) stamp or one repeated within the topic
// is a DataError naming both messages. `*out_of_order`: messages whose stamp is below an earlier
// message's (they are taken in stamp order all the same).
std::vector<double> TopicStamps(const RosBag& bag, const BagTopic& topic, long* out_of_order) {
  std::vector<double> t;
  std::map<double, long> seen;
  double latest = -1;
  *out_of_order = 0;
  for (long i = 0; i < topic.messages; ++i) {
    const double s = bag.Stamp(topic, i);
    HSM_CHECK(s > 0, DataError, bag.path(), ": topic ", topic.name, " message ", i,
              ": header stamp 0 (unset; frames are associated by their header stamps)");
    auto [it, fresh] = seen.emplace(s, i);
    HSM_CHECK(fresh, DataError, bag.path(), ": topic ", topic.name, " message ", i,
              ": header stamp ", s, " repeats message ", it->second);
    if (s < latest) ++*out_of_order;
    latest = std::max(latest, s);
    t.push_back(s);
  }
  return t;
}

}  // namespace

RgbdSequence OpenRgbdBag(const std::string& path, const RgbdBagTopics& topics,
                         const CameraConfig& camera) {
  camera.Check();
  HSM_CHECK(!topics.depth.empty() && !topics.rgb.empty(), UsageError, path,
            ": a bag needs a depth topic and a colour topic");
  RgbdSequence seq;
  seq.dir = path;
  seq.camera = camera;
  seq.bag = RosBag::Open(path);
  const RosBag& bag = *seq.bag;
  seq.depth_topic = &bag.Require(topics.depth, "sensor_msgs/Image", "depth topic");
  seq.rgb_topic = &bag.Require(topics.rgb, "sensor_msgs/Image", "colour topic");
  // The intrinsics: the camera info topic's first message, else the config's.
  const std::string info =
      topics.camera_info.empty() ? SiblingCameraInfoTopic(topics.depth) : topics.camera_info;
  const BagTopic* ci = nullptr;
  if (info != "none" && (!topics.camera_info.empty() || bag.Find(info) != nullptr))
    ci = &bag.Require(info, "sensor_msgs/CameraInfo", "camera info topic");
  if (ci != nullptr) {
    HSM_CHECK(ci->messages > 0, DataError, path, ": topic ", info, " has no message");
    const BagCameraInfo k = bag.CameraInfo(*ci, 0);
    const std::string where = internal::Concat(path, ": topic ", info, " message 0: ");
    HSM_CHECK(std::isfinite(k.fx) && k.fx > 0 && std::isfinite(k.fy) && k.fy > 0, DataError, where,
              "no focal length (K[0] ", k.fx, ", K[4] ", k.fy,
              ": an uncalibrated camera?); --camera-info-topic none takes the config's camera:");
    HSM_CHECK(k.width > 0 && k.height > 0, DataError, where, "image size ", k.width, "x", k.height);
    HSM_CHECK(std::isfinite(k.cx) && std::isfinite(k.cy), DataError, where,
              "principal point is not finite");
    seq.camera.fx = k.fx;
    seq.camera.fy = k.fy;
    seq.camera.cx = k.cx;
    seq.camera.cy = k.cy;
    seq.camera.width = k.width;
    seq.camera.height = k.height;
    seq.camera.Check();
  } else {
    seq.warnings.push_back(internal::Concat(
        path, ": ",
        info == "none" ? std::string("--camera-info-topic none") : "no camera info topic " + info,
        ": the intrinsics are the config's camera: values (fx ", camera.fx, ", fy ", camera.fy,
        ", cx ", camera.cx, ", cy ", camera.cy, ", ", camera.width, "x", camera.height, ")"));
  }
  long rgb_late = 0, depth_late = 0;
  const std::vector<double> rt = TopicStamps(bag, *seq.rgb_topic, &rgb_late);
  const std::vector<double> dt = TopicStamps(bag, *seq.depth_topic, &depth_late);
  const std::pair<long, const BagTopic*> late[] = {{rgb_late, seq.rgb_topic},
                                                   {depth_late, seq.depth_topic}};
  for (const auto& [n, topic] : late)
    if (n > 0)
      seq.warnings.push_back(internal::Concat(path, ": topic ", topic->name, ": ", n,
                                              " message(s) recorded out of header-stamp order, "
                                              "taken in stamp order"));
  seq.rgb_listed = static_cast<int>(rt.size());
  seq.depth_listed = static_cast<int>(dt.size());
  const double w = camera.max_difference_s;
  for (const auto& [r, d] : AssociateStamps(rt, dt, w)) {
    RgbdFrame f;
    f.t_rgb = rt[r];
    f.t_depth = dt[d];
    f.rgb_message = static_cast<long>(r);
    f.depth_message = static_cast<long>(d);
    seq.frames.push_back(f);
  }
  seq.rgb_unmatched = seq.rgb_listed - static_cast<int>(seq.frames.size());
  seq.depth_unmatched = seq.depth_listed - static_cast<int>(seq.frames.size());
  HSM_CHECK(!seq.frames.empty(), DataError, path, ": no colour / depth pair within ", w,
            " s (topic ", seq.rgb_topic->name, " has ", seq.rgb_listed, " messages, ",
            seq.depth_topic->name, " ", seq.depth_listed, ")");
  return seq;
}

namespace {

// A bag's frame i: the two messages decoded, checked as a folder's frame is.
RgbdImages LoadBagFrame(const RgbdSequence& seq, size_t i) {
  const RgbdFrame& f = seq.frames[i];
  const std::string name = seq.dir + ": " + f.Name(i) + ": ";
  const CameraConfig& cam = seq.camera;
  RgbdImages out;
  BagImage rgb = seq.bag->Colour(*seq.rgb_topic, f.rgb_message);
  BagImage depth = seq.bag->Depth(*seq.depth_topic, f.depth_message);
  const std::string rgb_where =
      internal::Concat("topic ", seq.rgb_topic->name, " message ", f.rgb_message);
  const std::string depth_where =
      internal::Concat("topic ", seq.depth_topic->name, " message ", f.depth_message);
  HSM_CHECK(rgb.mat.size() == depth.mat.size(), DataError, name, rgb_where, " is ", rgb.mat.cols,
            "x", rgb.mat.rows, ", ", depth_where, " ", depth.mat.cols, "x", depth.mat.rows);
  HSM_CHECK(rgb.mat.cols == cam.width && rgb.mat.rows == cam.height, DataError, name, rgb_where,
            ": images are ", rgb.mat.cols, "x", rgb.mat.rows, ", the camera says ", cam.width, "x",
            cam.height);
  out.valid_depth = cv::countNonZero(depth.mat);
  HSM_CHECK(out.valid_depth > 0, DataError, name, depth_where, ": no valid depth pixel");
  out.depth_m = std::move(depth.mat);
  out.rgb = std::move(rgb.mat);
  return out;
}

}  // namespace

RgbdImages LoadRgbdFrame(const RgbdSequence& seq, size_t i) {
  HSM_CHECK(i < seq.frames.size(), DataError, seq.dir, ": frame ", i, " out of range (",
            seq.frames.size(), " frames)");
  if (seq.bag) return LoadBagFrame(seq, i);
  const RgbdFrame& f = seq.frames[i];
  const std::string name = seq.dir + ": " + f.Name(i) + ": ";
  const CameraConfig& cam = seq.camera;
  const std::string rgb_path = JoinPath(seq.dir, f.rgb_path);
  const std::string depth_path = JoinPath(seq.dir, f.depth_path);
  HSM_CHECK(FileExists(rgb_path), DataError, name, f.rgb_path, ": no such file");
  HSM_CHECK(FileExists(depth_path), DataError, name, f.depth_path, ": no such file");
  RgbdImages out;
  cv::Mat rgb = ReadFrameImage(rgb_path, name + f.rgb_path);
  HSM_CHECK(rgb.depth() == CV_8U, DataError, name, f.rgb_path,
            ": colour must be 8 bits per channel");
  if (rgb.channels() == 1)
    cv::cvtColor(rgb, rgb, cv::COLOR_GRAY2BGR);
  else if (rgb.channels() == 4)
    cv::cvtColor(rgb, rgb, cv::COLOR_BGRA2BGR);
  HSM_CHECK(rgb.channels() == 3, DataError, name, f.rgb_path, ": ", rgb.channels(),
            " channels (expected 1, 3 or 4)");
  const cv::Mat depth = ReadFrameImage(depth_path, name + f.depth_path);
  HSM_CHECK(depth.depth() == CV_16U && depth.channels() == 1, DataError, name, f.depth_path,
            ": depth must be a 16-bit single-channel PNG (got ",
            depth.depth() == CV_8U ? "8" : "non-16", "-bit, ", depth.channels(), " channel",
            depth.channels() == 1 ? "" : "s", ")");
  HSM_CHECK(rgb.size() == depth.size(), DataError, name, "rgb is ", rgb.cols, "x", rgb.rows,
            ", depth ", depth.cols, "x", depth.rows);
  HSM_CHECK(rgb.cols == cam.width && rgb.rows == cam.height, DataError, name, "images are ",
            rgb.cols, "x", rgb.rows, ", the camera config says ", cam.width, "x", cam.height);
  out.valid_depth = cv::countNonZero(depth);
  HSM_CHECK(out.valid_depth > 0, DataError, name, f.depth_path, ": no valid depth pixel");
  depth.convertTo(out.depth_m, CV_32F, 1.0 / cam.depth_scale);
  out.rgb = std::move(rgb);
  return out;
}

FrameScan ForEachRgbdFrame(const RgbdSequence& seq, bool skip_bad,
                           const std::function<void(size_t, const RgbdImages&)>& fn) {
  FrameScan scan;
  for (size_t i = 0; i < seq.frames.size(); ++i) {
    RgbdImages img;
    try {
      img = LoadRgbdFrame(seq, i);
    } catch (const DataError& e) {
      if (!skip_bad) throw;
      ++scan.skipped;
      scan.skipped_reasons.push_back(e.what());
      continue;
    }
    ++scan.loaded;
    fn(i, img);
  }
  return scan;
}

std::optional<cv::Mat> LoadRenderMask(const RgbdSequence& seq, size_t i, cv::Size size) {
  if (seq.bag) return std::nullopt;  // masks are the renderer's, beside a folder
  char stamp[64];
  std::snprintf(stamp, sizeof stamp, "%.6f", seq.frames[i].t_rgb);
  const std::string path = JoinPath(seq.dir, std::string("mask/").append(stamp).append(".png"));
  if (!FileExists(path)) return std::nullopt;
  cv::Mat mask = ReadFrameImage(path, path);
  HSM_CHECK(mask.type() == CV_8UC1 && mask.size() == size, DataError, path,
            ": a mask must be an 8-bit single-channel PNG of the frame's size");
  return mask;
}

cv::Mat EncodeDepth(const cv::Mat& depth_m, double depth_scale) {
  HSM_CHECK(depth_m.type() == CV_32FC1, DataError, "depth must be CV_32FC1 metres");
  HSM_CHECK(std::isfinite(depth_scale) && depth_scale > 0, DataError,
            "depth_scale must be > 0, got ", depth_scale);
  cv::Mat out(depth_m.size(), CV_16UC1);
  for (int y = 0; y < depth_m.rows; ++y) {
    const float* s = depth_m.ptr<float>(y);
    uint16_t* d = out.ptr<uint16_t>(y);
    for (int x = 0; x < depth_m.cols; ++x) {
      const double v = s[x];
      d[x] = !(std::isfinite(v) && v > 0)
                 ? 0
                 : static_cast<uint16_t>(std::min(65535.0, std::round(v * depth_scale)));
    }
  }
  return out;
}

RgbdSequenceWriter::RgbdSequenceWriter(const std::string& dir, const CameraConfig& camera)
    : dir_(dir), camera_(camera) {
  camera_.Check();
  MakeDirs(JoinPath(dir_, "rgb"));
  MakeDirs(JoinPath(dir_, "depth"));
}

namespace {

std::string Stamp(double t) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.6f", t);
  return buf;
}

}  // namespace

void RgbdSequenceWriter::Write(double t, const cv::Mat& bgr, const cv::Mat& depth_m) {
  HSM_CHECK(!closed_, DataError, dir_, ": the writer is closed");
  HSM_CHECK(std::isfinite(t), DataError, dir_, ": timestamp ", t, " is not finite");
  // The files are named by the stamp to 1 us: the names' values must increase (compared as
  // numbers: "10.000000" sorts before "9.500000" as text).
  HSM_CHECK(times_.empty() || std::strtod(Stamp(t).c_str(), nullptr) >
                                  std::strtod(Stamp(times_.back()).c_str(), nullptr),
            DataError, dir_, ": timestamp ", Stamp(t), " does not follow ", Stamp(times_.back()));
  HSM_CHECK(bgr.type() == CV_8UC3 || bgr.type() == CV_8UC1, DataError, dir_, ": frame at ",
            Stamp(t), ": colour must be CV_8UC3 or CV_8UC1");
  HSM_CHECK(bgr.cols == camera_.width && bgr.rows == camera_.height && depth_m.size() == bgr.size(),
            DataError, dir_, ": frame at ", Stamp(t), ": images must be ", camera_.width, "x",
            camera_.height);
  WritePng(JoinPath(dir_, "rgb/" + Stamp(t) + ".png"), bgr);
  WritePng(JoinPath(dir_, "depth/" + Stamp(t) + ".png"), EncodeDepth(depth_m, camera_.depth_scale));
  times_.push_back(t);
}

void RgbdSequenceWriter::Close() {
  if (closed_) return;
  closed_ = true;
  auto list = [&](const char* what, const char* sub) {
    std::string s = std::string("# ") + what + " (hsm, TUM RGB-D layout)\n# timestamp filename\n";
    for (double t : times_) s += Stamp(t) + " " + sub + "/" + Stamp(t) + ".png\n";
    return s;
  };
  AtomicWriteFile(JoinPath(dir_, "rgb.txt"), list("color images", "rgb"));
  AtomicWriteFile(JoinPath(dir_, "depth.txt"), list("depth maps", "depth"));
  const CameraConfig& c = camera_;
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "# Camera of this sequence (lib/hsm/io/rgbd_sequence.h).\ncamera:\n"
                "  fx: %.17g\n  fy: %.17g\n  cx: %.17g\n  cy: %.17g\n  width: %d\n  height: %d\n"
                "  depth_scale: %.17g\n  height_m: %.17g\n  pitch_deg: %.17g\n"
                "  roll_deg: %.17g\n  max_difference_s: %.17g\n",
                c.fx, c.fy, c.cx, c.cy, c.width, c.height, c.depth_scale, c.height_m, c.pitch_deg,
                c.roll_deg, c.max_difference_s);
  AtomicWriteFile(JoinPath(dir_, "camera.yaml"), buf);
}

PointCloud RgbdToCloud(const RgbdImages& im, const CameraConfig& k) {
  HSM_CHECK(im.depth_m.type() == CV_32FC1 && im.rgb.type() == CV_8UC3 &&
                im.depth_m.size() == im.rgb.size(),
            DataError, "an RGB-D frame needs CV_32FC1 depth and CV_8UC3 colour of one size");
  PointCloud c;
  c.width = im.depth_m.cols;
  c.height = im.depth_m.rows;
  const size_t n = static_cast<size_t>(c.width) * c.height;
  c.xyz.assign(3 * n, std::numeric_limits<float>::quiet_NaN());
  c.rgb.resize(n);
  for (int v = 0; v < c.height; ++v) {
    for (int u = 0; u < c.width; ++u) {
      const size_t i = static_cast<size_t>(v) * c.width + u;
      const cv::Vec3b b = im.rgb.at<cv::Vec3b>(v, u);
      c.rgb[i] = (uint32_t{b[2]} << 16) | (uint32_t{b[1]} << 8) | b[0];
      const float z = im.depth_m.at<float>(v, u);
      if (!(z > 0) || !std::isfinite(z)) continue;
      c.xyz[3 * i] = static_cast<float>((u - k.cx) * z / k.fx);
      c.xyz[3 * i + 1] = static_cast<float>((v - k.cy) * z / k.fy);
      c.xyz[3 * i + 2] = z;
    }
  }
  return c;
}

}  // namespace hsm::io
