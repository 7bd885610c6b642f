#include "hsm/io/washington_crop.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <limits>

#include "hsm/core/error.h"
#include "hsm/core/file.h"
#include "hsm/io/image.h"
#include "hsm/io/text_lines.h"

namespace hsm::io {

WashingtonView ReadWashingtonView(const std::string& prefix, const WashingtonIntrinsics& k) {
  WashingtonView v;
  v.prefix = prefix;
  // <category>_<instance>_<video>_<frame>_ : the last two numbers, the instance before them.
  const std::string base = std::filesystem::path(prefix + "x").filename().string();
  std::vector<std::string> parts;
  for (size_t a = 0, b; (b = base.find('_', a)) != std::string::npos; a = b + 1)
    parts.push_back(base.substr(a, b - a));
  HSM_CHECK(parts.size() >= 4 && ParseInt(parts[parts.size() - 2], &v.video) &&
                ParseInt(parts[parts.size() - 1], &v.frame),
            DataError, prefix,
            "depthcrop.png: the name must be <category>_<instance>_<video>_<frame>_depthcrop.png");
  for (size_t i = 0; i + 3 < parts.size(); ++i) v.category += (i ? "_" : "") + parts[i];
  v.instance = v.category + "_" + parts[parts.size() - 3];

  const std::string depth_path = prefix + "depthcrop.png";
  const cv::Mat depth = ReadPng(depth_path);
  HSM_CHECK(depth.type() == CV_16UC1, DataError, depth_path,
            ": the depth crop must be 16-bit grey (millimetres)");
  const cv::Mat colour = ReadPng(prefix + "crop.png");
  const cv::Mat mask = ReadPng(prefix + "maskcrop.png");
  for (const auto& [m, name] : {std::pair{&colour, "crop.png"}, std::pair{&mask, "maskcrop.png"}})
    HSM_CHECK(m->size() == depth.size(), DataError, prefix, name, ": ", m->cols, " x ", m->rows,
              ", the depth crop is ", depth.cols, " x ", depth.rows);
  HSM_CHECK(colour.type() == CV_8UC3 || colour.type() == CV_8UC1, DataError, prefix,
            "crop.png: must be 8-bit colour or grey");
  HSM_CHECK(mask.depth() == CV_8U && mask.channels() == 1, DataError, prefix,
            "maskcrop.png: must be an 8-bit (or 1-bit) grey mask");
  const std::string loc_path = prefix + "loc.txt";
  std::string loc = ReadTextFile(loc_path);
  while (!loc.empty() && (loc.back() == '\n' || loc.back() == '\r' || loc.back() == ' '))
    loc.pop_back();
  const size_t comma = loc.find(',');
  HSM_CHECK(comma != std::string::npos && ParseInt(std::string_view(loc).substr(0, comma), &v.x0) &&
                ParseInt(std::string_view(loc).substr(comma + 1), &v.y0) && v.x0 >= 0 &&
                v.y0 >= 0 && v.x0 + depth.cols <= 640 && v.y0 + depth.rows <= 480,
            DataError, loc_path,
            ": expected \"X,Y\", the crop's corner inside the 640 x 480 frame, got '", loc, "'");

  PointCloud& c = v.cloud;
  c.width = depth.cols;
  c.height = depth.rows;
  const size_t n = static_cast<size_t>(c.width) * static_cast<size_t>(c.height);
  c.xyz.assign(3 * n, std::numeric_limits<float>::quiet_NaN());
  c.rgb.resize(n);
  c.label.resize(n);
  for (int r = 0; r < c.height; ++r)
    for (int col = 0; col < c.width; ++col) {
      const size_t i = static_cast<size_t>(r) * c.width + col;
      const uint16_t mm = depth.at<uint16_t>(r, col);
      if (mm > 0) {
        const double z = mm / 1000.0;
        c.xyz[3 * i] = static_cast<float>((v.x0 + col - k.cx_px) * z / k.f_px);
        c.xyz[3 * i + 1] = static_cast<float>((v.y0 + r - k.cy_px) * z / k.f_px);
        c.xyz[3 * i + 2] = static_cast<float>(z);
      }
      uint32_t rgb = 0;
      if (colour.channels() == 3) {
        const cv::Vec3b b = colour.at<cv::Vec3b>(r, col);  // BGR
        rgb = (uint32_t{b[2]} << 16) | (uint32_t{b[1]} << 8) | b[0];
      } else {
        const uint8_t g = colour.at<uint8_t>(r, col);
        rgb = (uint32_t{g} << 16) | (uint32_t{g} << 8) | g;
      }
      c.rgb[i] = rgb;
      c.label[i] = mask.at<uint8_t>(r, col) != 0;
    }
  return v;
}

std::vector<std::string> FindWashingtonViews(const std::string& root) {
  const std::string suffix = "depthcrop.png";
  std::vector<std::string> out;
  HSM_CHECK(std::filesystem::is_directory(root), DataError, root, ": not a folder");
  for (const auto& e : std::filesystem::recursive_directory_iterator(
           root, std::filesystem::directory_options::follow_directory_symlink)) {
    const std::string p = e.path().string();
    if (e.is_regular_file() && p.size() > suffix.size() &&
        p.compare(p.size() - suffix.size(), suffix.size(), suffix) == 0)
      out.push_back(p.substr(0, p.size() - suffix.size()));
  }
  HSM_CHECK(!out.empty(), DataError, root, ": no *_depthcrop.png view below this folder");
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace hsm::io
