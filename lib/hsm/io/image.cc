#include "hsm/io/image.h"

#include "hsm/core/error.h"
#include "hsm/core/file.h"
#include "hsm/core/png.h"

namespace hsm::io {

cv::Mat DecodePngBytes(std::string_view bytes, const std::string& where) {
  cv::Mat out;
  DecodePng(bytes, /*bgr=*/true, where, [&](int w, int h, int c, int d, size_t* step) {
    out.create(h, w, CV_MAKETYPE(d == 16 ? CV_16U : CV_8U, c));
    *step = out.step[0];
    return out.data;
  });
  return out;
}

cv::Mat ReadPng(const std::string& path) { return DecodePngBytes(ReadTextFile(path), path); }

std::string EncodePngBytes(const cv::Mat& image, const std::string& where) {
  HSM_CHECK(image.dims == 2 && (image.depth() == CV_8U || image.depth() == CV_16U), IoError, where,
            ": PNG: the image must be 8 or 16 bits per sample");
  PixelView v;
  v.data = image.data;
  v.width = image.cols;
  v.height = image.rows;
  v.step = image.step[0];
  v.channels = image.channels();
  v.depth = image.depth() == CV_16U ? 16 : 8;
  return EncodePng(v, /*bgr=*/true, where);
}

void WritePng(const std::string& path, const cv::Mat& image) {
  AtomicWriteFile(path, EncodePngBytes(image, path));
}

}  // namespace hsm::io
