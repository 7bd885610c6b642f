#include "hsm/eval/render.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "hsm/core/error.h"
#include "hsm/core/file.h"
#include "hsm/core/time.h"

namespace hsm::eval {

std::array<uint8_t, 3> ContextColour(int i) {
  static const std::array<uint8_t, 3> kPalette[] = {
      {31, 119, 180}, {255, 127, 14},  {44, 160, 44},   {148, 103, 189},
      {214, 39, 40},  {140, 86, 75},   {227, 119, 194}, {188, 189, 34},
      {23, 190, 207}, {255, 187, 120}, {152, 223, 138}, {197, 176, 213}};
  return kPalette[i % 12];
}

void RenderGridMap(const mapping::ContextMapper& mapper, const grid::PlaceSet& places,
                   const grid::OccupancyGrid& occ, double t, const std::string& png_path) {
  HSM_CHECK(places.kind() == grid::PlaceSet::Kind::kGrid, ConfigError,
            "rendering needs a grid-mode map (named places have no cells to draw)");
  const int w = occ.width(), h = occ.height();
  const int scale = std::max(1, 960 / std::max(w, h));
  const int k_labels = mapper.k();
  // The map on the left, the legend in a panel on the right.
  int legend_w = 0;
  for (int i = 0; i < k_labels; ++i) {
    int base = 0;
    legend_w = std::max(legend_w, cv::getTextSize(mapper.options().labels.name(i),
                                                  cv::FONT_HERSHEY_SIMPLEX, 0.5, 1, &base)
                                      .width);
  }
  const int panel = legend_w + 40;
  cv::Mat img(std::max(h * scale, 30 + 20 * (k_labels + 3)), w * scale + panel, CV_8UC3,
              cv::Scalar(255, 255, 255));
  const int k = mapper.k();
  // Per place cell: colour or "no information".
  std::vector<int> best(places.size(), -1);
  std::vector<double> conf(places.size(), 0.0);
  std::vector<double> p(k);
  for (grid::CellId c : mapper.KnownCells()) {
    if (c < 0 || c >= places.size() || !mapper.Estimate(c, t, p)) continue;
    best[c] = Argmax(p);
    conf[c] = k > 1 ? 1.0 - Entropy(p) / std::log(static_cast<double>(k)) : 1.0;
  }
  for (int iy = 0; iy < h; ++iy) {
    for (int ix = 0; ix < w; ++ix) {
      cv::Vec3b bgr;
      if (occ.IsOccupied(ix, iy)) {
        bgr = {0, 0, 0};
      } else {
        const Eigen::Vector2d xy = occ.CellToWorld(ix, iy);
        auto c = places.CellAt(xy.x(), xy.y());
        if (c && best[*c] >= 0) {
          const auto rgb = ContextColour(best[*c]);
          const double a = 0.35 + 0.65 * std::clamp(conf[*c], 0.0, 1.0);
          auto mix = [&](uint8_t v) {
            return static_cast<uint8_t>(std::lround(a * v + (1 - a) * 255));
          };
          bgr = {mix(rgb[2]), mix(rgb[1]), mix(rgb[0])};
        } else if (occ.IsFree(ix, iy)) {
          bgr = {200, 200, 200};
        } else {
          bgr = {90, 90, 90};
        }
      }
      const int row = (h - 1 - iy) * scale, col = ix * scale;  // grid row 0 is the bottom row
      img(cv::Rect(col, row, scale, scale)).setTo(cv::Scalar(bgr[0], bgr[1], bgr[2]));
    }
  }
  // Legend.
  const int x0 = w * scale + 10, box = 14;
  int y = 10;
  for (int i = 0; i < k; ++i) {
    const auto rgb = ContextColour(i);
    cv::rectangle(img, cv::Rect(x0, y, box, box), cv::Scalar(rgb[2], rgb[1], rgb[0]), cv::FILLED);
    cv::putText(img, mapper.options().labels.name(i), cv::Point(x0 + box + 6, y + box - 2),
                cv::FONT_HERSHEY_SIMPLEX, 0.5, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
    y += box + 6;
  }
  cv::rectangle(img, cv::Rect(x0, y, box, box), cv::Scalar(200, 200, 200), cv::FILLED);
  cv::putText(img, "no information", cv::Point(x0 + box + 6, y + box - 2), cv::FONT_HERSHEY_SIMPLEX,
              0.5, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  y += box + 14;
  cv::putText(img, "pale = uncertain", cv::Point(x0, y + box - 2), cv::FONT_HERSHEY_SIMPLEX, 0.45,
              cv::Scalar(80, 80, 80), 1, cv::LINE_AA);
  y += box + 6;
  cv::putText(img, FormatDayTime(t), cv::Point(x0, y + box - 2), cv::FONT_HERSHEY_SIMPLEX, 0.45,
              cv::Scalar(80, 80, 80), 1, cv::LINE_AA);
  std::vector<uchar> buf;
  HSM_CHECK(cv::imencode(".png", img, buf), IoError, png_path, ": PNG encoding failed");
  AtomicWriteFile(png_path,
                  std::string_view(reinterpret_cast<const char*>(buf.data()), buf.size()));
}

}  // namespace hsm::eval
