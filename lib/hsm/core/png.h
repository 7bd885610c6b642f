#pragma once
// PNG files through libpng, on plain pixel buffers (no image library type), so every module can
// read and write them without OpenCV's image codecs (which pull in some 130 shared libraries).
//
// Encoding uses the settings of OpenCV 4's imencode(".png") with default parameters (zlib level
// 1, the Sub filter, the RLE strategy), so a picture hsm writes is byte for byte what OpenCV
// would have written. Decoding gives the layout of OpenCV's imread(IMREAD_UNCHANGED): grey stays
// grey (1 channel), grey + alpha becomes 4 channels, RGB 3 and RGBA 4 (a palette or a tRNS chunk
// expanded to RGB / RGBA), bit depths below 8 expanded to 8, 16-bit samples in native byte
// order; colour channels in BGR(A) order when `bgr` is set.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <string_view>

namespace hsm {

// A read-only view of interleaved pixels: rows top to bottom, `step` bytes apart.
struct PixelView {
  const uint8_t* data = nullptr;
  int width = 0, height = 0;  // pixels, > 0
  size_t step = 0;            // bytes per row, >= width * channels * depth / 8
  int channels = 1;           // 1 (grey), 3 (colour) or 4 (colour + alpha)
  int depth = 8;              // bits per sample: 8 or 16 (16: native byte order)
};

// The PNG file of `v` (`bgr`: the colour channels are in BGR(A) order). IoError naming `where`
// on a bad view or a libpng failure.
std::string EncodePng(const PixelView& v, bool bgr, const std::string& where);

// The buffer a decoded image goes into: called once with the image's size and layout, returns
// where its first row starts and sets *step (bytes per row). The memory must stay valid until
// DecodePng returns.
using PixelAllocator =
    std::function<uint8_t*(int width, int height, int channels, int depth, size_t* step)>;

// Decodes a PNG file's bytes (layout above). DataError naming `where` when the bytes are not a
// PNG, are truncated or corrupt, or the image exceeds max_pixels.
void DecodePng(std::string_view bytes, bool bgr, const std::string& where,
               const PixelAllocator& alloc, long long max_pixels = 1LL << 28);

// True when the bytes start with the PNG signature.
bool IsPng(std::string_view bytes);

}  // namespace hsm
