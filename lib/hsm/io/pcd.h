#pragma once
// Reader of PCL's point cloud files (PCD v0.7, pointclouds.org "The PCD file format"), without
// PCL: the header, then DATA ascii (one point per line), binary (the points one after another,
// each its fields in order) or binary_compressed (a uint32 compressed size, a uint32 raw size,
// then LZF-compressed bytes holding each field's values for every point, one field after
// another).
//
// What is kept: x y z (float32, metres, the file's frame; invalid points are NaN), the colour
// from `rgb` (float32 whose 32 bits are 0x00RRGGBB: reinterpreted, not converted) or `rgba`
// (uint32), and `label` (an unsigned or signed integer). Other fields are read past. A cloud
// with HEIGHT > 1 is organised: point index = row * width + column.
//
// Errors (DataError naming the file and what was expected): a missing or malformed header line,
// no x, y or z field, a field of a size its TYPE does not allow, POINTS not WIDTH x HEIGHT, data
// shorter than POINTS (or, compressed, a payload that does not decompress to the stated size),
// an ascii value that does not parse. A file that cannot be read: IoError.
#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace hsm::io {

struct PointCloud {
  int width = 0, height = 1;    // height > 1: organised (row-major), else a list of width points
  std::vector<float> xyz;       // 3 per point
  std::vector<uint32_t> rgb;    // 0x00RRGGBB per point; empty when the file has no colour
  std::vector<uint32_t> label;  // per point; empty when the file has no label field
  bool organised() const { return height > 1; }
  size_t size() const { return xyz.size() / 3; }
  bool Valid(size_t i) const;              // x, y and z finite
  Eigen::Vector3d Point(size_t i) const {  // point i, metres
    return {xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]};
  }
};

PointCloud ReadPcd(const std::string& path);
// The same from a file's bytes; `name` names it in errors.
PointCloud ParsePcd(const std::string& bytes, const std::string& name);

// The largest image side re-gridding makes (a 16k camera; anything larger is a wrong fit).
inline constexpr int kMaxGridSide = 16384;

// A pinhole camera's intrinsics (pixels) and image size.
struct Intrinsics {
  double fx = 525, fy = 525, cx = 319.5, cy = 239.5;
  int width = 640, height = 480;
};

// An unorganised cloud (a list of points in a camera's optical frame) back on the camera's pixel
// grid: every point projected, u = fx x / z + cx, v = fy y / z + cy, rounded; the nearest point
// of a pixel kept, the others dropped; pixels without a point invalid (NaN). Colour and label
// follow their points. Points behind the camera or outside the image are dropped; returns the
// number dropped in *dropped when given. DataError naming `name` when no point lands in the
// image.
PointCloud Regrid(const PointCloud& cloud, const Intrinsics& k, const std::string& name,
                  long* dropped = nullptr);

// The intrinsics a list of points was projected with, when it came from an organised cloud
// (points at pixel centres, as a cut-out of a Kinect cloud is): fx and fy from the lattice
// x / z and y / z lie on (spacing 1 / f), the sub-pixel offsets of cx and cy from where the
// lattice sits; the image is the pixel box of the points on the lattice, so cx and cy are
// relative to its corner. nullopt when the points do not lie on one lattice (RMS more than 0.05
// pixels off it, fewer than 99 % within 0.1 pixel of it, fewer than 10 points, or a box over
// kMaxGridSide).
std::optional<Intrinsics> FitLattice(const PointCloud& cloud);

// Writes a cloud as a PCD v0.7 file, DATA binary: fields x y z (F), then rgba (U, 0xFFRRGGBB:
// opaque) and label (U) when the cloud has them; WIDTH and HEIGHT as the cloud's (organised clouds
// stay organised). Written atomically; DataError when rgb or label has another size than the
// points.
void WritePcd(const std::string& path, const PointCloud& cloud);

// LZF decompression (liblzf's format, as PCL writes it): DataError naming `name` when the input
// is malformed or does not decompress to exactly `raw_size` bytes.
std::string LzfDecompress(const std::string& in, size_t raw_size, const std::string& name);

}  // namespace hsm::io
