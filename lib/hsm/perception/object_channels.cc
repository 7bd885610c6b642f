#include "hsm/perception/object_channels.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "hsm/core/error.h"

namespace hsm::perception {

void ObjectChannelOptions::Check() const {
  auto bad = [](const char* key, const char* what) {
    throw ConfigError(std::string("recognition.") + key + " must be " + what);
  };
  if (image_px < 16) bad("image_px", ">= 16");
  if (whiten_px < 1 || whiten_px % 2 == 0) bad("whiten_px", "odd and >= 1");
  if (spin_grid < 4) bad("spin_grid", ">= 4");
  if (spin_width < 2) bad("spin_width", ">= 2");
  if (!(spin_radius_m > 0)) bad("spin_radius_m", "> 0");
  if (!(normal_radius_m > 0)) bad("normal_radius_m", "> 0");
  if (max_points < 10) bad("max_points", ">= 10");
}

Json ObjectChannelOptions::ToJson() const {
  return {{"image_px", image_px},           {"whiten_px", whiten_px},
          {"spin_grid", spin_grid},         {"spin_width", spin_width},
          {"spin_radius_m", spin_radius_m}, {"normal_radius_m", normal_radius_m},
          {"max_points", max_points}};
}

ObjectChannelOptions ObjectChannelOptions::FromJson(const Json& j) {
  ObjectChannelOptions o;
  o.image_px = j.value("image_px", o.image_px);
  o.whiten_px = j.value("whiten_px", o.whiten_px);
  o.spin_grid = j.value("spin_grid", o.spin_grid);
  o.spin_width = j.value("spin_width", o.spin_width);
  o.spin_radius_m = j.value("spin_radius_m", o.spin_radius_m);
  o.normal_radius_m = j.value("normal_radius_m", o.normal_radius_m);
  o.max_points = j.value("max_points", o.max_points);
  o.Check();
  return o;
}

namespace {

bool OnObject(const io::PointCloud& c, size_t i) {
  return c.Valid(i) && (c.label.empty() || c.label[i] != 0);
}

void CheckView(const io::PointCloud& c, const std::string& name) {
  if (!c.organised() || c.width < 2) {
    throw DataError(name + ": an object view must be an organised cloud (a crop)");
  }
  for (size_t i = 0; i < c.size(); ++i) {
    if (OnObject(c, i)) return;
  }
  throw DataError(name + ": the view has no valid point on the object");
}

// Resized so that the longer side is `px`.
cv::Mat ToSize(const cv::Mat& m, int px) {
  const double s = static_cast<double>(px) / std::max(m.cols, m.rows);
  const cv::Size size(std::max(1, static_cast<int>(std::lround(m.cols * s))),
                      std::max(1, static_cast<int>(std::lround(m.rows * s))));
  cv::Mat out;
  cv::resize(m, out, size, 0, 0, s < 1 ? cv::INTER_AREA : cv::INTER_LINEAR);
  return out;
}

// §4.1.1.1's whitening: (v - local mean) / max(local std, global std).
ChannelMap Whitened(const cv::Mat& m, int window) {
  cv::Mat mean, sq;
  cv::boxFilter(m, mean, CV_32F, cv::Size(window, window), cv::Point(-1, -1), true,
                cv::BORDER_REFLECT);
  cv::boxFilter(m.mul(m), sq, CV_32F, cv::Size(window, window), cv::Point(-1, -1), true,
                cv::BORDER_REFLECT);
  cv::Scalar gm, gs;
  cv::meanStdDev(m, gm, gs);
  const float global = std::max(static_cast<float>(gs[0]), 1e-6f);
  ChannelMap out;
  out.width = m.cols;
  out.height = m.rows;
  out.depth = 1;
  out.v.resize(static_cast<size_t>(m.cols) * m.rows);
  out.valid.assign(out.v.size(), 1);
  for (int y = 0; y < m.rows; ++y) {
    for (int x = 0; x < m.cols; ++x) {
      const float mu = mean.at<float>(y, x);
      const float sd = std::sqrt(std::max(sq.at<float>(y, x) - mu * mu, 0.0f));
      out.v[static_cast<size_t>(y) * m.cols + x] = (m.at<float>(y, x) - mu) / std::max(sd, global);
    }
  }
  return out;
}

}  // namespace

io::PointCloud ObjectCrop(const io::PointCloud& c, const std::vector<int>& points, int margin_px,
                          const std::string& name) {
  if (!c.organised()) throw DataError(name + ": cropping an object needs an organised cloud");
  if (margin_px < 0) throw ConfigError(name + ": the crop margin must be >= 0 pixels");
  int x0 = c.width, y0 = c.height, x1 = -1, y1 = -1;
  for (int i : points) {
    if (i < 0 || static_cast<size_t>(i) >= c.size() || !c.Valid(static_cast<size_t>(i))) continue;
    const int x = i % c.width, y = i / c.width;
    x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
  }
  if (x1 < 0) throw DataError(name + ": the object has no valid point");
  x0 = std::max(0, x0 - margin_px), y0 = std::max(0, y0 - margin_px);
  x1 = std::min(c.width - 1, x1 + margin_px), y1 = std::min(c.height - 1, y1 + margin_px);
  io::PointCloud crop;
  crop.width = x1 - x0 + 1;
  crop.height = y1 - y0 + 1;
  const size_t n = static_cast<size_t>(crop.width) * crop.height;
  crop.xyz.reserve(3 * n);
  if (!c.rgb.empty()) crop.rgb.reserve(n);
  crop.label.assign(n, 0);
  for (int y = y0; y <= y1; ++y) {
    for (int x = x0; x <= x1; ++x) {
      const size_t i = static_cast<size_t>(y) * c.width + x;
      crop.xyz.insert(crop.xyz.end(), &c.xyz[3 * i], &c.xyz[3 * i] + 3);
      if (!c.rgb.empty()) crop.rgb.push_back(c.rgb[i]);
    }
  }
  for (int i : points) {
    if (i < 0 || static_cast<size_t>(i) >= c.size() || !c.Valid(static_cast<size_t>(i))) continue;
    const int x = i % c.width - x0, y = i / c.width - y0;
    crop.label[static_cast<size_t>(y) * crop.width + x] = 1;
  }
  return crop;
}

ChannelMap DepthMap(const io::PointCloud& c, const ObjectChannelOptions& o,
                    const std::string& name) {
  CheckView(c, name);
  float far = 0;
  for (size_t i = 0; i < c.size(); ++i) {
    if (c.Valid(i)) far = std::max(far, c.xyz[3 * i + 2]);
  }
  cv::Mat z(c.height, c.width, CV_32F);
  for (int y = 0; y < c.height; ++y) {
    for (int x = 0; x < c.width; ++x) {
      const size_t i = static_cast<size_t>(y) * c.width + x;
      z.at<float>(y, x) = c.Valid(i) ? c.xyz[3 * i + 2] : far;
    }
  }
  return Whitened(ToSize(z, o.image_px), o.whiten_px);
}

ChannelMap IntensityMap(const io::PointCloud& c, const ObjectChannelOptions& o,
                        const std::string& name) {
  CheckView(c, name);
  if (c.rgb.size() != c.size()) throw DataError(name + ": the view has no colour");
  cv::Mat g(c.height, c.width, CV_32F);
  for (int y = 0; y < c.height; ++y) {
    for (int x = 0; x < c.width; ++x) {
      const uint32_t p = c.rgb[static_cast<size_t>(y) * c.width + x];
      g.at<float>(y, x) =
          (0.299f * ((p >> 16) & 255) + 0.587f * ((p >> 8) & 255) + 0.114f * (p & 255)) / 255.0f;
    }
  }
  return Whitened(ToSize(g, o.image_px), o.whiten_px);
}

int SpinImage(const std::vector<float>& xyz, const float p[3], const float n[3], int width,
              double radius_m, float* out) {
  const float r = static_cast<float>(radius_m);
  const float scale = static_cast<float>(width) / r;  // bins per metre (alpha); beta: half
  std::fill(out, out + static_cast<size_t>(width) * width, 0.0f);
  int votes = 0;
  for (size_t i = 0; i + 2 < xyz.size(); i += 3) {
    const float dx = xyz[i] - p[0], dy = xyz[i + 1] - p[1], dz = xyz[i + 2] - p[2];
    const float beta = dx * n[0] + dy * n[1] + dz * n[2];
    if (beta >= r || beta < -r) continue;
    const float a2 = dx * dx + dy * dy + dz * dz - beta * beta;
    const float alpha = std::sqrt(std::max(a2, 0.0f));
    if (alpha >= r) continue;
    // Continuous bin coordinates, bin centres at integers.
    const float u = alpha * scale - 0.5f;
    const float v = (r - beta) * scale * 0.5f - 0.5f;
    // Between the outer bins' centres and the support's edge a vote goes whole to the outer
    // bin, so every vote counts once.
    int u0 = static_cast<int>(std::floor(u)), v0 = static_cast<int>(std::floor(v));
    float fu = u - u0, fv = v - v0;
    if (u0 < 0) u0 = 0, fu = 0;
    if (u0 >= width - 1) u0 = width - 1, fu = 0;
    if (v0 < 0) v0 = 0, fv = 0;
    if (v0 >= width - 1) v0 = width - 1, fv = 0;
    for (int dv = 0; dv < (fv > 0 ? 2 : 1); ++dv) {
      const float wv = dv ? fv : 1 - fv;
      for (int du = 0; du < (fu > 0 ? 2 : 1); ++du) {
        out[static_cast<size_t>(v0 + dv) * width + u0 + du] += wv * (du ? fu : 1 - fu);
      }
    }
    ++votes;
  }
  if (votes > 0) {
    for (int i = 0; i < width * width; ++i) out[i] /= static_cast<float>(votes);
  }
  return votes;
}

ChannelMap SpinMap(const io::PointCloud& c, const ObjectChannelOptions& o,
                   const std::string& name) {
  CheckView(c, name);
  size_t on = 0;
  for (size_t i = 0; i < c.size(); ++i) on += OnObject(c, i);
  const size_t step = (on + o.max_points - 1) / o.max_points;
  std::vector<float> pts;
  pts.reserve(3 * (on / step + 1));
  size_t k = 0;
  for (size_t i = 0; i < c.size(); ++i) {
    if (!OnObject(c, i)) continue;
    if (k++ % step == 0) pts.insert(pts.end(), &c.xyz[3 * i], &c.xyz[3 * i] + 3);
  }
  const double cell = static_cast<double>(std::max(c.width, c.height)) / o.spin_grid;
  ChannelMap out;
  out.width = std::max(1, static_cast<int>(std::lround(c.width / cell)));
  out.height = std::max(1, static_cast<int>(std::lround(c.height / cell)));
  const int w = o.spin_width;
  out.depth = w * w;
  out.v.assign(static_cast<size_t>(out.width) * out.height * out.depth, 0.0f);
  out.valid.assign(static_cast<size_t>(out.width) * out.height, 0);
  const float r2 = static_cast<float>(o.normal_radius_m * o.normal_radius_m);
  for (int gy = 0; gy < out.height; ++gy) {
    for (int gx = 0; gx < out.width; ++gx) {
      // The object pixel nearest the cell's centre, within the cell.
      const double cx = (gx + 0.5) * c.width / out.width, cy = (gy + 0.5) * c.height / out.height;
      const int x0 = static_cast<int>(gx * static_cast<double>(c.width) / out.width);
      const int x1 = static_cast<int>((gx + 1) * static_cast<double>(c.width) / out.width);
      const int y0 = static_cast<int>(gy * static_cast<double>(c.height) / out.height);
      const int y1 = static_cast<int>((gy + 1) * static_cast<double>(c.height) / out.height);
      long best = -1;
      double best_d = 1e300;
      for (int y = y0; y < std::min(y1, c.height); ++y) {
        for (int x = x0; x < std::min(x1, c.width); ++x) {
          const size_t i = static_cast<size_t>(y) * c.width + x;
          if (!OnObject(c, i)) continue;
          const double d = (x + 0.5 - cx) * (x + 0.5 - cx) + (y + 0.5 - cy) * (y + 0.5 - cy);
          if (d < best_d) best_d = d, best = static_cast<long>(i);
        }
      }
      if (best < 0) continue;
      const float* p = &c.xyz[3 * static_cast<size_t>(best)];
      // The normal: the smallest principal direction of the points near p.
      // Sums centred on p, in double: raw camera coordinates (z^2 ~ 9 at 3 m) against a disc's
      // variance (~1e-5) would cancel in float.
      const Eigen::Vector3d pd(p[0], p[1], p[2]);
      Eigen::Vector3d mean = Eigen::Vector3d::Zero();
      Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
      int m = 0;
      for (size_t i = 0; i + 2 < pts.size(); i += 3) {
        const Eigen::Vector3d d = Eigen::Vector3d(pts[i], pts[i + 1], pts[i + 2]) - pd;
        if (d.squaredNorm() > r2) continue;
        mean += d;
        cov += d * d.transpose();
        ++m;
      }
      Eigen::Vector3f nv(-p[0], -p[1], -p[2]);  // fallback: towards the camera
      if (m >= 3) {
        mean /= m;
        cov = cov / m - mean * mean.transpose();
        Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(cov);
        nv = es.eigenvectors().col(0).cast<float>();
        if (nv.dot(Eigen::Vector3f(p[0], p[1], p[2])) > 0) nv = -nv;
      }
      nv.normalize();
      const size_t ci = static_cast<size_t>(gy) * out.width + gx;
      if (SpinImage(pts, p, nv.data(), w, o.spin_radius_m, &out.v[ci * out.depth]) > 0) {
        out.valid[ci] = 1;
      }
    }
  }
  // Whitening: each spin image by its mean and max(its std, the map's std).
  double sum = 0, sum2 = 0;
  long count = 0;
  for (size_t ci = 0; ci < out.valid.size(); ++ci) {
    if (!out.valid[ci]) continue;
    for (int j = 0; j < out.depth; ++j) {
      const double v = out.v[ci * out.depth + j];
      sum += v;
      sum2 += v * v;
    }
    count += out.depth;
  }
  if (count == 0) throw DataError(name + ": no spin image could be computed on the object");
  const double gmean = sum / count;
  const float global = static_cast<float>(std::sqrt(std::max(sum2 / count - gmean * gmean, 0.0)));
  for (size_t ci = 0; ci < out.valid.size(); ++ci) {
    if (!out.valid[ci]) continue;
    float* s = &out.v[ci * out.depth];
    float mu = 0, sq = 0;
    for (int j = 0; j < out.depth; ++j) mu += s[j];
    mu /= static_cast<float>(out.depth);
    for (int j = 0; j < out.depth; ++j) sq += (s[j] - mu) * (s[j] - mu);
    const float sd = std::sqrt(sq / static_cast<float>(out.depth));
    const float norm = std::max({sd, global, 1e-9f});
    for (int j = 0; j < out.depth; ++j) s[j] = (s[j] - mu) / norm;
  }
  return out;
}

}  // namespace hsm::perception
