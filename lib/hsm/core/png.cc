#include "hsm/core/png.h"

#include <png.h>
#include <zlib.h>

#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <vector>

#include "hsm/core/error.h"

namespace hsm {
namespace {

// libpng reports errors through a callback that must not return: it records the message and
// jumps back to the setjmp of the call (no C++ object with a destructor lives between the two).
struct ErrorState {
  char message[256] = {};
};

[[noreturn]] void OnError(png_structp png, png_const_charp msg) {
  auto* e = static_cast<ErrorState*>(png_get_error_ptr(png));
  std::snprintf(e->message, sizeof e->message, "%s", msg ? msg : "libpng error");
  png_longjmp(png, 1);
}

void OnWarning(png_structp, png_const_charp) {}  // e.g. unknown chunks: not our concern

bool LittleEndian() {
  const uint16_t one = 1;
  uint8_t b;
  std::memcpy(&b, &one, 1);
  return b == 1;
}

struct WriteSink {
  std::string* out;
};

void WriteData(png_structp png, png_bytep data, size_t n) {
  static_cast<WriteSink*>(png_get_io_ptr(png))->out->append(reinterpret_cast<const char*>(data), n);
}

void Flush(png_structp) {}

// The libpng part of EncodePng: 0 on success, else the message is in *err.
int EncodeRaw(const PixelView& v, bool bgr, std::string* out, ErrorState* err) {
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, err, OnError, OnWarning);
  if (!png) {
    std::snprintf(err->message, sizeof err->message, "cannot create a libpng writer");
    return 1;
  }
  png_infop info = png_create_info_struct(png);
  if (!info) {
    png_destroy_write_struct(&png, nullptr);
    std::snprintf(err->message, sizeof err->message, "cannot create a libpng info struct");
    return 1;
  }
  std::vector<png_bytep>* volatile rows = nullptr;  // set after setjmp: see DecodeRaw
  WriteSink sink{out};
  if (setjmp(png_jmpbuf(png))) {
    delete rows;
    png_destroy_write_struct(&png, &info);
    return 1;
  }
  png_set_write_fn(png, &sink, WriteData, Flush);
  // OpenCV 4's defaults: "tune parameters for speed".
  png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_SUB);
  png_set_compression_level(png, Z_BEST_SPEED);
  png_set_compression_strategy(png, Z_RLE);
  const int colour = v.channels == 1   ? PNG_COLOR_TYPE_GRAY
                     : v.channels == 3 ? PNG_COLOR_TYPE_RGB
                                       : PNG_COLOR_TYPE_RGB_ALPHA;
  png_set_IHDR(png, info, static_cast<png_uint_32>(v.width), static_cast<png_uint_32>(v.height),
               v.depth, colour, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
               PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  if (bgr) png_set_bgr(png);
  if (LittleEndian()) png_set_swap(png);
  rows = new std::vector<png_bytep>(static_cast<size_t>(v.height));
  for (int y = 0; y < v.height; ++y)
    (*rows)[y] = const_cast<png_bytep>(v.data + static_cast<size_t>(y) * v.step);
  png_write_image(png, rows->data());
  png_write_end(png, info);
  delete rows;
  rows = nullptr;
  png_destroy_write_struct(&png, &info);
  return 0;
}

struct ReadSource {
  const uint8_t* data;
  size_t size, pos;
};

void ReadData(png_structp png, png_bytep out, size_t n) {
  auto* s = static_cast<ReadSource*>(png_get_io_ptr(png));
  if (n > s->size - s->pos) png_error(png, "the file is truncated");
  std::memcpy(out, s->data + s->pos, n);
  s->pos += n;
}

// The layout DecodePng gives (OpenCV's IMREAD_UNCHANGED).
struct Layout {
  int width = 0, height = 0, channels = 0, depth = 0;
};

// The libpng part of DecodePng: 0 on success, else the message is in *err. `layout` gets the
// image's layout before `alloc` is called; an allocator that throws is not allowed here, so it
// returns null to stop (e.g. for a size limit), reported as message "too large".
int DecodeRaw(std::string_view bytes, bool bgr, long long max_pixels, const PixelAllocator& alloc,
              Layout* layout, ErrorState* err) {
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, err, OnError, OnWarning);
  if (!png) {
    std::snprintf(err->message, sizeof err->message, "cannot create a libpng reader");
    return 1;
  }
  png_infop info = png_create_info_struct(png);
  if (!info) {
    png_destroy_read_struct(&png, nullptr, nullptr);
    std::snprintf(err->message, sizeof err->message, "cannot create a libpng info struct");
    return 1;
  }
  // volatile: set after setjmp, so a longjmp back must see its value from memory, not a stale
  // register (else the row pointers leak on a corrupt image; found by the png fuzz target).
  std::vector<png_bytep>* volatile rows = nullptr;
  ReadSource src{reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size(), 0};
  if (setjmp(png_jmpbuf(png))) {
    delete rows;
    png_destroy_read_struct(&png, &info, nullptr);
    return 1;
  }
  png_set_read_fn(png, &src, ReadData);
  png_read_info(png, info);
  png_uint_32 w = 0, h = 0;
  int bit_depth = 0, colour = 0;
  png_get_IHDR(png, info, &w, &h, &bit_depth, &colour, nullptr, nullptr, nullptr);
  if (w == 0 || h == 0 || static_cast<long long>(w) * h > max_pixels) {
    std::snprintf(err->message, sizeof err->message, "%ux%u pixels: too large (limit %lld)", w, h,
                  max_pixels);
    png_destroy_read_struct(&png, &info, nullptr);
    return 1;
  }
  png_bytep trans = nullptr;
  int num_trans = 0;
  png_color_16p trans_values = nullptr;
  int channels = 1;
  switch (colour) {
    case PNG_COLOR_TYPE_RGB:
    case PNG_COLOR_TYPE_PALETTE:
      png_get_tRNS(png, info, &trans, &num_trans, &trans_values);
      channels = num_trans > 0 ? 4 : 3;
      break;
    case PNG_COLOR_TYPE_GRAY_ALPHA:
    case PNG_COLOR_TYPE_RGB_ALPHA:
      channels = 4;
      break;
    default:
      channels = 1;
  }
  const int depth = bit_depth == 16 ? 16 : 8;
  if (depth == 16 && LittleEndian()) png_set_swap(png);
  if (channels < 4)
    png_set_strip_alpha(png);
  else
    png_set_tRNS_to_alpha(png);
  if (colour == PNG_COLOR_TYPE_PALETTE) png_set_palette_to_rgb(png);
  if ((colour & PNG_COLOR_MASK_COLOR) == 0 && bit_depth < 8) png_set_expand_gray_1_2_4_to_8(png);
  if ((colour & PNG_COLOR_MASK_COLOR) && channels > 1) {
    if (bgr) png_set_bgr(png);
  } else if (channels > 1) {
    png_set_gray_to_rgb(png);
  }
  png_set_interlace_handling(png);
  png_read_update_info(png, info);
  const size_t row_bytes = png_get_rowbytes(png, info);
  if (row_bytes != static_cast<size_t>(w) * channels * (depth / 8)) {
    std::snprintf(err->message, sizeof err->message,
                  "unexpected row size %zu for %u pixels of %d channel(s)", row_bytes, w, channels);
    png_destroy_read_struct(&png, &info, nullptr);
    return 1;
  }
  *layout = {static_cast<int>(w), static_cast<int>(h), channels, depth};
  size_t step = 0;
  uint8_t* out = alloc(layout->width, layout->height, channels, depth, &step);
  if (!out || step < row_bytes) {
    std::snprintf(err->message, sizeof err->message, "no buffer for the pixels");
    png_destroy_read_struct(&png, &info, nullptr);
    return 1;
  }
  rows = new std::vector<png_bytep>(h);
  for (png_uint_32 y = 0; y < h; ++y) (*rows)[y] = out + static_cast<size_t>(y) * step;
  png_read_image(png, rows->data());
  png_read_end(png, nullptr);
  delete rows;
  rows = nullptr;
  png_destroy_read_struct(&png, &info, nullptr);
  return 0;
}

}  // namespace

bool IsPng(std::string_view bytes) {
  return bytes.size() >= 8 &&
         png_sig_cmp(reinterpret_cast<png_const_bytep>(bytes.data()), 0, 8) == 0;
}

std::string EncodePng(const PixelView& v, bool bgr, const std::string& where) {
  HSM_CHECK(v.data && v.width > 0 && v.height > 0, IoError, where, ": PNG: an empty image");
  HSM_CHECK(v.channels == 1 || v.channels == 3 || v.channels == 4, IoError, where,
            ": PNG: ", v.channels, " channels (1, 3 or 4 can be written)");
  HSM_CHECK(v.depth == 8 || v.depth == 16, IoError, where, ": PNG: ", v.depth,
            "-bit samples (8 or 16 can be written)");
  HSM_CHECK(v.step >= static_cast<size_t>(v.width) * v.channels * (v.depth / 8), IoError, where,
            ": PNG: a row step of ", v.step, " bytes is shorter than a row");
  std::string out;
  ErrorState err;
  HSM_CHECK(EncodeRaw(v, bgr, &out, &err) == 0, IoError, where,
            ": PNG encoding failed: ", err.message);
  return out;
}

void DecodePng(std::string_view bytes, bool bgr, const std::string& where,
               const PixelAllocator& alloc, long long max_pixels) {
  HSM_CHECK(IsPng(bytes), DataError, where, ": not a PNG file (no PNG signature)");
  ErrorState err;
  Layout layout;
  // The allocator may throw (e.g. bad_alloc): it runs here, outside libpng's setjmp frame.
  std::exception_ptr alloc_error;
  const PixelAllocator guarded = [&](int w, int h, int c, int d, size_t* step) -> uint8_t* {
    try {
      return alloc(w, h, c, d, step);
    } catch (...) {
      alloc_error = std::current_exception();
      return nullptr;
    }
  };
  const int rc = DecodeRaw(bytes, bgr, max_pixels, guarded, &layout, &err);
  if (alloc_error) std::rethrow_exception(alloc_error);
  HSM_CHECK(rc == 0, DataError, where, ": cannot decode the PNG: ", err.message);
}

}  // namespace hsm
