#include "hsm/viz/sim_snapshot.h"

#include <algorithm>
#include <cmath>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "hsm/core/distribution.h"
#include "hsm/core/error.h"
#include "hsm/core/file.h"
#include "hsm/core/time.h"
#include "hsm/io/image.h"
#include "hsm/viz/render.h"

namespace hsm::viz {
namespace {

const cv::Scalar kInk(0, 0, 0);
const cv::Scalar kNoInfo(170, 170, 170);
const cv::Scalar kRobot(160, 160, 0);  // teal (BGR): no context colour uses it
constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;

cv::Scalar Tinted(const std::array<uint8_t, 3>& rgb, double a) {
  auto mix = [&](uint8_t v) { return static_cast<double>(std::lround(a * v + (1 - a) * 255)); };
  return cv::Scalar(mix(rgb[2]), mix(rgb[1]), mix(rgb[0]));
}

}  // namespace

void RenderSimSnapshot(const sim::SnapshotView& v, const std::string& png_path) {
  const grid::OccupancyGrid& occ = v.world->map;
  const int w = occ.width(), h = occ.height();
  const double scale = std::max(1.0, 900.0 / std::max(w, h));
  const int iw = static_cast<int>(std::lround(w * scale)),
            ih = static_cast<int>(std::lround(h * scale));
  const LabelSet& labels = v.world->labels;
  const int k = labels.size();
  const int panel = 190;
  cv::Mat img(std::max(ih, 40 + 22 * (k + 6)), iw + panel, CV_8UC3, cv::Scalar(255, 255, 255));
  cv::Mat map(h, w, CV_8UC3);
  for (int iy = 0; iy < h; ++iy)
    for (int ix = 0; ix < w; ++ix) {
      const int8_t c = occ.AtUnchecked(ix, iy);
      const cv::Vec3b col = c == 100 ? cv::Vec3b(0, 0, 0)
                            : c == 0 ? cv::Vec3b(255, 255, 255)
                                     : cv::Vec3b(120, 120, 120);
      map.at<cv::Vec3b>(h - 1 - iy, ix) = col;
    }
  cv::Mat scaled;
  cv::resize(map, scaled, cv::Size(iw, ih), 0, 0, cv::INTER_NEAREST);
  scaled.copyTo(img(cv::Rect(0, 0, iw, ih)));
  auto px = [&](double x, double y) {
    const Eigen::Vector2d g = occ.WorldToGrid(x, y);
    return cv::Point(static_cast<int>(std::lround(g.x() * scale)),
                     static_cast<int>(std::lround((h - g.y()) * scale)));
  };
  // The robot's path of the day.
  if (v.path_today && v.path_today->size() >= 2) {
    std::vector<cv::Point> pts;
    for (const auto& p : *v.path_today) pts.push_back(px(p.x(), p.y()));
    cv::polylines(img, pts, false, kRobot, 2, cv::LINE_AA);
  }
  // Service points.
  for (const auto& s : v.world->service_points) {
    const cv::Point c = px(s.pose.x, s.pose.y);
    cv::rectangle(img, c - cv::Point(7, 7), c + cv::Point(7, 7), cv::Scalar(60, 60, 60), 2);
    cv::putText(img, s.name, c + cv::Point(10, -8), kFont, 0.5, kInk, 1, cv::LINE_AA);
  }
  // PSLs by the Instant map's most likely context.
  std::vector<double> p(k);
  for (size_t i = 0; i < v.world->psls.size(); ++i) {
    const auto& psl = v.world->psls[i];
    const cv::Point c = px(psl.pose.x, psl.pose.y);
    cv::Scalar col = kNoInfo;
    if (v.mapper->Estimate(static_cast<int>(i), v.t, p)) {
      const double conf = k > 1 ? 1.0 - Entropy(p) / std::log(static_cast<double>(k)) : 1.0;
      col = Tinted(ContextColour(Argmax(p)), 0.35 + 0.65 * std::clamp(conf, 0.0, 1.0));
    }
    cv::circle(img, c, 9, col, cv::FILLED, cv::LINE_AA);
    cv::circle(img, c, 9, kInk, 1, cv::LINE_AA);
    cv::putText(img, psl.name, c + cv::Point(11, 5), kFont, 0.5, kInk, 1, cv::LINE_AA);
  }
  // The robot and its heading.
  const cv::Point r = px(v.robot.x, v.robot.y);
  cv::circle(img, r, 8, kRobot, cv::FILLED, cv::LINE_AA);
  cv::line(img, r,
           r + cv::Point(static_cast<int>(16 * std::cos(v.robot.theta)),
                         static_cast<int>(-16 * std::sin(v.robot.theta))),
           kInk, 2, cv::LINE_AA);
  // Legend.
  const int x0 = iw + 12, box = 14;
  int y = 14;
  for (int i = 0; i < k; ++i) {
    cv::rectangle(img, cv::Rect(x0, y, box, box), Tinted(ContextColour(i), 1.0), cv::FILLED);
    cv::putText(img, labels.name(i), cv::Point(x0 + box + 6, y + box - 2), kFont, 0.5, kInk, 1,
                cv::LINE_AA);
    y += box + 8;
  }
  cv::rectangle(img, cv::Rect(x0, y, box, box), kNoInfo, cv::FILLED);
  cv::putText(img, "no information", cv::Point(x0 + box + 6, y + box - 2), kFont, 0.5, kInk, 1,
              cv::LINE_AA);
  y += box + 8;
  cv::rectangle(img, cv::Rect(x0, y, box, box), kRobot, cv::FILLED);
  cv::putText(img, "robot, path", cv::Point(x0 + box + 6, y + box - 2), kFont, 0.5, kInk, 1,
              cv::LINE_AA);
  y += box + 20;
  cv::putText(img, FormatDayTime(v.t), cv::Point(x0, y), kFont, 0.5, kInk, 1, cv::LINE_AA);
  y += 20;
  cv::putText(img, std::string("policy ").append(sim::PolicyName(v.policy)), cv::Point(x0, y),
              kFont, 0.5, kInk, 1, cv::LINE_AA);
  io::WritePng(png_path, img);
}

}  // namespace hsm::viz
