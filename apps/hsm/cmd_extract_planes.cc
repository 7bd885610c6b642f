// hsm extract planes: planes and large structures (floor, walls, tables) of organised point
// clouds (thesis §2.3.2).
#include "common.h"
#include "hsm/pipeline/extract_planes.h"

namespace hsm::app {

void RegisterExtractPlanes(CLI::App* extract) {
  static pipeline::ExtractPlanesOptions flags;
  auto* f = &flags;
  CLI::App* c = AddCommand(
      extract, "planes",
      "Planes of organised point clouds and the structures they are (thesis §2.3.2).\n"
      "Each input is a PCD file (ascii, binary or binary_compressed; organised, in the camera's\n"
      "optical frame: x right, y down, z forward) or a folder searched for *.pcd. PCL's\n"
      "organised multi-plane segmentation finds the planes; up comes from the largest plane\n"
      "facing the camera's -y; rules name each plane floor (the lowest horizontal plane, 1 m or\n"
      "more below the camera), table (horizontal, 0.4-1.1 m above the floor; with no floor in\n"
      "view, the largest horizontal plane below the camera), wall (vertical, 0.5 m2 or more) or\n"
      "other. --config may hold planes: (min_inliers, angular_threshold_deg,\n"
      "distance_threshold_m, max_depth_change_m, normal_smoothing_px, max_curvature,\n"
      "max_up_tilt_deg, horizontal_tol_deg, vertical_tol_deg, min_floor_drop_m,\n"
      "table_min_height_m, table_max_height_m, min_table_area_m2, min_wall_area_m2).\n\n"
      "Writes planes.jsonl (per cloud: up, floor found, every plane's kind, points, normal,\n"
      "offset, centroid, height, area and extent), <cloud>.png (the planes coloured and named),\n"
      "summary.md / summary.json; with --table-labels the table plane's point IoU against the\n"
      "labelled table.\n\n"
      "Example:\n"
      "  hsm extract planes $HSM_DATA/objects/mosd/learn --table-labels 1-9 --out out/planes");
  AddCommonFlags(c, &f->run, "out/extract-planes", kConfigFlag);
  c->add_option("inputs", f->inputs, "PCD files and/or folders of them")
      ->required()
      ->check(CLI::ExistingPath);
  c->add_option("--focal-px", f->focal_px, "the camera's focal length, pixels (for areas)")
      ->capture_default_str();
  c->add_option("--table-labels", f->table_labels,
                "LO-HI: labels of the supporting table in labelled clouds (mOSD: 1-9): score "
                "the table plane");
  c->callback([f] { pipeline::RunExtractPlanes(*f); });
}

}  // namespace hsm::app
