#include "hsm/grid/occupancy_grid.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "common/test_util.h"
#include "grid/grid_test_util.h"
#include "hsm/core/error.h"
#include "hsm/core/limits.h"
#include "hsm/core/png.h"

namespace hsm::grid {
namespace {

using testing::FreeGrid;

using testing::DataDir;
using testing::TempDir;
using testing::ThrowsWith;

// Reads a *.expected.txt grid: comment lines, then rows, first row = bottom image row.
std::vector<std::vector<int>> ReadExpected(const std::string& path) {
  std::ifstream in(path);
  EXPECT_TRUE(in.good()) << path;
  std::vector<std::vector<int>> rows;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream ss(line);
    std::vector<int> row;
    int v;
    while (ss >> v) row.push_back(v);
    rows.push_back(row);
  }
  return rows;
}

std::string MapsDir() { return DataDir() + "/maps"; }

#define SKIP_WITHOUT_MAPS()                                                                      \
  do {                                                                                           \
    if (!std::filesystem::is_directory(MapsDir())) {                                             \
      GTEST_SKIP() << "map data folder " << MapsDir() << " is absent (set HSM_DATA to the data " \
                   << "folder)";                                                                 \
    }                                                                                            \
  } while (false)

void ExpectMatchesExpected(const std::string& name) {
  const std::string dir = MapsDir() + "/ros-test/";
  const OccupancyGrid g = LoadOccupancyGrid(dir + name + ".yaml");
  const auto rows = ReadExpected(dir + name + ".expected.txt");
  ASSERT_EQ(static_cast<int>(rows.size()), g.height()) << name;
  for (int iy = 0; iy < g.height(); ++iy) {
    ASSERT_EQ(static_cast<int>(rows[iy].size()), g.width()) << name << " row " << iy;
    for (int ix = 0; ix < g.width(); ++ix) {
      EXPECT_EQ(static_cast<int>(g.At(ix, iy)), rows[iy][ix])
          << name << " cell (" << ix << ", " << iy << ")";
    }
  }
}

TEST(OccupancyGridRealMaps, TenByTen) {
  SKIP_WITHOUT_MAPS();
  ExpectMatchesExpected("TenByTen");
  const OccupancyGrid g = LoadOccupancyGrid(MapsDir() + "/ros-test/TenByTen.yaml");
  EXPECT_EQ(g.width(), 10);
  EXPECT_EQ(g.height(), 10);
  EXPECT_DOUBLE_EQ(g.resolution(), 1.0);
}

TEST(OccupancyGridRealMaps, Testmap) {
  SKIP_WITHOUT_MAPS();
  ExpectMatchesExpected("testmap");
  const OccupancyGrid g = LoadOccupancyGrid(MapsDir() + "/ros-test/testmap.yaml");
  EXPECT_DOUBLE_EQ(g.resolution(), 0.1);
  EXPECT_DOUBLE_EQ(g.origin().x, 2.0);
  EXPECT_DOUBLE_EQ(g.origin().y, 3.0);
  EXPECT_DOUBLE_EQ(g.origin().theta, 1.0);
  EXPECT_FALSE(g.metadata().negate);
  // Cell (0, 0)'s centre is 0.05 m along both grid axes, rotated by the 1 rad yaw.
  const Eigen::Vector2d c = g.CellToWorld(0, 0);
  EXPECT_NEAR(c.x(), 2.0 + 0.05 * std::cos(1.0) - 0.05 * std::sin(1.0), 1e-12);
  EXPECT_NEAR(c.y(), 3.0 + 0.05 * std::sin(1.0) + 0.05 * std::cos(1.0), 1e-12);
}

TEST(OccupancyGridRealMaps, Testmap2Negated) {
  SKIP_WITHOUT_MAPS();
  ExpectMatchesExpected("testmap2");
  const OccupancyGrid g = LoadOccupancyGrid(MapsDir() + "/ros-test/testmap2.yaml");
  EXPECT_TRUE(g.metadata().negate);
  EXPECT_EQ(g.width(), 12);
  EXPECT_DOUBLE_EQ(g.origin().theta, -1.0);
}

TEST(OccupancyGridRealMaps, WillowCounts) {
  SKIP_WITHOUT_MAPS();
  const OccupancyGrid g = LoadOccupancyGrid(MapsDir() + "/willow/willow-full-0.05.yaml");
  EXPECT_EQ(g.width(), 962);
  EXPECT_EQ(g.height(), 1088);
  EXPECT_DOUBLE_EQ(g.resolution(), 0.05);
  long occupied = 0, free = 0, unknown = 0;
  for (int iy = 0; iy < g.height(); ++iy) {
    for (int ix = 0; ix < g.width(); ++ix) {
      occupied += g.IsOccupied(ix, iy);
      free += g.IsFree(ix, iy);
      unknown += g.IsUnknown(ix, iy);
    }
  }
  EXPECT_EQ(occupied, 15546);
  EXPECT_EQ(free, 526703);
  EXPECT_EQ(unknown, 504407);  // includes every grey 204 pixel (p = 0.2 > free_thresh 0.196)
  // The image's first bytes (top-left) are grey 204: the top row is iy = height - 1.
  EXPECT_EQ(g.At(0, g.height() - 1), OccupancyGrid::kUnknown);
}

// --- Geometry ------------------------------------------------------------------------------

TEST(OccupancyGrid, CellToWorldWithQuarterTurnOrigin) {
  // Origin (1, 2) rotated +90 deg: grid x points along map +y, grid y along map -x.
  const OccupancyGrid g = FreeGrid(4, 3, 1.0, {1.0, 2.0, M_PI / 2});
  const Eigen::Vector2d c = g.CellToWorld(2, 0);  // grid (2.5, 0.5) -> map (1 - 0.5, 2 + 2.5)
  EXPECT_NEAR(c.x(), 0.5, 1e-12);
  EXPECT_NEAR(c.y(), 4.5, 1e-12);
  const auto cell = g.WorldToCell(0.5, 4.5);
  ASSERT_TRUE(cell);
  EXPECT_EQ(*cell, Eigen::Vector2i(2, 0));
  EXPECT_FALSE(g.WorldToCell(1.5, 4.5));  // grid y = -0.5
  EXPECT_FALSE(g.WorldToCell(0.5, 6.5));  // grid x = 4.5 >= width
  EXPECT_FALSE(g.WorldToCell(NAN, 1.0));
}

TEST(OccupancyGrid, RoundTripWithYawedOrigin) {
  const geometry::Pose2 origin{1.0, 2.0, 0.7};
  const OccupancyGrid g = FreeGrid(7, 5, 0.5, origin);
  // Hand-computed: cell (0, 0)'s centre is grid (0.25, 0.25) m rotated by 0.7 rad.
  const Eigen::Vector2d c00 = g.CellToWorld(0, 0);
  EXPECT_NEAR(c00.x(), 1.0 + 0.25 * (std::cos(0.7) - std::sin(0.7)), 1e-12);
  EXPECT_NEAR(c00.y(), 2.0 + 0.25 * (std::sin(0.7) + std::cos(0.7)), 1e-12);
  for (int iy = 0; iy < g.height(); ++iy) {
    for (int ix = 0; ix < g.width(); ++ix) {
      const Eigen::Vector2d w = g.CellToWorld(ix, iy);
      const auto back = g.WorldToCell(w.x(), w.y());
      ASSERT_TRUE(back) << ix << "," << iy;
      EXPECT_EQ(*back, Eigen::Vector2i(ix, iy));
      const Eigen::Vector2d gc = g.WorldToGrid(w.x(), w.y());
      EXPECT_NEAR(gc.x(), ix + 0.5, 1e-9);
      EXPECT_NEAR(gc.y(), iy + 0.5, 1e-9);
      // A point 0.2 m (less than half a cell) along grid x stays in the cell.
      const Eigen::Vector2d q = w + 0.2 * Eigen::Vector2d(std::cos(0.7), std::sin(0.7));
      EXPECT_EQ(*g.WorldToCell(q.x(), q.y()), Eigen::Vector2i(ix, iy));
    }
  }
  // The origin itself is the corner of cell (0, 0); just behind it is outside.
  EXPECT_EQ(*g.WorldToCell(1.0 + 1e-9, 2.0 + 1e-6), Eigen::Vector2i(0, 0));
  EXPECT_FALSE(g.WorldToCell(1.0 - 0.1 * std::cos(0.7), 2.0 - 0.1 * std::sin(0.7)));
}

TEST(OccupancyGrid, RowOrderAndAccessors) {
  // Row 0 is the bottom row.
  const OccupancyGrid g(3, 2, 0.1, {}, {0, 100, -1, 0, 0, 100});
  EXPECT_EQ(g.At(1, 0), 100);
  EXPECT_EQ(g.At(2, 1), 100);
  EXPECT_TRUE(g.IsOccupied(1, 0));
  EXPECT_TRUE(g.IsUnknown(2, 0));
  EXPECT_TRUE(g.IsFree(0, 1));
  EXPECT_FALSE(g.IsOccupied(3, 0));
  EXPECT_FALSE(g.IsFree(-1, 0));
  EXPECT_FALSE(g.InBounds(0, 2));
  EXPECT_THROW(g.At(0, 2), DataError);
  EXPECT_THROW(OccupancyGrid(3, 2, 0.1, {}, {0, 0, 0}), DataError);
  EXPECT_THROW(OccupancyGrid(1, 1, 0.1, {}, {-2}), DataError);
  EXPECT_THROW(OccupancyGrid(1, 1, 0.0, {}, {0}), ConfigError);
}

// --- Loader: formats and errors --------------------------------------------------------------

std::string Yaml(const std::string& image, const std::string& extra = "") {
  return "image: " + image + "\nresolution: 0.5\norigin: [1.0, 2.0, 0.0]\nnegate: 0\n" +
         "occupied_thresh: 0.65\nfree_thresh: 0.196\n" + extra;
}

std::string Pgm5(int w, int h, const std::string& pixels, const std::string& maxval = "255") {
  return "P5\n# a comment line\n" + std::to_string(w) + " " + std::to_string(h) +
         "\n# another comment\n" + maxval + "\n" + pixels;
}

TEST(LoadOccupancyGrid, BinaryPgmWithComments) {
  TempDir t;
  // Top row: 0, 204, 255; bottom row: 205, 206, 89.
  t.Write("m.pgm", Pgm5(3, 2, std::string("\x00\xcc\xff\xcd\xce\x59", 6)));
  const OccupancyGrid g = LoadOccupancyGrid(t.Write("m.yaml", Yaml("m.pgm")));
  EXPECT_EQ(g.width(), 3);
  EXPECT_EQ(g.height(), 2);
  EXPECT_DOUBLE_EQ(g.resolution(), 0.5);
  EXPECT_EQ(g.At(0, 1), 100);
  EXPECT_EQ(g.At(1, 1), -1);  // 204: p = 0.2, not below 0.196
  EXPECT_EQ(g.At(2, 1), 0);
  EXPECT_EQ(g.At(0, 0), -1);   // 205: p = 50 / 255 = 0.19608, not below 0.196
  EXPECT_EQ(g.At(1, 0), 0);    // 206: p = 0.1922
  EXPECT_EQ(g.At(2, 0), 100);  // 89: p = 0.6510 > 0.65
}

TEST(LoadOccupancyGrid, AsciiPgmAndMaxval) {
  TempDir t;
  // maxval 15: 0 -> occupied, 15 -> free, 12 (= 204 / 255 scaled) -> unknown.
  t.Write("m.pgm", "P2\n# comment\n3 1\n15\n0 12\n# in the raster\n 15\n");
  const OccupancyGrid g = LoadOccupancyGrid(t.Write("m.yaml", Yaml("m.pgm")));
  EXPECT_EQ(g.At(0, 0), 100);
  EXPECT_EQ(g.At(1, 0), -1);
  EXPECT_EQ(g.At(2, 0), 0);
}

TEST(LoadOccupancyGrid, SixteenBitPgm) {
  TempDir t;
  t.Write("m.pgm", Pgm5(2, 1, std::string("\x00\x00\xff\xff", 4), "65535"));
  const OccupancyGrid g = LoadOccupancyGrid(t.Write("m.yaml", Yaml("m.pgm")));
  EXPECT_EQ(g.At(0, 0), 100);
  EXPECT_EQ(g.At(1, 0), 0);
}

TEST(LoadOccupancyGrid, Negate) {
  TempDir t;
  t.Write("m.pgm", Pgm5(2, 1, std::string("\x00\xff", 2)));
  for (const std::string n : {"1", "true"}) {
    std::string y = Yaml("m.pgm");
    y.replace(y.find("negate: 0"), 9, "negate: " + n);
    const OccupancyGrid g = LoadOccupancyGrid(t.Write("m.yaml", y));
    EXPECT_EQ(g.At(0, 0), 0) << n;
    EXPECT_EQ(g.At(1, 0), 100) << n;
  }
  std::string y = Yaml("m.pgm");
  y.replace(y.find("negate: 0"), 9, "negate: 2");
  EXPECT_THROW(LoadOccupancyGrid(t.Write("m.yaml", y)), ConfigError);
}

TEST(LoadOccupancyGrid, ScaleAndRawModes) {
  TempDir t;
  t.Write("m.pgm", Pgm5(5, 1, std::string("\x00\x80\xff\x32\x65", 5)));  // 0 128 255 50 101
  const OccupancyGrid s = LoadOccupancyGrid(t.Write("s.yaml", Yaml("m.pgm", "mode: scale\n")));
  EXPECT_EQ(s.metadata().mode, MapMode::kScale);
  EXPECT_EQ(s.At(0, 0), 100);
  // p = 127 / 255; 1 + 98 * (p - 0.196) / (0.65 - 0.196) = 66.2 -> 66.
  EXPECT_EQ(s.At(1, 0), 66);
  EXPECT_TRUE(s.IsUnknown(1, 0));
  EXPECT_EQ(s.At(2, 0), 0);
  const OccupancyGrid r = LoadOccupancyGrid(t.Write("r.yaml", Yaml("m.pgm", "mode: raw\n")));
  EXPECT_EQ(r.At(0, 0), 0);
  EXPECT_EQ(r.At(1, 0), -1);  // 128 > 100
  EXPECT_EQ(r.At(2, 0), -1);
  EXPECT_EQ(r.At(3, 0), 50);
  EXPECT_EQ(r.At(4, 0), -1);
  EXPECT_THROW(LoadOccupancyGrid(t.Write("b.yaml", Yaml("m.pgm", "mode: fuzzy\n"))), ConfigError);
}

TEST(LoadOccupancyGrid, PngColourAndAlpha) {
  TempDir t;
  // BGRA: black opaque, white opaque, (R 255, G 255, B 0) opaque (mean 170: p = 0.333 unknown),
  // black fully transparent.
  const uint8_t bgra[16] = {0, 0, 0, 255, 255, 255, 255, 255, 0, 255, 255, 255, 128, 128, 128, 0};
  PixelView m;
  m.data = bgra;
  m.width = 4;
  m.height = 1;
  m.step = 16;
  m.channels = 4;
  t.Write("m.png", EncodePng(m, /*bgr=*/true, "m.png"));
  const OccupancyGrid g = LoadOccupancyGrid(t.Write("m.yaml", Yaml("m.png")));
  EXPECT_EQ(g.At(0, 0), 100);
  EXPECT_EQ(g.At(1, 0), 0);
  EXPECT_EQ(g.At(2, 0), -1);
  EXPECT_EQ(g.At(3, 0), -1);  // grey 128 is unknown anyway in trinary mode, alpha ignored
  const OccupancyGrid s = LoadOccupancyGrid(t.Write("s.yaml", Yaml("m.png", "mode: scale\n")));
  EXPECT_EQ(s.At(3, 0), -1);  // transparent: unknown in scale mode
  EXPECT_EQ(s.At(2, 0), static_cast<int>(1 + 98 * ((85.0 / 255 - 0.196) / (0.65 - 0.196))));
}

TEST(LoadOccupancyGrid, PgmWithTooFewBytesIsDataError) {
  TempDir t;
  const std::string pgm = t.Write("m.pgm", Pgm5(4, 4, std::string(15, '\xff')));
  const std::string yaml = t.Write("m.yaml", Yaml("m.pgm"));
  try {
    LoadOccupancyGrid(yaml);
    FAIL() << "expected DataError";
  } catch (const DataError& e) {
    EXPECT_NE(std::string(e.what()).find(pgm), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("16 data bytes"), std::string::npos) << e.what();
  }
}

TEST(LoadOccupancyGrid, AHugeHeaderIsRefusedBeforeItsPixelsAreAllocated) {
  TempDir t;
  const std::string yaml = t.Write("m.yaml", Yaml("m.pgm"));
  // 100,000 x 100,000: beyond limits.max_image_pixels, which the message names.
  t.Write("m.pgm", "P5\n100000 100000\n255\n" + std::string(1000, '\0'));
  EXPECT_TRUE(ThrowsWith<DataError>([&] { LoadOccupancyGrid(yaml); },
                                    {"m.pgm", "100000 x 100000", "limits.max_image_pixels"}));
  // Within a raised limit, a header the file cannot hold is refused from the file's size (taking
  // 12 GB first would take a minute, or be killed).
  const Limits saved = CurrentLimits();
  Limits raised = saved;
  raised.max_image_pixels = 4'000'000'000LL;
  SetLimits(raised);
  for (const char* magic : {"P5", "P2"}) {
    t.Write("m.pgm", std::string(magic) + "\n40000 40000\n255\n" + std::string(1000, '0'));
    EXPECT_TRUE(ThrowsWith<DataError>([&] { LoadOccupancyGrid(yaml); },
                                      {"m.pgm", "40000 x 40000", "but the file has only"}))
        << magic;
  }
  SetLimits(saved);
}

TEST(LoadOccupancyGrid, MalformedPgmsAreDataErrors) {
  TempDir t;
  const std::string yaml = t.Write("m.yaml", Yaml("m.pgm"));
  const std::vector<std::string> bad = {
      Pgm5(2, 2, std::string(5, '\xff')),           // extra byte
      Pgm5(2, 2, std::string(4, '\xff'), "0"),      // maxval 0
      Pgm5(2, 2, std::string(4, '\xff'), "70000"),  // maxval too large
      Pgm5(2, 2, std::string(4, '\xff'), "300"),    // 2 bytes per sample: too few
      "P5\n2\n",                                    // header cut short
      "P5\nx 2\n255\n\xff\xff",                     // not a number
      "P2\n2 1\n10\n3 11\n",                        // sample above maxval
      "P2\n2 2\n255\n1 2 3\n",                      // too few samples
      "P2\n1 1\n255\n1 2\n",                        // too many samples
      "P5\n0 3\n255\n",                             // empty
  };
  for (const auto& b : bad) {
    t.Write("m.pgm", b);
    try {
      LoadOccupancyGrid(yaml);
      ADD_FAILURE() << "expected DataError for " << b;
    } catch (const DataError& e) {
      EXPECT_NE(std::string(e.what()).find("m.pgm"), std::string::npos) << e.what();
    }
  }
  t.Write("m.pgm", "not an image at all");
  EXPECT_THROW(LoadOccupancyGrid(yaml), DataError);
}

TEST(LoadOccupancyGrid, MissingResolutionIsConfigError) {
  TempDir t;
  t.Write("m.pgm", Pgm5(1, 1, "\xff"));
  const std::string yaml = t.Write("m.yaml", "image: m.pgm\norigin: [0, 0, 0]\n");
  try {
    LoadOccupancyGrid(yaml);
    FAIL() << "expected ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find(yaml), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("resolution"), std::string::npos) << e.what();
  }
}

TEST(LoadOccupancyGrid, UnknownKeyIsConfigError) {
  TempDir t;
  t.Write("m.pgm", Pgm5(1, 1, "\xff"));
  const std::string yaml = t.Write("m.yaml", Yaml("m.pgm", "resolutoin: 0.1\n"));
  try {
    LoadOccupancyGrid(yaml);
    FAIL() << "expected ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find(yaml), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("resolutoin"), std::string::npos) << e.what();
  }
}

TEST(LoadOccupancyGrid, BadValuesAreConfigErrors) {
  TempDir t;
  t.Write("m.pgm", Pgm5(1, 1, "\xff"));
  const std::vector<std::string> bad = {
      "image: m.pgm\nresolution: -1\n",
      "image: m.pgm\nresolution: abc\n",
      "image: m.pgm\nresolution: 0.1\norigin: [0, 0]\n",
      "image: m.pgm\nresolution: 0.1\nfree_thresh: 0.7\n",
      "image: m.pgm\nresolution: 0.1\noccupied_thresh: 1.5\n",
      "resolution: 0.1\n",
      "image: [m.pgm]\nresolution: 0.1\n",
  };
  for (const auto& y : bad) {
    EXPECT_THROW(LoadOccupancyGrid(t.Write("m.yaml", y)), ConfigError) << y;
  }
  // Defaults: origin [0, 0, 0], negate 0, thresholds 0.65 / 0.196.
  const OccupancyGrid g = LoadOccupancyGrid(t.Write("m.yaml", "image: m.pgm\nresolution: 0.1\n"));
  EXPECT_EQ(g.At(0, 0), 0);
  EXPECT_DOUBLE_EQ(g.origin().theta, 0.0);
  EXPECT_THROW(LoadOccupancyGrid(t.File("absent.yaml")), ConfigError);
}

TEST(LoadOccupancyGrid, MissingImageIsIoError) {
  TempDir t;
  const std::string yaml = t.Write("m.yaml", Yaml("absent.pgm"));
  try {
    LoadOccupancyGrid(yaml);
    FAIL() << "expected IoError";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find(yaml), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("absent.pgm"), std::string::npos) << e.what();
  }
}

TEST(LoadOccupancyGrid, ImagePathRelativeToYamlFolder) {
  TempDir t;
  std::filesystem::create_directories(t.File("sub"));
  t.Write("sub/m.pgm", Pgm5(1, 1, std::string(1, '\0')));
  const OccupancyGrid g = LoadOccupancyGrid(t.Write("sub/m.yaml", Yaml("m.pgm")));
  EXPECT_EQ(g.At(0, 0), 100);
  // An absolute image path is used as is.
  const OccupancyGrid a = LoadOccupancyGrid(t.Write("a.yaml", Yaml(t.File("sub/m.pgm"))));
  EXPECT_EQ(a.At(0, 0), 100);
}

}  // namespace
}  // namespace hsm::grid
