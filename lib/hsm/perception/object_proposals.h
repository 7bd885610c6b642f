#pragma once
// Object proposals on support planes (thesis §2.3.2: detection by proposals that recognition
// then verifies): the points above a table plane (perception/planes.h) whose projection onto it
// falls inside the plane's hull, grouped into connected pieces on the camera's pixel grid.
//
// A point of an organised cloud is a candidate when it is valid, not one of the plane's own
// points, lies between min_height(z) and max_height_m above the plane along its normal
// (min_height(z) = min_height_m max(1, z^2): the plane's noise grows with the square of range),
// and its foot on the plane lies inside the convex hull of the plane's points. Candidates that are
// 8-neighbours on the pixel grid and closer than gap(z) = max(gap_m max(1, z^2), 4 z / focal_px)
// in 3-D (the depth noise, or four pixels' footprint at that range: a coarse camera's
// neighbouring pixels lie far apart on a surface seen at a grazing angle) are one piece; pieces
// of at least min_points points are proposals, once pieces that touch on the pixel grid and are
// one object seen in parts are merged: together they reach at most 1 + merge_growth times as far
// across the plane as the larger alone (the longer side of the smallest rectangle around their
// feet), and their tops lie within merge_top_m max(1, z^2) of each other (a mug's near wall
// and the inside of its far wall share the rim; two boxes side by side rarely share a height).
// With merge_occluded, pieces that a nearer object cuts apart on the image merge too when their
// tops agree as above: between them, along most image lines that cross them, lie only the
// occluder (off the plane and nearer than both), flying pixels and missing data, never the plane.
// With split_stacked, a piece is cut where an object stands on another's level top: the points
// well above a level, up-facing top whose feet lie inside its footprint, and those joined to
// them above it, are the upper object.
//
// With split_concave, each piece is then cut where its surfaces meet at concave edges, so that
// touching and stacked objects separate: PCL's locally convex connected patches (LCCP: voxel and
// seed resolutions, supervoxels joined across convex or flat boundaries, split across concave
// ones steeper than concavity_deg), the parameters of PCL's own LCCP example for Kinect data
// (with its smoothness check on).
// The split stands when two parts or more each hold min_part_fraction of the piece's points
// (and min_points): smaller parts are shards of one curved object, and their points (and those
// no supervoxel took) join the neighbouring large part.
#include <Eigen/Core>
#include <limits>
#include <vector>

#include "hsm/core/config.h"
#include "hsm/core/json.h"
#include "hsm/io/pcd.h"
#include "hsm/perception/planes.h"

namespace hsm::perception {

struct ObjectProposalOptions {
  // Defaults chosen on mOSD's boxes and stacked boxes (learn0-7, 17-20), scored on its occluded
  // and cylindric scenes (docs/results.md).
  double min_height_m = 0.01;  // above the plane at 1 m range (> 0)
  double max_height_m = 0.6;   // objects on a desk are lower (> min_height_m)
  double gap_m = 0.01;         // neighbouring points of one object, at 1 m range (> 0)
  int min_points = 300;        // smaller pieces are noise (> 0)
  // Touching pieces merge when together they reach at most 1 + merge_growth times as far
  // across the plane as the larger alone and their tops above the plane differ by at most
  // merge_top_m max(1, z^2): one object seen in parts (chosen on a split of mOSD that mixes
  // every scene group, scored on the other half; docs/results.md). merge_growth 0: never.
  double merge_growth = 0.1;
  double merge_top_m = 0.02;
  // Pieces that a nearer object cuts apart merge when their tops agree as above: one object
  // seen on both sides of an occluder (MergeOccluded in object_proposals.cc).
  bool merge_occluded = true;
  // Pieces cut where an object stands on another's level top (SplitStacked in the .cc).
  bool split_stacked = true;
  bool split_concave = false;    // cut pieces at concave edges (LCCP)
  double concavity_deg = 10;     // LCCP's concavity tolerance (> 0)
  double min_part_fraction = 0;  // a split's parts each hold this share of the piece, [0, 1)
  double voxel_m = 0.0075;       // LCCP's voxel resolution (> 0)
  double seed_m = 0.03;          // LCCP's supervoxel seed resolution (> voxel_m)
  void Check() const;            // ConfigError naming objects.<key>
  Json ToJson() const;
};
// Reads a config's objects section (absent keys keep their defaults).
void ReadObjectProposalOptions(const Config& c, ObjectProposalOptions* o);

struct ObjectProposal {
  std::vector<int> points;                             // point indices, increasing
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();  // camera frame, metres
  double height_m = 0;                                 // the highest point above the support plane
  Eigen::Vector2d footprint_m = Eigen::Vector2d::Zero();  // extents along the plane's axes
  int support = -1;  // index of the support plane in the segmentation
};

// Proposals above plane `support` of `planes` (an index into planes.planes; DataError when out of
// range or the cloud is not organised), largest first; focal_px: the camera's focal length.
std::vector<ObjectProposal> ProposeObjects(const io::PointCloud& cloud,
                                           const PlaneSegmentation& planes, int support,
                                           const ObjectProposalOptions& o, double focal_px = 525.0);

}  // namespace hsm::perception
