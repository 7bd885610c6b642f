// libhsm_pcl.so: what hsm takes from PCL, behind a C interface: the organised multi-plane
// segmentation that perception/planes.cc loads, the concave-edge split (LCCP) that
// perception/object_proposals.cc loads and the VFH descriptor that perception/vfh.cc loads. Built
// as its own shared library so that only the programs that use them load PCL (its libraries take
// some 50 ms and 35 MB to start).
#include <pcl/features/integral_image_normal.h>
#include <pcl/features/normal_3d.h>
#include <pcl/features/vfh.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/search/kdtree.h>
#include <pcl/segmentation/lccp_segmentation.h>
#include <pcl/segmentation/organized_multi_plane_segmentation.h>
#include <pcl/segmentation/supervoxel_clustering.h>

#include <cmath>
#include <cstddef>
#include <cstdio>
#include <exception>
#include <map>
#include <memory>
#include <set>
#include <vector>

namespace {

void Message(char* err, size_t len, const char* what) {
  if (err && len > 0) std::snprintf(err, len, "%s", what);
}

// A PCL cloud of width x height points from x, y, z triples (NaN = invalid).
template <typename Point>
std::shared_ptr<pcl::PointCloud<Point>> ToCloud(const float* xyz, int width, int height) {
  auto cloud = std::make_shared<pcl::PointCloud<Point>>();
  cloud->width = static_cast<unsigned>(width);
  cloud->height = static_cast<unsigned>(height);
  cloud->is_dense = false;
  const size_t n = static_cast<size_t>(width) * static_cast<size_t>(height);
  cloud->points.resize(n);
  for (size_t i = 0; i < n; ++i) {
    cloud->points[i].x = xyz[3 * i];
    cloud->points[i].y = xyz[3 * i + 1];
    cloud->points[i].z = xyz[3 * i + 2];
  }
  return cloud;
}

}  // namespace

extern "C" {

// The interface version: planes.cc and vfh.cc refuse a library of another.
__attribute__((visibility("default"))) int hsm_pcl_version() { return 2; }

// Planar regions of an organised cloud: xyz holds width x height points (x, y, z; NaN =
// invalid) in row-major order. params: min_inliers, angular threshold (radians), distance
// threshold (metres at 1 m, times z^2), the normal estimation's maximum depth change factor and
// smoothing size (pixels), the largest curvature of a plane. Writes labels[i] = the region of
// point i (-1 = none) and 4 plane coefficients (a, b, c, d: a x + b y + c z + d = 0) per region
// into coeffs (room for `capacity` regions). Returns the number of regions, or -1 (message in
// err) on failure or when they exceed capacity.
__attribute__((visibility("default"))) int hsm_pcl_planes(const float* xyz, int width, int height,
                                                          const double* params, int* labels,
                                                          double* coeffs, int capacity, char* err,
                                                          size_t err_len) {
  try {
    auto cloud = ToCloud<pcl::PointXYZ>(xyz, width, height);
    const size_t n = cloud->points.size();
    auto normals = std::make_shared<pcl::PointCloud<pcl::Normal>>();
    pcl::IntegralImageNormalEstimation<pcl::PointXYZ, pcl::Normal> ne;
    ne.setNormalEstimationMethod(ne.COVARIANCE_MATRIX);
    ne.setMaxDepthChangeFactor(static_cast<float>(params[3]));
    ne.setNormalSmoothingSize(static_cast<float>(params[4]));
    ne.setInputCloud(cloud);
    ne.compute(*normals);

    pcl::OrganizedMultiPlaneSegmentation<pcl::PointXYZ, pcl::Normal, pcl::Label> mps;
    mps.setMinInliers(static_cast<unsigned>(params[0]));
    mps.setAngularThreshold(params[1]);
    mps.setDistanceThreshold(params[2]);
    mps.setMaximumCurvature(params[5]);
    mps.setInputNormals(normals);
    mps.setInputCloud(cloud);
    std::vector<pcl::PlanarRegion<pcl::PointXYZ>,
                Eigen::aligned_allocator<pcl::PlanarRegion<pcl::PointXYZ>>>
        regions;
    std::vector<pcl::ModelCoefficients> coefficients;
    std::vector<pcl::PointIndices> inliers, label_indices, boundaries;
    auto region_labels = std::make_shared<pcl::PointCloud<pcl::Label>>();
    mps.segmentAndRefine(regions, coefficients, inliers, region_labels, label_indices, boundaries);
    if (static_cast<int>(inliers.size()) > capacity) {
      Message(err, err_len, "more planar regions than the caller has room for");
      return -1;
    }
    std::fill(labels, labels + n, -1);
    for (size_t r = 0; r < inliers.size(); ++r) {
      for (int i : inliers[r].indices) labels[i] = static_cast<int>(r);
      for (int k = 0; k < 4; ++k) coeffs[4 * r + k] = coefficients[r].values[k];
    }
    return static_cast<int>(inliers.size());
  } catch (const std::exception& e) {
    Message(err, err_len, e.what());
    return -1;
  }
}

// The Viewpoint Feature Histogram (Rusu, Bradski, Thibaux, Hsu, IROS 2010) of n points (x, y, z
// each, all finite) seen from the camera at the origin: normals by PCL's NormalEstimation (all
// neighbours within normal_radius metres, a k-d tree), then PCLs VFHEstimation with its
// defaults (normalised bins; 45 bins each for the three angles and the distance, 128 for the
// viewpoint component). Writes 308 values into out; returns 308, or -1 (message in err).
__attribute__((visibility("default"))) int hsm_pcl_vfh(const float* xyz, int n,
                                                       double normal_radius, float* out, char* err,
                                                       size_t err_len) {
  try {
    auto cloud = ToCloud<pcl::PointXYZ>(xyz, n, 1);
    auto tree = std::make_shared<pcl::search::KdTree<pcl::PointXYZ>>();
    auto normals = std::make_shared<pcl::PointCloud<pcl::Normal>>();
    pcl::NormalEstimation<pcl::PointXYZ, pcl::Normal> ne;
    ne.setInputCloud(cloud);
    ne.setSearchMethod(tree);
    ne.setRadiusSearch(normal_radius);
    ne.setViewPoint(0, 0, 0);
    ne.compute(*normals);
    // Points whose normal could not be estimated (too few neighbours) get the direction to the
    // camera, as VFH needs a finite normal at every point.
    for (int i = 0; i < n; ++i) {
      auto& nm = normals->points[i];
      if (!std::isfinite(nm.normal_x) || !std::isfinite(nm.normal_y) ||
          !std::isfinite(nm.normal_z)) {
        const float x = -xyz[3 * i], y = -xyz[3 * i + 1], z = -xyz[3 * i + 2];
        const float len = std::sqrt(x * x + y * y + z * z);
        nm.normal_x = x / len;
        nm.normal_y = y / len;
        nm.normal_z = z / len;
        nm.curvature = 0;
      }
    }
    pcl::VFHEstimation<pcl::PointXYZ, pcl::Normal, pcl::VFHSignature308> vfh;
    vfh.setInputCloud(cloud);
    vfh.setInputNormals(normals);
    vfh.setSearchMethod(tree);
    vfh.setViewPoint(0, 0, 0);
    pcl::PointCloud<pcl::VFHSignature308> signature;
    vfh.compute(signature);
    if (signature.size() != 1) {
      Message(err, err_len, "VFH produced no signature");
      return -1;
    }
    for (int k = 0; k < 308; ++k) out[k] = signature.points[0].histogram[k];
    return 308;
  } catch (const std::exception& e) {
    Message(err, err_len, e.what());
    return -1;
  }
}

// Locally convex connected patches (LCCP; Stein, Schoeler, Papon, Woergoetter, CVPR 2014) of n
// points (x, y, z, finite), as PCL's LCCP example with its smoothness check turned on: supervoxels
// (params: voxel and seed resolution, metres; the spatial and normal importance), then adjacent
// supervoxels joined unless their surfaces meet at a concave edge (params: concavity tolerance,
// degrees; smoothness threshold; the smallest segment, supervoxels, merged into a neighbour).
// Writes labels[i] = the segment of point i (0 = none); returns the number of distinct segments, or
// -1 (message in err).
__attribute__((visibility("default"))) int hsm_pcl_lccp(const float* xyz, int n,
                                                        const double* params, int* labels,
                                                        char* err, size_t err_len) {
  try {
    auto cloud = ToCloud<pcl::PointXYZRGBA>(xyz, n, 1);
    pcl::SupervoxelClustering<pcl::PointXYZRGBA> sv(static_cast<float>(params[0]),
                                                    static_cast<float>(params[1]));
    sv.setUseSingleCameraTransform(false);
    sv.setInputCloud(cloud);
    sv.setColorImportance(0);
    sv.setSpatialImportance(static_cast<float>(params[2]));
    sv.setNormalImportance(static_cast<float>(params[3]));
    std::map<std::uint32_t, pcl::Supervoxel<pcl::PointXYZRGBA>::Ptr> clusters;
    sv.extract(clusters);
    std::multimap<std::uint32_t, std::uint32_t> adjacency;
    sv.getSupervoxelAdjacency(adjacency);
    pcl::LCCPSegmentation<pcl::PointXYZRGBA> lccp;
    lccp.setConcavityToleranceThreshold(static_cast<float>(params[4]));
    lccp.setSmoothnessCheck(true, static_cast<float>(params[0]), static_cast<float>(params[1]),
                            static_cast<float>(params[5]));
    lccp.setKFactor(0);
    lccp.setInputSupervoxels(clusters, adjacency);
    lccp.setMinSegmentSize(static_cast<unsigned>(params[6]));
    lccp.segment();
    pcl::PointCloud<pcl::PointXYZL>::Ptr labelled = sv.getLabeledCloud();
    lccp.relabelCloud(*labelled);
    std::set<std::uint32_t> distinct;
    for (int i = 0; i < n; ++i) {
      labels[i] = static_cast<int>(labelled->points[i].label);
      if (labels[i] != 0) distinct.insert(labelled->points[i].label);
    }
    return static_cast<int>(distinct.size());
  } catch (const std::exception& e) {
    Message(err, err_len, e.what());
    return -1;
  }
}

}  // extern "C"
