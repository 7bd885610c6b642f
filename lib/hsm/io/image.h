#pragma once
// Image files as cv::Mat, through hsm's libpng codec (core/png.h), so nothing links OpenCV's
// image codecs. Reading gives what cv::imread(path, IMREAD_UNCHANGED) gives for a PNG (BGR(A)
// colour, grey, 16-bit); writing gives the bytes of cv::imencode(".png", image).
#include <opencv2/core.hpp>
#include <string>
#include <string_view>

namespace hsm::io {

// The PNG at `path`. IoError when the file cannot be read, DataError naming it when it is not a
// PNG or is corrupt.
cv::Mat ReadPng(const std::string& path);
// The same from a file's bytes; `where` names them in errors.
cv::Mat DecodePngBytes(std::string_view bytes, const std::string& where);
// The PNG file of `image` (8 or 16 bits per sample; 1, 3 (BGR) or 4 (BGRA) channels); IoError
// naming `where` otherwise.
std::string EncodePngBytes(const cv::Mat& image, const std::string& where);
// Writes EncodePngBytes(image) to `path` atomically (a temporary file renamed).
void WritePng(const std::string& path, const cv::Mat& image);

}  // namespace hsm::io
