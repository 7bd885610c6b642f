#include "hsm/viz/render.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <string_view>
#include <utility>

#include "hsm/core/error.h"
#include "hsm/core/file.h"
#include "hsm/core/time.h"
#include "hsm/io/image.h"

namespace hsm::viz {
namespace {

// Drawing style shared by the pictures: one Hershey font, black text, grey notes.
constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;
const cv::Scalar kInk(0, 0, 0);
const cv::Scalar kNote(80, 80, 80);
const cv::Scalar kNoInfo(200, 200, 200);  // "no information" (BGR)
const cv::Scalar kWhite(255, 255, 255);
const cv::Scalar kFaint(165, 165, 165);  // text of empty cells

cv::Scalar Bgr(const std::array<uint8_t, 3>& rgb) { return cv::Scalar(rgb[2], rgb[1], rgb[0]); }

// rgb faded towards white: a = 1 is the colour itself, a = 0 white (BGR).
cv::Scalar Tint(const std::array<uint8_t, 3>& rgb, double a) {
  auto mix = [&](uint8_t v) { return static_cast<uint8_t>(std::lround(a * v + (1 - a) * 255)); };
  return cv::Scalar(mix(rgb[2]), mix(rgb[1]), mix(rgb[0]));
}

int TextWidth(const std::string& s, double scale, int thickness = 1) {
  int base = 0;
  return cv::getTextSize(s, kFont, scale, thickness, &base).width;
}

// `s` with its baseline starting at p.
void Text(cv::Mat& img, const std::string& s, cv::Point p, double scale, const cv::Scalar& colour,
          int thickness = 1) {
  cv::putText(img, s, p, kFont, scale, colour, thickness, cv::LINE_AA);
}

// `s` in the ASCII that Hershey fonts can draw: known UTF-8 sequences substituted, any other
// non-ASCII character (one UTF-8 sequence) as "?", control characters as spaces.
std::string HersheyText(std::string_view s) {
  static const std::pair<std::string_view, std::string_view> kSubstitutes[] = {
      {"\u00b1", "+/-"},   {"\u2014", "-"},     {"\u2013", "-"},  {"\u2212", "-"},
      {"\u00d7", "x"},     {"\u00b7", "."},     {"\u2022", "*"},  {"\u00b0", " deg"},
      {"\u2026", "..."},   {"\u2264", "<="},    {"\u2265", ">="}, {"\u2260", "!="},
      {"\u2248", "~"},     {"\u2192", "->"},    {"\u2190", "<-"}, {"\u00b5", "u"},
      {"\u03bc", "u"},     {"\u00a0", " "},     {"\u2018", "'"},  {"\u2019", "'"},
      {"\u201c", "\""},    {"\u201d", "\""},    {"\u00e9", "e"},  {"\u00e8", "e"},
      {"\u03b8", "theta"}, {"\u03c3", "sigma"}, {"\u00b2", "^2"}, {"\u00a7", "S"}};
  std::string out;
  size_t i = 0;
  while (i < s.size()) {
    const unsigned char ch = static_cast<unsigned char>(s[i]);
    if (ch < 0x80) {
      out += ch < 0x20 ? ' ' : static_cast<char>(ch);
      ++i;
      continue;
    }
    bool done = false;
    for (const auto& [from, to] : kSubstitutes)
      if (s.substr(i, from.size()) == from) {
        out += to;
        i += from.size();
        done = true;
        break;
      }
    if (done) continue;
    out += '?';
    ++i;  // the lead byte, then its continuation bytes
    while (i < s.size() && (static_cast<unsigned char>(s[i]) & 0xC0) == 0x80) ++i;
  }
  return out;
}

// A plot area: data x in [x0, x1], y in [0, 1], mapped into a rectangle of the image, with its
// axes, ticks every 0.2 in y and at 5 even steps in x, axis labels and a title above.
struct Plot {
  cv::Rect area;
  double x0 = 0, x1 = 1;
  cv::Point At(double x, double y) const {
    const double u = (x - x0) / (x1 - x0);
    return {area.x + static_cast<int>(std::lround(u * area.width)),
            area.y + area.height - static_cast<int>(std::lround(y * area.height))};
  }
  void Frame(cv::Mat& img, const std::string& title, const std::string& xlabel,
             const std::string& ylabel) const {
    cv::rectangle(img, area, kInk, 1);
    char buf[32];
    for (int i = 0; i <= 5; ++i) {
      const double y = i / 5.0;
      const cv::Point p = At(x0, y);
      cv::line(img, p, p + cv::Point(-5, 0), kInk, 1);
      std::snprintf(buf, sizeof buf, "%.1f", y);
      Text(img, buf, p + cv::Point(-40, 5), 0.45, kInk);
      const double x = x0 + (x1 - x0) * i / 5.0;
      const cv::Point q = At(x, 0);
      cv::line(img, q, q + cv::Point(0, 5), kInk, 1);
      std::snprintf(buf, sizeof buf, "%.3g", x);
      Text(img, buf, q + cv::Point(-TextWidth(buf, 0.45) / 2, 22), 0.45, kInk);
    }
    const std::string xl = HersheyText(xlabel), yl = HersheyText(ylabel), t = HersheyText(title);
    Text(img, xl, {area.x + (area.width - TextWidth(xl, 0.55)) / 2, area.y + area.height + 45},
         0.55, kInk);
    Text(img, yl, {area.x - 40, area.y - 12}, 0.55, kInk);
    Text(img, t, {std::max(5, area.x + (area.width - TextWidth(t, 0.6)) / 2), 28}, 0.6, kInk);
  }
};

std::string Percent(double share) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f%%", 100.0 * share);
  return buf;
}

}  // namespace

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
    legend_w = std::max(legend_w, TextWidth(mapper.options().labels.name(i), 0.5));
  }
  const int panel = legend_w + 40;
  cv::Mat img(std::max(h * scale, 30 + 20 * (k_labels + 3)), w * scale + panel, CV_8UC3, kWhite);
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
      cv::Scalar bgr;
      if (occ.IsOccupied(ix, iy)) {
        bgr = kInk;
      } else {
        const Eigen::Vector2d xy = occ.CellToWorld(ix, iy);
        auto c = places.CellAt(xy.x(), xy.y());
        if (c && best[*c] >= 0) {
          bgr = Tint(ContextColour(best[*c]), 0.35 + 0.65 * std::clamp(conf[*c], 0.0, 1.0));
        } else if (occ.IsFree(ix, iy)) {
          bgr = kNoInfo;
        } else {
          bgr = cv::Scalar(90, 90, 90);
        }
      }
      const int row = (h - 1 - iy) * scale, col = ix * scale;  // grid row 0 is the bottom row
      img(cv::Rect(col, row, scale, scale)).setTo(bgr);
    }
  }
  // Legend.
  const int x0 = w * scale + 10, box = 14;
  int y = 10;
  for (int i = 0; i < k; ++i) {
    cv::rectangle(img, cv::Rect(x0, y, box, box), Bgr(ContextColour(i)), cv::FILLED);
    Text(img, mapper.options().labels.name(i), cv::Point(x0 + box + 6, y + box - 2), 0.5, kInk);
    y += box + 6;
  }
  cv::rectangle(img, cv::Rect(x0, y, box, box), kNoInfo, cv::FILLED);
  Text(img, "no information", cv::Point(x0 + box + 6, y + box - 2), 0.5, kInk);
  y += box + 14;
  Text(img, "pale = uncertain", cv::Point(x0, y + box - 2), 0.45, kNote);
  y += box + 6;
  Text(img, FormatDayTime(t), cv::Point(x0, y + box - 2), 0.45, kNote);
  io::WritePng(png_path, img);
}

void RenderConfusionMatrix(const learn::ConfusionMatrix& cm, const std::vector<std::string>& labels,
                           const std::string& title, const std::string& path) {
  const int k = cm.k();
  HSM_CHECK(labels.empty() || static_cast<int>(labels.size()) == k, ConfigError, path,
            ": confusion matrix picture: ", labels.size(), " labels for ", k, " classes");
  // The classes shown: those in truth or prediction.
  std::vector<int> cls;
  std::vector<int64_t> support;
  for (int c = 0; c < k; ++c) {
    const int64_t t = cm.truth_count(c);
    if (t > 0 || cm.predicted_count(c) > 0) {
      cls.push_back(c);
      support.push_back(t);
    }
  }
  const int n = static_cast<int>(cls.size());
  auto name = [&](int c) { return HersheyText(labels.empty() ? std::to_string(c) : labels[c]); };

  constexpr double kLabel = 0.5, kCellText = 0.45, kTitleMax = 0.7, kTitleMin = 0.4;
  constexpr int kPad = 12, kCellH = 44, kBarW = 18, kMaxTitleWidth = 1400;

  // Cells wide enough for "100.0%" and the largest count.
  int cell_w = std::max(64, TextWidth("100.0%", kCellText) + 14);
  for (int t : cls)
    for (int p : cls)
      cell_w = std::max(cell_w, TextWidth(std::to_string(cm.count(t, p)), kCellText) + 14);
  const std::string row_header = "truth (support)";
  int row_w = TextWidth(row_header, kLabel);
  std::vector<std::string> row_text, col_text;
  int col_w = 0;
  for (int i = 0; i < n; ++i) {
    row_text.push_back(name(cls[i]) + " (" + std::to_string(support[i]) + ")");
    col_text.push_back(name(cls[i]));
    row_w = std::max(row_w, TextWidth(row_text.back(), kLabel));
    col_w = std::max(col_w, TextWidth(col_text.back(), kLabel));
  }
  // Column labels horizontal when they fit their cells, else reading upwards.
  const bool vertical = col_w > cell_w - 6;
  const int col_h = vertical ? col_w + 8 : 22;

  // Horizontal layout (before centring): row labels | matrix | colour bar with its ticks.
  const int x0 = kPad + row_w + 8;
  const int x1 = x0 + n * cell_w;
  const int bx = x1 + 24;
  const std::string bar_caption = "row share";
  const int content_w = std::max(bx + kBarW + 6 + TextWidth("100%", kCellText),
                                 bx + TextWidth(bar_caption, kCellText)) +
                        kPad;

  // Title: as large as kTitleMax, smaller down to kTitleMin to fit kMaxTitleWidth (or the content),
  // then widening the picture.
  const std::string title_text = HersheyText(title);
  const std::string sub =
      n == 0 ? std::string("no samples")
             : "N = " + std::to_string(cm.total()) + " samples, accuracy " + Percent(cm.accuracy());
  const int avail = std::max(content_w, kMaxTitleWidth) - 2 * kPad;
  double title_scale = kTitleMax;
  while (title_scale > kTitleMin && TextWidth(title_text, title_scale) > avail)
    title_scale = std::max(kTitleMin, title_scale - 0.02);
  int base = 0;
  const cv::Size title_size = cv::getTextSize(title_text, kFont, title_scale, 1, &base);
  const int width = std::max(
      {n > 0 ? content_w : 0, title_size.width + 2 * kPad, TextWidth(sub, kCellText) + 2 * kPad});
  const int dx = n > 0 ? (width - content_w) / 2 : 0;  // the matrix centred under a wide title

  // Vertical layout: title, subtitle, "prediction", column labels, matrix.
  const int y_title = kPad + title_size.height;
  const int y_sub = y_title + base + 18;
  const int y_axis = y_sub + 26;
  const int y0 = y_axis + 8 + col_h + 4;
  const int bar_h = std::max(n * kCellH, 120);
  const int height = n > 0 ? y0 + std::max(n * kCellH, bar_h + 8) + kPad : y_sub + kPad;
  cv::Mat img(height, width, CV_8UC3, kWhite);

  Text(img, title_text, cv::Point((width - title_size.width) / 2, y_title), title_scale, kInk);
  Text(img, sub, cv::Point((width - TextWidth(sub, kCellText)) / 2, y_sub), kCellText, kNote);
  if (n > 0) {
    const int mx0 = x0 + dx, mx1 = x1 + dx;
    const std::string axis = "prediction";
    Text(img, axis, cv::Point((mx0 + mx1 - TextWidth(axis, kLabel)) / 2, y_axis), kLabel, kNote);
    Text(img, row_header, cv::Point(mx0 - 8 - TextWidth(row_header, kLabel), y0 - 8), kLabel,
         kNote);
    for (int i = 0; i < n; ++i) {
      const int cy = y0 + i * kCellH;
      Text(img, row_text[i],
           cv::Point(mx0 - 8 - TextWidth(row_text[i], kLabel), cy + kCellH / 2 + 5), kLabel, kInk);
      const int cx = mx0 + i * cell_w;
      if (!vertical) {
        Text(img, col_text[i],
             cv::Point(cx + (cell_w - TextWidth(col_text[i], kLabel)) / 2, y0 - 8), kLabel, kInk);
      } else {
        // Drawn horizontally on a strip, then turned a quarter anticlockwise.
        const cv::Size ts = cv::getTextSize(col_text[i], kFont, kLabel, 1, &base);
        cv::Mat strip(ts.height + base + 4, ts.width + 4, CV_8UC3, kWhite);
        Text(strip, col_text[i], cv::Point(2, ts.height + 2), kLabel, kInk);
        cv::Mat up;
        cv::rotate(strip, up, cv::ROTATE_90_COUNTERCLOCKWISE);
        const int ux = std::clamp(cx + (cell_w - up.cols) / 2, 0, width - up.cols);
        up.copyTo(img(cv::Rect(ux, y0 - 4 - up.rows, up.cols, up.rows)));
      }
    }
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j < n; ++j) {
        const int64_t count = cm.count(cls[i], cls[j]);
        const bool defined = support[i] > 0;
        const double share =
            defined ? static_cast<double>(count) / static_cast<double>(support[i]) : 0;
        const cv::Rect cell(mx0 + j * cell_w, y0 + i * kCellH, cell_w, kCellH);
        img(cell).setTo(defined ? Tint(ContextColour(0), share) : kNoInfo);
        // White on dark cells, black on pale ones, light grey for empty cells.
        const cv::Scalar ink = share > 0.5 ? kWhite : count == 0 ? kFaint : kInk;
        const std::string a = std::to_string(count), b = defined ? Percent(share) : "-";
        Text(img, a, cv::Point(cell.x + (cell_w - TextWidth(a, kCellText)) / 2, cell.y + 19),
             kCellText, ink);
        Text(img, b, cv::Point(cell.x + (cell_w - TextWidth(b, kCellText)) / 2, cell.y + 36),
             kCellText, ink);
      }
    }
    for (int i = 1; i < n; ++i) {  // thin white lines between the cells, a grey frame
      cv::line(img, cv::Point(mx0 + i * cell_w, y0),
               cv::Point(mx0 + i * cell_w, y0 + n * kCellH - 1), kWhite);
      cv::line(img, cv::Point(mx0, y0 + i * kCellH), cv::Point(mx1 - 1, y0 + i * kCellH), kWhite);
    }
    cv::rectangle(img, cv::Rect(mx0, y0, n * cell_w, n * kCellH), kNote);
    // Colour bar: share 1 at the top, 0 at the bottom.
    const int bxx = bx + dx;
    for (int y = 0; y < bar_h; ++y) {
      const double share = 1.0 - static_cast<double>(y) / (bar_h - 1);
      img(cv::Rect(bxx, y0 + y, kBarW, 1)).setTo(Tint(ContextColour(0), share));
    }
    cv::rectangle(img, cv::Rect(bxx, y0, kBarW, bar_h), kNote);
    for (int q = 0; q <= 4; ++q) {
      const int y = y0 + static_cast<int>(std::lround((bar_h - 1) * (1.0 - q / 4.0)));
      cv::line(img, cv::Point(bxx + kBarW, y), cv::Point(bxx + kBarW + 3, y), kNote);
      Text(img, std::to_string(25 * q) + "%", cv::Point(bxx + kBarW + 6, y + 4), kCellText, kNote);
    }
    Text(img, bar_caption, cv::Point(bxx, y0 - 14), kCellText, kNote);
  }
  io::WritePng(path, img);
}

void RenderReliabilityDiagram(const learn::Reliability& r, const std::string& title,
                              const std::string& path, bool binary) {
  cv::Mat img(560, 620, CV_8UC3, kWhite);
  const Plot plot{cv::Rect(80, 70, 440, 400), 0.0, 1.0};
  const int n = static_cast<int>(r.bins.size());
  int64_t most = 1;
  for (const auto& b : r.bins) most = std::max(most, b.count);
  for (int i = 0; i < n; ++i) {
    const learn::ReliabilityBin& b = r.bins[i];
    if (b.count == 0) continue;
    // The bar: accuracy of the bin; its shade: how many samples it holds.
    const double a = 0.25 + 0.75 * static_cast<double>(b.count) / static_cast<double>(most);
    cv::rectangle(img, cv::Rect(plot.At(b.lo, b.accuracy), plot.At(b.hi, 0)),
                  Tint(ContextColour(0), a), cv::FILLED);
    cv::rectangle(img, cv::Rect(plot.At(b.lo, b.accuracy), plot.At(b.hi, 0)), kInk, 1);
    // The gap to the bin's mean confidence.
    cv::line(img, plot.At(b.lo, b.mean_confidence), plot.At(b.hi, b.mean_confidence),
             Bgr(ContextColour(4)), 2, cv::LINE_AA);
  }
  cv::line(img, plot.At(0, 0), plot.At(1, 1), kNote, 1, cv::LINE_AA);  // perfect calibration
  plot.Frame(img, title, binary ? "predicted probability" : "confidence (top class probability)",
             binary ? "observed frequency" : "accuracy");
  char buf[160];
  std::snprintf(buf, sizeof buf, "ECE %.3f   MCE %.3f   %lld samples", r.ece, r.mce,
                static_cast<long long>(r.samples));
  Text(img, buf, {plot.area.x + 8, plot.area.y + 22}, 0.5, kInk);
  Text(img,
       binary ? "bars: observed frequency per bin (darker: more samples); red: mean prediction"
              : "bars: accuracy per bin (darker: more samples); red: mean confidence",
       {plot.area.x - 60, 545}, 0.42, kNote);
  io::WritePng(path, img);
}

void RenderEvidenceCurves(const learn::MultinomialLogistic& model,
                          const std::vector<std::string>& classes, double x0, double x1,
                          const std::vector<double>& sample_values,
                          const std::vector<int>& sample_classes, const std::string& title,
                          const std::string& xlabel, const std::string& path) {
  HSM_CHECK(static_cast<int>(classes.size()) == model.k() && model.dim() == 1, ConfigError,
            "evidence curves: ", classes.size(), " class names for a ", model.k(),
            "-class model of dimension ", model.dim());
  if (!(x1 > x0)) x1 = x0 + 1;
  cv::Mat img(560, 680, CV_8UC3, kWhite);
  const Plot plot{cv::Rect(80, 70, 440, 400), x0, x1};
  // Sample ticks along the bottom (one row per class), so the fitted range is visible.
  const int k = model.k();
  for (size_t i = 0; i < sample_values.size() && i < sample_classes.size(); ++i) {
    const double v = std::clamp(sample_values[i], x0, x1);
    const cv::Point p = plot.At(v, 0) + cv::Point(0, -4 - 5 * sample_classes[i]);
    cv::line(img, p, p + cv::Point(0, -3), Tint(ContextColour(sample_classes[i]), 0.5), 1);
  }
  std::vector<double> prob(k);
  for (int c = 0; c < k; ++c) {
    std::vector<cv::Point> line;
    for (int s = 0; s <= 200; ++s) {
      const double x = x0 + (x1 - x0) * s / 200.0;
      model.Predict(std::span<const double>(&x, 1), prob);
      line.push_back(plot.At(x, prob[c]));
    }
    cv::polylines(img, line, false, Bgr(ContextColour(c)), 2, cv::LINE_AA);
    cv::rectangle(img, cv::Rect(535, 80 + 24 * c, 14, 14), Bgr(ContextColour(c)), cv::FILLED);
    Text(img, HersheyText(classes[c]), {555, 92 + 24 * c}, 0.5, kInk);
  }
  plot.Frame(img, title, xlabel, "P(class | evidence)");
  io::WritePng(path, img);
}

void RenderDistributions(const std::vector<std::vector<double>>& values,
                         const std::vector<std::string>& names, const std::string& title,
                         const std::string& xlabel, const std::string& path) {
  HSM_CHECK(values.size() == names.size(), ConfigError, "distributions: ", names.size(),
            " names for ", values.size(), " groups");
  std::vector<double> pooled;
  for (const auto& v : values) pooled.insert(pooled.end(), v.begin(), v.end());
  std::sort(pooled.begin(), pooled.end());
  double x0 = 0, x1 = 1;
  if (!pooled.empty()) {
    x0 = pooled[static_cast<size_t>(0.01 * (pooled.size() - 1))];
    x1 = pooled[static_cast<size_t>(0.99 * (pooled.size() - 1))];
  }
  if (!(x1 > x0)) x1 = x0 + 1;
  constexpr int kBins = 40;
  std::vector<std::vector<double>> share(values.size(), std::vector<double>(kBins, 0.0));
  double top = 0;
  for (size_t g = 0; g < values.size(); ++g) {
    for (double x : values[g]) {
      const int b = std::clamp(static_cast<int>((x - x0) / (x1 - x0) * kBins), 0, kBins - 1);
      share[g][b] += 1.0 / values[g].size();
    }
    for (double s : share[g]) top = std::max(top, s);
  }
  cv::Mat img(560, 760, CV_8UC3, kWhite);
  const Plot plot{cv::Rect(80, 70, 440, 400), x0, x1};
  for (size_t g = 0; g < values.size(); ++g) {
    if (values[g].empty()) continue;
    std::vector<cv::Point> line;
    for (int b = 0; b < kBins; ++b) {
      const double y = top > 0 ? share[g][b] / top : 0;
      line.push_back(plot.At(x0 + (x1 - x0) * b / kBins, y));
      line.push_back(plot.At(x0 + (x1 - x0) * (b + 1) / kBins, y));
    }
    cv::polylines(img, line, false, Bgr(ContextColour(static_cast<int>(g))), 2, cv::LINE_AA);
  }
  for (size_t g = 0; g < values.size(); ++g) {
    const learn::MeanAndStd ms = learn::MeanStd(values[g]);
    char stats[96];
    std::snprintf(stats, sizeof stats, "n %zu, mean %.3g, sd %.3g", values[g].size(), ms.mean,
                  ms.std);
    cv::rectangle(img, cv::Rect(535, 80 + 40 * static_cast<int>(g), 14, 14),
                  Bgr(ContextColour(static_cast<int>(g))), cv::FILLED);
    Text(img, HersheyText(names[g]), {555, 92 + 40 * static_cast<int>(g)}, 0.5, kInk);
    Text(img, stats, {555, 110 + 40 * static_cast<int>(g)}, 0.4, kNote);
  }
  plot.Frame(img, title, xlabel, "share per bin (tallest = 1)");
  io::WritePng(path, img);
}

void RenderRocCurves(const std::vector<std::vector<std::pair<double, double>>>& curves,
                     const std::vector<std::string>& names, const std::vector<double>& aucs,
                     const std::string& title, const std::string& path) {
  HSM_CHECK(curves.size() == names.size() && names.size() == aucs.size(), ConfigError,
            "ROC curves: ", curves.size(), " curves, ", names.size(), " names, ", aucs.size(),
            " AUCs");
  cv::Mat img(560, 720, CV_8UC3, kWhite);
  const Plot plot{cv::Rect(80, 70, 400, 400), 0, 1};
  cv::line(img, plot.At(0, 0), plot.At(1, 1), kFaint, 1, cv::LINE_AA);
  for (size_t c = 0; c < curves.size(); ++c) {
    std::vector<cv::Point> line;
    for (const auto& [fpr, tpr] : curves[c]) line.push_back(plot.At(fpr, tpr));
    const cv::Scalar colour = Bgr(ContextColour(static_cast<int>(c)));
    if (line.size() >= 2) cv::polylines(img, line, false, colour, 2, cv::LINE_AA);
    const int y = 80 + 24 * static_cast<int>(c);
    cv::rectangle(img, cv::Rect(500, y, 14, 14), colour, cv::FILLED);
    char auc[32];
    std::snprintf(auc, sizeof auc, " (AUC %.3f)", aucs[c]);
    Text(img, HersheyText(names[c]) + auc, {520, y + 12}, 0.5, kInk);
  }
  plot.Frame(img, title, "false-positive rate", "true-positive rate");
  io::WritePng(path, img);
}

}  // namespace hsm::viz
