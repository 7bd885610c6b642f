// hsm extract objects: planes and large structures (floor, walls, tables) of organised point
// clouds (thesis §2.3.2).
#include "common.h"
#include "hsm/pipeline/extract_objects.h"

namespace hsm::app {

void RegisterExtractObjects(CLI::App* extract) {
  static pipeline::ExtractObjectsOptions flags;
  auto* f = &flags;
  CLI::App* c = AddCommand(
      extract, "objects",
      "Planes of point clouds, what they are, and the objects on the table (thesis §2.3.2).\n"
      "Each input is a PCD file (ascii, binary or binary_compressed; in the camera's optical\n"
      "frame: x right, y down, z forward), a TUM RGB-D sequence folder (rgb.txt, depth.txt;\n"
      "every --frame-stride-th frame, with the sequence's camera.yaml or TUM's intrinsics), a\n"
      "Washington object crop (*_depthcrop.png: the mask is the object) or a folder searched for\n"
      "all three. A cloud that is not organised is put back on the camera's\n"
      "pixel grid (--intrinsics, or the lattice its points lie on).\n"
      "PCL's organised multi-plane segmentation finds the planes; up comes from the largest\n"
      "plane facing the camera's -y; rules name each plane floor (the lowest horizontal plane,\n"
      "1 m or more below the camera), table (horizontal, 0.4-1.1 m above the floor; with no\n"
      "floor in view, the largest horizontal plane below the camera), wall (vertical, 0.5 m2\n"
      "or more) or other. Object proposals: the points above the table plane and inside its\n"
      "hull, in connected pieces; touching pieces of one object, and the pieces an occluder\n"
      "cuts apart, merged; what stands on another object's level top cut off it. With --model\n"
      "(from\n"
      "'hsm train objects') each proposal's crop is classified (class and confidence);\n"
      "without, the class is null.\n"
      "--config may hold planes: (min_inliers, angular_threshold_deg, distance_threshold_m,\n"
      "max_depth_change_m, normal_smoothing_px, max_curvature, max_up_tilt_deg,\n"
      "horizontal_tol_deg, vertical_tol_deg, min_floor_drop_m, table_min_height_m,\n"
      "table_max_height_m, min_table_area_m2, min_wall_area_m2) and objects: (min_height_m,\n"
      "max_height_m, gap_m, min_points, merge_growth, merge_top_m, merge_occluded, split_stacked,\n"
      "split_concave, concavity_deg, min_part_fraction, voxel_m, seed_m).\n\n"
      "Writes planes.jsonl (per cloud: up, floor found, every plane's kind, points, normal,\n"
      "offset, centroid, height, area and extent), objects.jsonl (per proposal and table: class,\n"
      "confidence, points, centroid, height above the table, footprint), <cloud>.png (planes and "
      "objects coloured\n"
      "and named), summary.md / summary.json; with --labels mosd the table plane's point IoU\n"
      "and the proposals' precision / recall against the labelled table and objects.\n\n"
      "Examples:\n"
      "  hsm extract objects $HSM_DATA/objects/mosd/learn --labels mosd --out out/objects\n"
      "  hsm train objects --mosd $HSM_DATA/objects/mosd/learn --no-protocol --out out/shapes\n"
      "  hsm extract objects $HSM_DATA/objects/mosd/learn --model out/shapes/model.json\n"
      "      --out out/objects-classified");
  AddCommonFlags(c, &f->run, "out/extract-objects", kConfigFlag);
  c->add_option("inputs", f->inputs,
                "PCD files, TUM RGB-D sequences, object crops and/or folders of them")
      ->required()
      ->check(CLI::ExistingPath);
  c->add_option("--focal-px", f->focal_px, "the camera's focal length, pixels (for areas)")
      ->capture_default_str();
  c->add_option("--model", f->model,
                "an object model of 'hsm train objects' (model.json): classify every proposal")
      ->check(CLI::ExistingFile);
  c->add_option("--camera-pose", f->camera_pose,
                "x,y,z,yaw,pitch[,roll]: the camera in the map (metres; degrees: yaw from +x "
                "counter-clockwise, pitch down, roll right side down): map-frame objects");
  c->add_option("--intrinsics", f->intrinsics,
                "fx,fy,cx,cy,width,height: re-grid unorganised clouds onto this camera's pixels "
                "(default: the pixel lattice their points lie on, when they do)");
  c->add_option("--frame-stride", f->frame_stride, "every n-th frame of a TUM RGB-D sequence")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  c->add_option("--labels", f->labels,
                "mosd: score labelled clouds (label 1-9 the table, 10 k + j part j of object "
                "k) against the table plane and the object proposals");
  RunInOutputFolder(c, &f->run, [f] { pipeline::RunExtractObjects(*f); });
}

}  // namespace hsm::app
