#include "hsm/grid/occupancy_grid.h"

#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string_view>

#include "hsm/core/config.h"
#include "hsm/core/error.h"
#include "hsm/core/file.h"
#include "hsm/core/limits.h"
#include "hsm/core/png.h"

namespace hsm::grid {
namespace {

// A grey image, values 0..255 as doubles (v), top image row first; alpha 0..1 (1 = opaque).
struct GreyImage {
  int width = 0, height = 0;
  std::vector<double> value;
  std::vector<double> alpha;  // empty when the image has no alpha channel
};

constexpr long long kMaxCells = 1LL << 31;

// A map image's size against limits.max_image_pixels, before its pixels are allocated.
void CheckImageSize(const std::string& path, long long width, long long height) {
  const long long max = CurrentLimits().max_image_pixels;
  HSM_CHECK(width * height <= max, DataError, path, ": image too large (", width, " x ", height,
            " pixels)", LimitHint("max_image_pixels", static_cast<double>(max)));
}

bool IsPnmSpace(char c) {
  return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\v' || c == '\f';
}

// Reads PGM header fields and P2 samples: skips whitespace and '#' comments, then parses an
// unsigned decimal number.
class PgmReader {
 public:
  PgmReader(std::string_view bytes, const std::string& path) : s_(bytes), path_(path) {}

  size_t pos() const { return pos_; }
  void set_pos(size_t p) { pos_ = p; }

  void SkipSpaceAndComments() {
    while (pos_ < s_.size()) {
      if (IsPnmSpace(s_[pos_])) {
        ++pos_;
      } else if (s_[pos_] == '#') {
        while (pos_ < s_.size() && s_[pos_] != '\n' && s_[pos_] != '\r') ++pos_;
      } else {
        break;
      }
    }
  }
  bool AtEnd() {
    SkipSpaceAndComments();
    return pos_ >= s_.size();
  }
  // Parses a number for `what`; throws DataError when there is none or it exceeds `max`.
  long long Number(const char* what, long long max) {
    SkipSpaceAndComments();
    HSM_CHECK(pos_ < s_.size(), DataError, path_, ": PGM: file ends before the ", what);
    HSM_CHECK(s_[pos_] >= '0' && s_[pos_] <= '9', DataError, path_, ": PGM: expected the ", what,
              " (a decimal number) at byte ", pos_, ", found '", Printable(s_[pos_]), "'");
    long long v = 0;
    while (pos_ < s_.size() && s_[pos_] >= '0' && s_[pos_] <= '9') {
      v = v * 10 + (s_[pos_] - '0');
      HSM_CHECK(v <= max, DataError, path_, ": PGM: ", what, " too large (more than ", max, ")");
      ++pos_;
    }
    HSM_CHECK(pos_ >= s_.size() || IsPnmSpace(s_[pos_]) || s_[pos_] == '#', DataError, path_,
              ": PGM: expected whitespace after the ", what, " at byte ", pos_);
    return v;
  }

  static std::string Printable(char c) {
    if (c >= 32 && c < 127) return std::string(1, c);
    return "\\x" + std::string(1, "0123456789abcdef"[(c >> 4) & 15]) +
           std::string(1, "0123456789abcdef"[c & 15]);
  }

 private:
  std::string_view s_;
  const std::string& path_;
  size_t pos_ = 0;
};

GreyImage ReadPgm(const std::string& path) {
  const std::string bytes = ReadTextFile(path);
  HSM_CHECK(bytes.size() >= 2 && bytes[0] == 'P' && (bytes[1] == '5' || bytes[1] == '2'), DataError,
            path, ": not a PGM file (expected magic P5 or P2)");
  const bool binary = bytes[1] == '5';
  PgmReader r(bytes, path);
  r.set_pos(2);
  HSM_CHECK(bytes.size() > 2 && (IsPnmSpace(bytes[2]) || bytes[2] == '#'), DataError, path,
            ": PGM: expected whitespace after the magic number");
  GreyImage img;
  img.width = static_cast<int>(r.Number("width", std::numeric_limits<int>::max()));
  img.height = static_cast<int>(r.Number("height", std::numeric_limits<int>::max()));
  const long long maxval = r.Number("maxval", 1'000'000);
  HSM_CHECK(img.width > 0 && img.height > 0, DataError, path, ": PGM: empty image (", img.width,
            " x ", img.height, ")");
  CheckImageSize(path, img.width, img.height);
  HSM_CHECK(maxval >= 1 && maxval <= 65535, DataError, path, ": PGM: maxval ", maxval,
            " is not in 1..65535");
  const size_t n = static_cast<size_t>(img.width) * img.height;
  // The file must hold the raster before any memory is taken for it.
  size_t raster_at = 0;
  const size_t bps = maxval < 256 ? 1 : 2;  // bytes per sample of a binary raster (big-endian)
  if (binary) {
    // Exactly one whitespace byte separates maxval from the raster.
    size_t pos = r.pos();
    HSM_CHECK(pos < bytes.size() && IsPnmSpace(bytes[pos]), DataError, path,
              ": PGM: expected one whitespace byte after maxval");
    raster_at = ++pos;
    const size_t need = n * bps;
    const size_t have = bytes.size() - pos;
    HSM_CHECK(have >= need, DataError, path, ": PGM: the header says ", img.width, " x ",
              img.height, " with maxval ", maxval, " (", need,
              " data bytes) but the file has only ", have, " data bytes");
    HSM_CHECK(have == need, DataError, path, ": PGM: the header says ", img.width, " x ",
              img.height, " with maxval ", maxval, " (", need, " data bytes) but the file has ",
              have - need, " extra bytes after the raster");
  } else {  // a plain sample takes a digit and a separator
    HSM_CHECK(bytes.size() - r.pos() >= 2 * n - 1, DataError, path, ": PGM: the header says ",
              img.width, " x ", img.height, " (", n, " samples) but the file has only ",
              bytes.size() - r.pos(), " bytes after it");
  }
  img.value.resize(n);
  const double scale = 255.0 / static_cast<double>(maxval);
  auto put = [&](size_t i, long long sample) {
    HSM_CHECK(sample <= maxval, DataError, path, ": PGM: sample ", i, " (row ", i / img.width,
              ", column ", i % img.width, ") is ", sample, ", above maxval ", maxval);
    img.value[i] = maxval == 255 ? static_cast<double>(sample) : sample * scale;
  };
  if (binary) {
    const auto* data = reinterpret_cast<const unsigned char*>(bytes.data() + raster_at);
    for (size_t i = 0; i < n; ++i) {
      const long long sample = bps == 1 ? data[i] : (data[2 * i] << 8) | data[2 * i + 1];
      put(i, sample);
    }
  } else {
    for (size_t i = 0; i < n; ++i) {
      HSM_CHECK(!r.AtEnd(), DataError, path, ": PGM: the header says ", img.width, " x ",
                img.height, " (", n, " samples) but the file has only ", i, " samples");
      put(i, r.Number("sample", 65535));
    }
    HSM_CHECK(r.AtEnd(), DataError, path, ": PGM: more than the ", n,
              " samples the header announces");
  }
  return img;
}

GreyImage ReadPngMap(const std::string& path) {
  const std::string bytes = ReadTextFile(path);
  HSM_CHECK(IsPng(bytes), DataError, path,
            ": cannot decode the image (a map image must be a PGM or a PNG)");
  struct Pixels {
    int width = 0, height = 0, ch = 0, depth = 0;
    std::vector<uint8_t> data;
  } m;
  DecodePng(bytes, /*bgr=*/true, path, [&](int w, int h, int c, int d, size_t* step) {
    CheckImageSize(path, w, h);
    m = {w, h, c, d, {}};
    *step = static_cast<size_t>(w) * c * (d / 8);
    m.data.resize(*step * h);
    return m.data.data();
  });
  const double full = m.depth == 16 ? 65535.0 : 255.0;  // the value of a full-scale sample
  auto sample = [&](size_t i) {
    if (m.depth == 8) return static_cast<double>(m.data[i]);
    uint16_t v;
    std::memcpy(&v, m.data.data() + 2 * i, 2);
    return static_cast<double>(v);
  };
  const int ch = m.ch;
  // The decoder gives grey (1), grey + alpha expanded to BGRA (4), BGR (3), BGRA (4).
  const bool has_alpha = ch == 2 || ch == 4;
  const int colour = has_alpha ? ch - 1 : ch;
  GreyImage img;
  img.width = m.width;
  img.height = m.height;
  const size_t n = static_cast<size_t>(img.width) * img.height;
  img.value.resize(n);
  if (has_alpha) img.alpha.resize(n);
  const double to255 = 255.0 / full;
  for (int r = 0; r < m.height; ++r) {
    for (int c = 0; c < m.width; ++c) {
      const size_t i = static_cast<size_t>(r) * m.width + c;
      double sum = 0, a = full;
      for (int k = 0; k < ch; ++k) {
        const double s = sample(i * ch + k);
        if (k < colour) {
          sum += s;
        } else {
          a = s;
        }
      }
      img.value[i] = full == 255.0 ? sum / colour : sum / colour * to255;
      if (has_alpha) img.alpha[i] = a / full;
    }
  }
  return img;
}

// True when the file starts with the PGM magic P5 or P2; throws IoError when it cannot be read.
bool LooksLikePgm(const std::string& path) {
  std::error_code ec;
  HSM_CHECK(std::filesystem::is_regular_file(path, ec), IoError, path, ": not a regular file");
  std::ifstream in(path, std::ios::binary);
  HSM_CHECK(in.good(), IoError, path, ": cannot open: ", std::strerror(errno));
  char buf[2] = {0, 0};
  in.read(buf, 2);
  return in.gcount() == 2 && buf[0] == 'P' && (buf[1] == '5' || buf[1] == '2');
}

MapMode ParseMode(const std::string& s, const Config& cfg) {
  if (s == "trinary") return MapMode::kTrinary;
  if (s == "scale") return MapMode::kScale;
  if (s == "raw") return MapMode::kRaw;
  throw ConfigError(cfg.Where("mode") + "expected trinary, scale or raw, got '" + s + "'");
}

int8_t Classify(double v, double alpha, const MapMetadata& md) {
  if (md.mode == MapMode::kRaw) {
    const double raw = std::round(md.negate ? 255.0 - v : v);
    return raw >= 0 && raw <= 100 ? static_cast<int8_t>(raw) : OccupancyGrid::kUnknown;
  }
  const double p = md.negate ? v / 255.0 : (255.0 - v) / 255.0;
  if (p > md.occupied_thresh) return OccupancyGrid::kOccupied;
  if (p < md.free_thresh) return OccupancyGrid::kFree;
  if (md.mode == MapMode::kTrinary || alpha <= 0.0) return OccupancyGrid::kUnknown;
  const double ratio = (p - md.free_thresh) / (md.occupied_thresh - md.free_thresh);
  return static_cast<int8_t>(1 + 98 * ratio);
}

}  // namespace

OccupancyGrid::OccupancyGrid(int width, int height, double resolution_m,
                             const geometry::Pose2& map_from_grid, std::vector<int8_t> cells) {
  SetGeometry(width, height, resolution_m, map_from_grid);
  HSM_CHECK(cells.size() == static_cast<size_t>(width) * height, DataError,
            "OccupancyGrid: expected ", static_cast<long long>(width) * height, " cells (", width,
            " x ", height, "), got ", cells.size());
  for (size_t i = 0; i < cells.size(); ++i) {
    HSM_CHECK(cells[i] >= -1 && cells[i] <= 100, DataError, "OccupancyGrid: cell ", i, " is ",
              static_cast<int>(cells[i]), ", expected -1..100");
  }
  cells_ = std::move(cells);
}

void OccupancyGrid::SetGeometry(int width, int height, double resolution_m,
                                const geometry::Pose2& origin) {
  HSM_CHECK(width > 0 && height > 0 && static_cast<long long>(width) * height < kMaxCells,
            ConfigError, "OccupancyGrid: bad size ", width, " x ", height);
  HSM_CHECK(std::isfinite(resolution_m) && resolution_m > 0, ConfigError,
            "OccupancyGrid: resolution must be a positive number of metres, got ", resolution_m);
  HSM_CHECK(std::isfinite(origin.x) && std::isfinite(origin.y) && std::isfinite(origin.theta),
            ConfigError, "OccupancyGrid: origin must be finite");
  width_ = width;
  height_ = height;
  resolution_ = resolution_m;
  origin_ = origin;
  cos_yaw_ = std::cos(origin.theta);
  sin_yaw_ = std::sin(origin.theta);
}

int8_t OccupancyGrid::At(int ix, int iy) const {
  HSM_CHECK(InBounds(ix, iy), DataError,
            metadata_.yaml_path.empty() ? "OccupancyGrid" : metadata_.yaml_path, ": cell (", ix,
            ", ", iy, ") is outside the ", width_, " x ", height_, " grid");
  return AtUnchecked(ix, iy);
}

Eigen::Vector2d OccupancyGrid::WorldToGrid(double x, double y) const {
  const double dx = x - origin_.x, dy = y - origin_.y;
  // grid_from_map = R(-yaw) (p - origin), then metres to cells.
  return {(cos_yaw_ * dx + sin_yaw_ * dy) / resolution_,
          (-sin_yaw_ * dx + cos_yaw_ * dy) / resolution_};
}

Eigen::Vector2d OccupancyGrid::GridToWorld(double gx, double gy) const {
  const double mx = gx * resolution_, my = gy * resolution_;
  return {origin_.x + cos_yaw_ * mx - sin_yaw_ * my, origin_.y + sin_yaw_ * mx + cos_yaw_ * my};
}

std::optional<Eigen::Vector2i> OccupancyGrid::WorldToCell(double x, double y) const {
  const Eigen::Vector2d g = WorldToGrid(x, y);
  // The comparisons are false for NaN, and keep the int conversion in range.
  if (!(g.x() >= 0 && g.y() >= 0 && g.x() < width_ && g.y() < height_)) return std::nullopt;
  const int ix = static_cast<int>(std::floor(g.x())), iy = static_cast<int>(std::floor(g.y()));
  if (!InBounds(ix, iy)) return std::nullopt;  // rounding at the far edge
  return Eigen::Vector2i(ix, iy);
}

Eigen::Vector2d OccupancyGrid::CellToWorld(int ix, int iy) const {
  return GridToWorld(ix + 0.5, iy + 0.5);
}

OccupancyGrid LoadOccupancyGrid(const std::string& yaml_path) {
  const Config cfg = Config::LoadFile(yaml_path);
  MapMetadata md;
  md.yaml_path = yaml_path;

  std::string image;
  HSM_CHECK(cfg.Get("image", &image), ConfigError, cfg.Where("image"),
            "missing (the map image file, relative to the YAML's folder)");
  HSM_CHECK(!image.empty(), ConfigError, cfg.Where("image"), "must not be empty");
  double resolution = 0;
  HSM_CHECK(cfg.Get("resolution", &resolution), ConfigError, cfg.Where("resolution"),
            "missing (metres per cell)");
  HSM_CHECK(std::isfinite(resolution) && resolution > 0, ConfigError, cfg.Where("resolution"),
            "must be a positive number of metres per cell, got ", resolution);

  geometry::Pose2 origin;
  std::vector<double> o;
  if (cfg.Get("origin", &o)) {
    HSM_CHECK(o.size() == 3 && std::isfinite(o[0]) && std::isfinite(o[1]) && std::isfinite(o[2]),
              ConfigError, cfg.Where("origin"),
              "expected [x, y, yaw] (metres, metres, radians), three finite numbers");
    origin = {o[0], o[1], o[2]};
  }

  // map_server writes negate as 0 / 1; YAML booleans are accepted too.
  int negate = 0;
  bool negate_bool = false;
  bool has_negate;
  try {
    has_negate = cfg.Get("negate", &negate);
  } catch (const ConfigError&) {
    try {
      has_negate = cfg.Get("negate", &negate_bool);
    } catch (const ConfigError&) {
      throw ConfigError(cfg.Where("negate") + "expected 0, 1, false or true");
    }
    negate = negate_bool ? 1 : 0;
  }
  HSM_CHECK(!has_negate || negate == 0 || negate == 1, ConfigError, cfg.Where("negate"),
            "expected 0, 1, false or true, got ", negate);
  md.negate = negate == 1;
  cfg.Get("occupied_thresh", &md.occupied_thresh);
  cfg.Get("free_thresh", &md.free_thresh);
  HSM_CHECK(md.occupied_thresh >= 0 && md.occupied_thresh <= 1, ConfigError,
            cfg.Where("occupied_thresh"), "must be in [0, 1], got ", md.occupied_thresh);
  HSM_CHECK(md.free_thresh >= 0 && md.free_thresh <= 1, ConfigError, cfg.Where("free_thresh"),
            "must be in [0, 1], got ", md.free_thresh);
  HSM_CHECK(md.free_thresh < md.occupied_thresh, ConfigError, cfg.Where("free_thresh"),
            "must be below occupied_thresh (", md.free_thresh, " >= ", md.occupied_thresh, ")");
  std::string mode = "trinary";
  cfg.Get("mode", &mode);
  md.mode = ParseMode(mode, cfg);
  cfg.Finish();

  md.image_path = JoinPath(DirName(yaml_path), image);  // an absolute `image` stays as is
  HSM_CHECK(FileExists(md.image_path), IoError, yaml_path, ": image '", md.image_path,
            "' does not exist");
  const GreyImage img =
      LooksLikePgm(md.image_path) ? ReadPgm(md.image_path) : ReadPngMap(md.image_path);

  OccupancyGrid g;
  g.SetGeometry(img.width, img.height, resolution, origin);
  g.metadata_ = md;
  g.cells_.resize(static_cast<size_t>(img.width) * img.height);
  for (int j = 0; j < img.height; ++j) {  // j = image row, 0 at the top
    const int iy = img.height - 1 - j;
    for (int i = 0; i < img.width; ++i) {
      const size_t src = static_cast<size_t>(j) * img.width + i;
      const double alpha = img.alpha.empty() ? 1.0 : img.alpha[src];
      g.cells_[static_cast<size_t>(iy) * img.width + i] = Classify(img.value[src], alpha, md);
    }
  }
  return g;
}

}  // namespace hsm::grid

namespace hsm::grid {

void SaveOccupancyGrid(const OccupancyGrid& grid, const std::string& yaml_path) {
  HSM_CHECK(grid.origin().theta == 0, ConfigError, yaml_path,
            ": saving a grid with a yawed origin is not supported");
  std::string stem = std::filesystem::path(yaml_path).stem().string();
  const std::string pgm_name = stem + ".pgm";
  const std::string pgm_path = (std::filesystem::path(yaml_path).parent_path() / pgm_name).string();
  std::string pgm =
      "P5\n" + std::to_string(grid.width()) + " " + std::to_string(grid.height()) + "\n255\n";
  pgm.reserve(pgm.size() + static_cast<size_t>(grid.width()) * grid.height());
  for (int row = 0; row < grid.height(); ++row) {
    const int iy = grid.height() - 1 - row;  // image rows run top-down, grid rows bottom-up
    for (int ix = 0; ix < grid.width(); ++ix) {
      const int8_t v = grid.AtUnchecked(ix, iy);
      pgm.push_back(static_cast<char>(v == OccupancyGrid::kOccupied ? 0
                                      : v == OccupancyGrid::kFree   ? 254
                                                                    : 205));
    }
  }
  AtomicWriteFile(pgm_path, pgm);
  char yaml[512];
  std::snprintf(yaml, sizeof yaml,
                "image: %s\nresolution: %.9g\norigin: [%.9g, %.9g, 0.0]\nnegate: 0\n"
                "occupied_thresh: 0.65\nfree_thresh: 0.196\n",
                pgm_name.c_str(), grid.resolution(), grid.origin().x, grid.origin().y);
  AtomicWriteFile(yaml_path, yaml);
}

}  // namespace hsm::grid
