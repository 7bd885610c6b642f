// hsm's PNG codec (core/png.h, io/image.h) against OpenCV's image codecs, which it replaces:
// the same bytes written, the same pixels read, for every PNG colour type and bit depth, and the
// real PNG files of $HSM_DATA. (This test links opencv_imgcodecs; nothing else does.)
#include "hsm/io/image.h"

#include <gtest/gtest.h>
#include <png.h>

#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <random>

#include "common/test_util.h"
#include "hsm/core/error.h"
#include "hsm/core/png.h"

namespace hsm::io {
namespace {

using testing::DataDir;
using testing::ThrowsWith;

cv::Mat RandomImage(int rows, int cols, int type, uint32_t seed, bool smooth) {
  cv::Mat m(rows, cols, type);
  std::mt19937 rng(seed);
  const int depth = CV_MAT_DEPTH(type), n = cols * CV_MAT_CN(type);
  for (int r = 0; r < rows; ++r)
    for (int i = 0; i < n; ++i) {
      // Smooth content compresses (runs for the RLE strategy), noise does not.
      const uint32_t v = smooth ? static_cast<uint32_t>((r * 7 + i / 3) % 97) : rng();
      if (depth == CV_8U)
        m.ptr<uint8_t>(r)[i] = static_cast<uint8_t>(v);
      else
        m.ptr<uint16_t>(r)[i] = static_cast<uint16_t>(v * (smooth ? 600 : 1));
    }
  return m;
}

bool SameMat(const cv::Mat& a, const cv::Mat& b) {
  if (a.type() != b.type() || a.size() != b.size()) return false;
  for (int r = 0; r < a.rows; ++r)
    if (std::memcmp(a.ptr(r), b.ptr(r), a.cols * a.elemSize()) != 0) return false;
  return true;
}

TEST(Png, WritesTheBytesOpenCvWrites) {
  int cases = 0;
  for (int type : {CV_8UC1, CV_8UC3, CV_8UC4, CV_16UC1, CV_16UC3, CV_16UC4})
    for (const cv::Size size : {cv::Size(1, 1), cv::Size(7, 3), cv::Size(640, 48)})
      for (bool smooth : {false, true}) {
        const cv::Mat m = RandomImage(size.height, size.width, type, 17 + cases, smooth);
        std::vector<uchar> cv_bytes;
        ASSERT_TRUE(cv::imencode(".png", m, cv_bytes));
        const std::string ours = EncodePngBytes(m, "test");
        EXPECT_EQ(ours, std::string(cv_bytes.begin(), cv_bytes.end()))
            << "type " << type << " size " << size << " smooth " << smooth;
        ++cases;
      }
  // A region of a larger image (row step > row bytes).
  const cv::Mat big = RandomImage(40, 50, CV_8UC3, 5, true);
  const cv::Mat roi = big(cv::Rect(3, 4, 20, 10));
  std::vector<uchar> cv_bytes;
  ASSERT_TRUE(cv::imencode(".png", roi, cv_bytes));
  EXPECT_EQ(EncodePngBytes(roi, "roi"), std::string(cv_bytes.begin(), cv_bytes.end()));
  EXPECT_EQ(cases, 36);
}

TEST(Png, ReadsBackWhatItWrites) {
  for (int type : {CV_8UC1, CV_8UC3, CV_8UC4, CV_16UC1, CV_16UC3}) {
    const cv::Mat m = RandomImage(13, 29, type, 3, false);
    EXPECT_TRUE(SameMat(DecodePngBytes(EncodePngBytes(m, "t"), "t"), m)) << type;
  }
}

// A PNG of any colour type and bit depth, written with libpng itself (OpenCV cannot write
// palettes, grey + alpha, low bit depths or interlacing).
std::string RawPng(int w, int h, int bit_depth, int colour, bool interlaced, bool trns,
                   uint32_t seed) {
  std::string out;
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png_create_info_struct(png);
  png_set_write_fn(
      png, &out,
      [](png_structp p, png_bytep d, size_t n) {
        static_cast<std::string*>(png_get_io_ptr(p))->append(reinterpret_cast<char*>(d), n);
      },
      nullptr);
  png_set_IHDR(png, info, w, h, bit_depth, colour,
               interlaced ? PNG_INTERLACE_ADAM7 : PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
               PNG_FILTER_TYPE_DEFAULT);
  if (colour == PNG_COLOR_TYPE_PALETTE) {
    std::vector<png_color> pal(1 << bit_depth);
    for (size_t i = 0; i < pal.size(); ++i)
      pal[i] = {static_cast<png_byte>(i * 37), static_cast<png_byte>(255 - i * 11),
                static_cast<png_byte>(i * 5)};
    png_set_PLTE(png, info, pal.data(), static_cast<int>(pal.size()));
    if (trns) {
      std::vector<png_byte> alpha(pal.size() / 2 + 1, 128);
      alpha[0] = 0;
      png_set_tRNS(png, info, alpha.data(), static_cast<int>(alpha.size()), nullptr);
    }
  } else if (trns) {
    png_color_16 key{};
    key.gray = 1;
    key.red = 3;
    key.green = 2;
    key.blue = 1;
    png_set_tRNS(png, info, nullptr, 0, &key);
  }
  png_write_info(png, info);
  const int channels = png_get_channels(png, info);
  const size_t row_bytes = (static_cast<size_t>(w) * channels * bit_depth + 7) / 8;
  std::vector<std::vector<png_byte>> rows(h, std::vector<png_byte>(row_bytes));
  std::mt19937 rng(seed);
  const int max_index = colour == PNG_COLOR_TYPE_PALETTE ? (1 << bit_depth) : 256;
  for (auto& r : rows)
    for (auto& b : r) b = static_cast<png_byte>(rng() % 256);
  if (colour == PNG_COLOR_TYPE_PALETTE && bit_depth == 8)
    for (auto& r : rows)
      for (auto& b : r) b = static_cast<png_byte>(b % max_index);
  std::vector<png_bytep> ptrs;
  for (auto& r : rows) ptrs.push_back(r.data());
  png_write_image(png, ptrs.data());
  png_write_end(png, info);
  png_destroy_write_struct(&png, &info);
  return out;
}

TEST(Png, ReadsEveryColourTypeAsOpenCvDoes) {
  struct Case {
    int bit_depth, colour;
  };
  const Case cases[] = {
      {1, PNG_COLOR_TYPE_GRAY},        {2, PNG_COLOR_TYPE_GRAY},
      {4, PNG_COLOR_TYPE_GRAY},        {8, PNG_COLOR_TYPE_GRAY},
      {16, PNG_COLOR_TYPE_GRAY},       {8, PNG_COLOR_TYPE_GRAY_ALPHA},
      {16, PNG_COLOR_TYPE_GRAY_ALPHA}, {8, PNG_COLOR_TYPE_RGB},
      {16, PNG_COLOR_TYPE_RGB},        {8, PNG_COLOR_TYPE_RGB_ALPHA},
      {16, PNG_COLOR_TYPE_RGB_ALPHA},  {1, PNG_COLOR_TYPE_PALETTE},
      {4, PNG_COLOR_TYPE_PALETTE},     {8, PNG_COLOR_TYPE_PALETTE},
  };
  int n = 0;
  for (const Case& c : cases)
    for (bool interlaced : {false, true})
      for (bool trns : {false, true}) {
        if (trns && (c.colour & PNG_COLOR_MASK_ALPHA)) continue;  // no tRNS with an alpha channel
        const std::string bytes = RawPng(11, 9, c.bit_depth, c.colour, interlaced, trns, 100 + n);
        const cv::Mat want = cv::imdecode(
            cv::Mat(1, static_cast<int>(bytes.size()), CV_8UC1, const_cast<char*>(bytes.data())),
            cv::IMREAD_UNCHANGED);
        ASSERT_FALSE(want.empty());
        const cv::Mat got = DecodePngBytes(bytes, "case");
        EXPECT_TRUE(SameMat(got, want))
            << "depth " << c.bit_depth << " colour " << c.colour << " interlaced " << interlaced
            << " tRNS " << trns << ": type " << got.type() << " vs " << want.type();
        ++n;
      }
  EXPECT_EQ(n, 48);  // 14 kinds x interlaced or not x tRNS or not, no tRNS with alpha
}

TEST(Png, BadBytesAreDataErrorsNamingTheSource) {
  EXPECT_TRUE(ThrowsWith<DataError>([] { DecodePngBytes("GIF89a....", "x.png"); },
                                    {"x.png: not a PNG file"}));
  const std::string good = EncodePngBytes(RandomImage(20, 20, CV_8UC3, 1, false), "g");
  EXPECT_TRUE(
      ThrowsWith<DataError>([&] { DecodePngBytes(good.substr(0, good.size() / 2), "h.png"); },
                            {"h.png: cannot decode the PNG"}));
  std::string corrupt = good;
  corrupt[good.size() / 2] ^= 0x55;  // inside the image data: a CRC or zlib error
  EXPECT_TRUE(ThrowsWith<DataError>([&] { DecodePngBytes(corrupt, "c.png"); }, {"c.png:"}));
  // Refused before allocating.
  const std::string huge = RawPng(3, 3, 8, PNG_COLOR_TYPE_GRAY, false, false, 1);
  EXPECT_TRUE(ThrowsWith<DataError>(
      [&] {
        DecodePng(
            huge, true, "big.png",
            [](int, int, int, int, size_t*) -> uint8_t* {
              ADD_FAILURE() << "allocated";
              return nullptr;
            },
            8);
      },
      {"too large"}));
  EXPECT_TRUE(ThrowsWith<IoError>([] { EncodePngBytes(cv::Mat(3, 3, CV_32FC1), "f.png"); },
                                  {"f.png: PNG: the image must be 8 or 16 bits"}));
  EXPECT_TRUE(ThrowsWith<IoError>([] { EncodePngBytes(cv::Mat(3, 3, CV_8UC2), "two.png"); },
                                  {"two.png: PNG: 2 channels"}));
}

TEST(Png, RealFilesOfTheDataReadAsOpenCvReadsThem) {
  const std::string data = DataDir();
  if (!std::filesystem::is_directory(data)) GTEST_SKIP() << "no " << data;
  int checked = 0;
  for (const auto& e : std::filesystem::recursive_directory_iterator(data)) {
    if (!e.is_regular_file() || e.path().extension() != ".png") continue;
    // Every 25th file: the data holds some 3,000 PNGs of a few kinds (maps, crops, masks).
    static int seen = 0;
    if (seen++ % 25 != 0) continue;
    const cv::Mat want = cv::imread(e.path().string(), cv::IMREAD_UNCHANGED);
    ASSERT_FALSE(want.empty()) << e.path();
    EXPECT_TRUE(SameMat(ReadPng(e.path().string()), want)) << e.path();
    ++checked;
  }
  if (checked == 0) GTEST_SKIP() << "no PNG under " << data;
  EXPECT_GT(checked, 10);
}

}  // namespace
}  // namespace hsm::io
