// hsm extract rgbd: depth human detection and tracking (thesis §4.1.2.2) over TUM RGB-D
// sequences, with precision / recall against the renderer's masks when present.
#include "common.h"
#include "hsm/pipeline/extract_rgbd.h"

namespace hsm::app {

void RegisterExtractRgbd(CLI::App* extract) {
  static pipeline::ExtractRgbdOptions flags;
  auto* f = &flags;
  CLI::App* c = AddCommand(
      extract, "rgbd",
      "Detect and track people in TUM RGB-D sequences or ROS 1 bags by depth (thesis §4.1.2.2).\n"
      "Each input is a sequence folder (rgb.txt, depth.txt, rgb/, depth/) or a folder holding\n"
      "several (e.g. the output of hsm render). The camera comes from --config camera:, else\n"
      "the sequence's camera.yaml, else Kinect v1 defaults.\n\n"
      "A ROS 1 bag is read with --bag, --depth-topic and --rgb-topic (sensor_msgs/Image; depth\n"
      "16UC1 millimetres or 32FC1 metres, colour rgb8, bgr8, rgba8, bgra8 or mono8), its frames\n"
      "paired by header stamp as a folder's (messages out of stamp order are taken in stamp\n"
      "order). The intrinsics come from the first sensor_msgs/CameraInfo of\n"
      "--camera-info-topic (default: the depth topic's sibling camera_info); when the bag has\n"
      "none, from --config camera: (or the defaults) with a warning. The pose above the floor\n"
      "(height_m, pitch_deg, roll_deg) and max_difference_s always come from --config camera:.\n\n"
      "--config may also hold\n"
      "detection: (depth_cut_m, floor_cut_m, scan_top_m, scan_bottom_m, slice_m,\n"
      "min_slice_points, epsilon_m, neighbour_m, neighbour_px, min_body_points, merge_radius_m,\n"
      "limb_radius_m, limb_max_share, skin_ratio_min, decimate),\n"
      "tracking: (max_speed_m_s, gate_floor_m, max_gap_s, speed_window_s), hog: (window_w,\n"
      "window_h, cell_px, bins, channels, depth_range_m) and extract: (min_truth_pixels,\n"
      "iou_threshold, window_s, every_s, source).\n\n"
      "Writes detections.jsonl (per frame: box, points, head and floor position, track, speed\n"
      "E[|v|] of eq. 2.13; with the renderer's masks the matched person and IoU; with --model\n"
      "P(context) and the context), features.csv (skeleton-free features of every detection:\n"
      "track, head height, speed, HOG), summary.json / summary.md (precision and recall\n"
      "against the masks when present, ms per frame). With --model (of hsm train hog) also two\n"
      "observation logs for hsm map-replay at --place: frames.jsonl (every detection's\n"
      "P(context)) and evidence.jsonl (per track, the mean over the trailing extract.window_s,\n"
      "1 s, every extract.every_s, 1 s), with ground truth from the renderer's activities when\n"
      "--mapping is given. A bad frame stops the run naming it, or with --skip-bad is skipped\n"
      "and counted.\n\n"
      "Example:\n"
      "  hsm render --skeletons $HSM_DATA/skeletons/kard --format kard --people 2 --out r\n"
      "  hsm extract rgbd r --out out/detections\n"
      "  hsm extract rgbd --bag office.bag --depth-topic /camera/depth/image_raw\n"
      "      --rgb-topic /camera/rgb/image_color --config robot.yaml --out out/bag\n"
      "  hsm extract rgbd r --model out/hog-kard/model.json --mapping\n"
      "      datasets/kard/office-contexts.yaml --place desk1 --out out/rgbd-evidence");
  AddCommonFlags(c, &f->run, "out/extract-rgbd", kConfigFlag);
  c->add_option("inputs", f->inputs, "sequence folders (or none with --bag)");
  c->add_option("--bag", f->bag, "a ROS 1 bag: one more sequence, from its image topics")
      ->check(CLI::ExistingFile);
  c->add_option("--depth-topic", f->topics.depth,
                "the bag's depth sensor_msgs/Image topic (16UC1 mm or 32FC1 m)");
  c->add_option("--rgb-topic", f->topics.rgb,
                "the bag's colour sensor_msgs/Image topic (rgb8, bgr8, rgba8, bgra8, mono8)");
  c->add_option("--camera-info-topic", f->topics.camera_info,
                "the bag's sensor_msgs/CameraInfo topic (default: the depth topic's sibling "
                "camera_info; `none`: the config's camera: intrinsics)");
  c->add_flag("--skip-bad", f->skip_bad, "skip and count bad frames instead of stopping");
  c->add_option("--model", f->model, "HOG model of hsm train hog: write context evidence")
      ->check(CLI::ExistingFile);
  c->add_option("--place", f->place, "the evidence records' place")->capture_default_str();
  c->add_option("--start", f->start, "seconds added to the frames' times in the evidence")
      ->capture_default_str();
  c->add_flag("--back-to-back", f->back_to_back,
              "lay the sequences' evidence end to end in time (1 s apart) instead of at their "
              "own times (rendered views all start at 0)");
  c->add_option("--mapping", f->mapping,
                "activity -> context mapping: ground truth of the evidence from the renderer's "
                "skeleton.jsonl")
      ->check(CLI::ExistingFile);
  RunInOutputFolder(c, &f->run, [f] { pipeline::RunExtractRgbd(*f); });
}

}  // namespace hsm::app
