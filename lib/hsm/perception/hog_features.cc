#include "hsm/perception/hog_features.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "hsm/core/error.h"

namespace hsm::perception {

void HogOptions::Check() const {
  HSM_CHECK(cell_px >= 2 && cell_px <= 64, ConfigError, "hog.cell_px must be in 2..64, got ",
            cell_px);
  HSM_CHECK(window_w >= 2 * cell_px && window_h >= 2 * cell_px && window_w % cell_px == 0 &&
                window_h % cell_px == 0 && window_w <= 512 && window_h <= 1024,
            ConfigError,
            "hog.window_w and hog.window_h must be multiples of hog.cell_px, at least two cells "
            "(and at most 512 x 1024), got ",
            window_w, " x ", window_h, " with cells of ", cell_px);
  HSM_CHECK(bins >= 2 && bins <= 36, ConfigError, "hog.bins must be in 2..36, got ", bins);
  HSM_CHECK(channels == "depth" || channels == "intensity" || channels == "both", ConfigError,
            "hog.channels must be depth, intensity or both, got '", channels, "'");
  HSM_CHECK(std::isfinite(depth_range_m) && depth_range_m > 0, ConfigError,
            "hog.depth_range_m must be > 0, got ", depth_range_m);
}

int HogOptions::Dim() const {
  return HogDescriptor::SizeOf(window_w, window_h, cell_px, bins) * (channels == "both" ? 2 : 1);
}

Json HogOptions::ToJson() const {
  return {{"window_w", window_w}, {"window_h", window_h}, {"cell_px", cell_px},
          {"bins", bins},         {"channels", channels}, {"depth_range_m", depth_range_m}};
}

HogOptions HogOptions::FromJson(const Json& j) {
  HogOptions o;
  try {
    o.window_w = j.at("window_w").get<int>();
    o.window_h = j.at("window_h").get<int>();
    o.cell_px = j.at("cell_px").get<int>();
    o.bins = j.at("bins").get<int>();
    o.channels = j.at("channels").get<std::string>();
    o.depth_range_m = j.at("depth_range_m").get<double>();
  } catch (const Json::exception& e) {
    throw DataError(std::string("HOG options: ").append(e.what()));
  }
  try {
    o.Check();
  } catch (const ConfigError& e) {
    throw DataError(e.what());
  }
  return o;
}

void ReadHogOptions(const Config& c, HogOptions* o) {
  c.Get("window_w", &o->window_w);
  c.Get("window_h", &o->window_h);
  c.Get("cell_px", &o->cell_px);
  c.Get("bins", &o->bins);
  c.Get("channels", &o->channels);
  c.Get("depth_range_m", &o->depth_range_m);
  o->Check();
}

HogExtractor::HogExtractor(const HogOptions& o) : o_(o) {
  o_.Check();
  depth_ = o_.channels != "intensity";
  intensity_ = o_.channels != "depth";
  hog_ = std::make_shared<const HogDescriptor>(o_.window_w, o_.window_h, o_.cell_px, o_.bins);
}

int HogExtractor::dim() const { return o_.Dim(); }

cv::Rect HogExtractor::Window(const cv::Rect& box, const cv::Size& image) const {
  HSM_CHECK(box.width > 0 && box.height > 0, DataError, "HOG: empty detection box");
  // Grow the short side about the centre to the window's aspect.
  double w = box.width, h = box.height;
  const double aspect = static_cast<double>(o_.window_w) / o_.window_h;
  if (w / h < aspect)
    w = h * aspect;
  else
    h = w / aspect;
  const double cx = box.x + box.width / 2.0, cy = box.y + box.height / 2.0;
  cv::Rect r(static_cast<int>(std::lround(cx - w / 2)), static_cast<int>(std::lround(cy - h / 2)),
             std::max(1, static_cast<int>(std::lround(w))),
             std::max(1, static_cast<int>(std::lround(h))));
  r &= cv::Rect(0, 0, image.width, image.height);
  HSM_CHECK(r.area() > 0, DataError, "HOG: the detection box ", box.x, ",", box.y, " ", box.width,
            "x", box.height, " lies outside the ", image.width, "x", image.height, " image");
  return r;
}

cv::Mat HogExtractor::DepthCrop(const cv::Mat& depth_m, const HumanDetection& d) const {
  HSM_CHECK(depth_m.type() == CV_32FC1, DataError, "HOG: depth must be CV_32FC1 metres");
  HSM_CHECK(d.mask.empty() || (d.mask.type() == CV_8UC1 && d.mask.size() == depth_m.size()),
            DataError, "HOG: the detection's mask must be CV_8UC1 of the depth's size");
  const cv::Rect r = Window(d.box, depth_m.size());
  // The window sampled straight at the HOG window's size (nearest pixel, as a nearest-neighbour
  // resize would: no full-resolution crop is made), then the median of its body pixels.
  const int ww = o_.window_w, wh = o_.window_h;
  const double fx = static_cast<double>(r.width) / ww, fy = static_cast<double>(r.height) / wh;
  std::vector<int> col(ww);
  for (int x = 0; x < ww; ++x)
    col[x] = r.x + std::min(r.width - 1, static_cast<int>(std::floor(x * fx)));
  cv::Mat zs(wh, ww, CV_32FC1, cv::Scalar(0));
  std::vector<float> z;
  z.reserve(static_cast<size_t>(ww) * wh);
  for (int y = 0; y < wh; ++y) {
    const int v = r.y + std::min(r.height - 1, static_cast<int>(std::floor(y * fy)));
    const float* row = depth_m.ptr<float>(v);
    const uint8_t* m = d.mask.empty() ? nullptr : d.mask.ptr<uint8_t>(v);
    float* out = zs.ptr<float>(y);
    for (int x = 0; x < ww; ++x) {
      const int u = col[x];
      if ((m == nullptr || m[u]) && row[u] > 0) {
        out[x] = row[u];
        z.push_back(row[u]);
      }
    }
  }
  cv::Mat crop(wh, ww, CV_8UC1, cv::Scalar(0));
  if (!z.empty()) {
    std::nth_element(z.begin(), z.begin() + z.size() / 2, z.end());
    const float med = z[z.size() / 2], scale = static_cast<float>(255.0 / o_.depth_range_m);
    for (int y = 0; y < wh; ++y) {
      const float* in = zs.ptr<float>(y);
      uint8_t* out = crop.ptr<uint8_t>(y);
      for (int x = 0; x < ww; ++x)
        if (in[x] > 0)
          out[x] = static_cast<uint8_t>(std::clamp(128.0f + scale * (in[x] - med), 1.0f, 255.0f));
    }
  }
  return crop;
}

cv::Mat HogExtractor::IntensityCrop(const cv::Mat& image, const HumanDetection& d) const {
  HSM_CHECK(image.type() == CV_8UC3 || image.type() == CV_8UC1, DataError,
            "HOG: the image must be CV_8UC3 (BGR) or CV_8UC1");
  const cv::Rect r = Window(d.box, image.size());
  // Resized first, then converted: the colour conversion runs on the window's pixels only.
  cv::Mat small, out;
  cv::resize(image(r), small, cv::Size(o_.window_w, o_.window_h), 0, 0, cv::INTER_LINEAR);
  if (small.type() == CV_8UC3)
    cv::cvtColor(small, out, cv::COLOR_BGR2GRAY);
  else
    out = small;
  return out;
}

void HogExtractor::Compute(const cv::Mat& depth_m, const cv::Mat& image, const HumanDetection& d,
                           std::vector<float>* out) const {
  out->clear();
  out->reserve(static_cast<size_t>(dim()));
  std::vector<float> h;
  if (depth_) {
    hog_->Compute(DepthCrop(depth_m, d), &h);
    out->insert(out->end(), h.begin(), h.end());
  }
  if (intensity_) {
    HSM_CHECK(!image.empty(), DataError, "HOG: hog.channels '", o_.channels,
              "' needs the colour image");
    HSM_CHECK(image.size() == depth_m.size(), DataError, "HOG: the image is ", image.cols, "x",
              image.rows, ", the depth ", depth_m.cols, "x", depth_m.rows);
    hog_->Compute(IntensityCrop(image, d), &h);
    out->insert(out->end(), h.begin(), h.end());
  }
}

int ViewSegment(double view_deg, int segments) {
  HSM_CHECK(segments >= 1 && std::isfinite(view_deg), DataError, "ViewSegment: bad arguments ",
            view_deg, ", ", segments);
  const double width = 360.0 / segments;
  double a = std::fmod(view_deg + width / 2, 360.0);
  if (a < 0) a += 360.0;
  return std::min(segments - 1, static_cast<int>(a / width));
}

}  // namespace hsm::perception
