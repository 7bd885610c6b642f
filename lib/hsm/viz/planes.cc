#include "hsm/viz/planes.h"

#include <algorithm>
#include <cstdio>
#include <iterator>
#include <opencv2/imgproc.hpp>

#include "hsm/core/error.h"
#include "hsm/io/image.h"

namespace hsm::viz {
namespace {

cv::Vec3b KindColour(perception::PlaneKind k, size_t index) {  // BGR
  switch (k) {
    case perception::PlaneKind::kFloor:
      return {40, 170, 220};
    case perception::PlaneKind::kWall:
      return {200, 120, 40};
    case perception::PlaneKind::kTable:
      return {60, 190, 60};
    case perception::PlaneKind::kOther:
      break;
  }
  static const cv::Vec3b kOthers[] = {{180, 80, 170}, {220, 150, 230}, {130, 40, 120}};
  return kOthers[index % 3];
}

}  // namespace

void RenderPlanes(const io::PointCloud& c, const perception::PlaneSegmentation& s,
                  const std::vector<perception::ObjectProposal>& objects, const std::string& title,
                  const std::string& path, const std::vector<std::string>& classes) {
  HSM_CHECK(c.organised(), DataError, "RenderPlanes: the cloud is not organised (", c.width, " x ",
            c.height, ")");
  cv::Mat img(c.height, c.width, CV_8UC3, cv::Scalar(0, 0, 0));
  for (size_t i = 0; i < c.size(); ++i) {
    cv::Vec3b& px = img.at<cv::Vec3b>(static_cast<int>(i / c.width), static_cast<int>(i % c.width));
    if (!c.rgb.empty()) {
      const uint32_t v = c.rgb[i];
      px = cv::Vec3b(static_cast<uint8_t>((v & 255) * 2 / 5),
                     static_cast<uint8_t>(((v >> 8) & 255) * 2 / 5),
                     static_cast<uint8_t>(((v >> 16) & 255) * 2 / 5));
    } else if (c.Valid(i)) {
      px = cv::Vec3b(70, 70, 70);
    }
  }
  for (size_t k = 0; k < s.planes.size(); ++k) {
    const cv::Vec3b colour = KindColour(s.planes[k].kind, k);
    for (int i : s.planes[k].inliers) img.at<cv::Vec3b>(i / c.width, i % c.width) = colour;
  }
  for (size_t k = 0; k < s.planes.size(); ++k) {
    const perception::Plane& p = s.planes[k];
    // The label at the inliers' mean pixel.
    double u = 0, v = 0;
    for (int i : p.inliers) u += i % c.width, v += i / c.width;
    u /= static_cast<double>(p.inliers.size());
    v /= static_cast<double>(p.inliers.size());
    char text[64];
    std::snprintf(text, sizeof text, "%s %.2f m",
                  std::string(perception::PlaneKindName(p.kind)).c_str(), p.height_m);
    const cv::Point at(std::clamp(static_cast<int>(u) - 30, 0, c.width - 60),
                       std::clamp(static_cast<int>(v), 12, c.height - 4));
    cv::putText(img, text, at, cv::FONT_HERSHEY_SIMPLEX, 0.4, cv::Scalar(0, 0, 0), 3, cv::LINE_AA);
    cv::putText(img, text, at, cv::FONT_HERSHEY_SIMPLEX, 0.4, cv::Scalar(255, 255, 255), 1,
                cv::LINE_AA);
  }
  // Objects in warm and bright colours, one after another, so that touching proposals part.
  static const cv::Vec3b kObjects[] = {
      {60, 60, 230}, {0, 150, 255}, {230, 220, 40}, {200, 80, 255}, {40, 240, 240}};
  for (size_t k = 0; k < objects.size(); ++k) {
    const cv::Vec3b colour = kObjects[k % std::size(kObjects)];
    int u0 = c.width, v0 = c.height, u1 = -1, v1 = -1;
    for (int i : objects[k].points) {
      const int u = i % c.width, v = i / c.width;
      img.at<cv::Vec3b>(v, u) = colour;
      u0 = std::min(u0, u), v0 = std::min(v0, v), u1 = std::max(u1, u), v1 = std::max(v1, v);
    }
    if (u1 < 0) continue;
    cv::rectangle(img, cv::Rect(u0, v0, u1 - u0 + 1, v1 - v0 + 1), cv::Scalar(255, 255, 255), 1);
    std::string text = "object " + std::to_string(k);
    if (k < classes.size() && !classes[k].empty()) text += ": " + classes[k];
    const cv::Point at(u0, std::max(12, v0 - 3));
    cv::putText(img, text, at, cv::FONT_HERSHEY_SIMPLEX, 0.4, cv::Scalar(0, 0, 0), 3, cv::LINE_AA);
    cv::putText(img, text, at, cv::FONT_HERSHEY_SIMPLEX, 0.4, cv::Scalar(255, 255, 255), 1,
                cv::LINE_AA);
  }
  const std::string head =
      title + (s.floor ? "  (heights above the floor)" : "  (heights below the camera)");
  cv::putText(img, head, cv::Point(6, 16), cv::FONT_HERSHEY_SIMPLEX, 0.45, cv::Scalar(0, 0, 0), 3,
              cv::LINE_AA);
  cv::putText(img, head, cv::Point(6, 16), cv::FONT_HERSHEY_SIMPLEX, 0.45,
              cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
  io::WritePng(path, img);
}

}  // namespace hsm::viz
