// hsm render: RGB-D sequences (TUM layout) rendered from real skeleton motion: depth,
// intensity, person masks and the ground-truth skeleton, from viewpoints on a circle around the
// person, in a simple office scene.
#include "common.h"
#include "hsm/pipeline/render.h"

namespace hsm::app {

void RegisterRender(CLI::App& app) {
  static pipeline::RenderCommandOptions flags;
  auto* f = &flags;
  CLI::App* c = AddCommand(
      &app, "render",
      "Render RGB-D sequences (TUM layout) from real skeleton motion (thesis §4.1.2).\n\n"
      "A body of capsules around the 15 joints moves as the recorded skeleton (in colour: a\n"
      "skin-coloured face and hands, hair, clothes, drawn from the seed per sequence), in a\n"
      "simple office (floor, walls, desk, chair, sofa), seen by a pinhole camera with the\n"
      "Kinect's faults (range limits, disparity noise and 1/8-pixel quantisation, no depth at\n"
      "depth edges) from --views viewpoints on a circle of --radius around the person (the\n"
      "thesis: 1.5 m, 240 views per turn). --config may hold camera: (fx fy cx cy width height\n"
      "depth_scale height_m pitch_deg roll_deg) and render: (body: capsule radii; sensor:\n"
      "noise, min_range_m, max_range_m, baseline_m, disparity_sigma_px, disparity_step_px,\n"
      "edge_jump_ratio, person_albedo); lib/hsm/sim/rgbd_render.h documents them.\n"
      "Outputs: <out>/<sequence>/viewNNN/ in the TUM RGB-D layout (rgb/ = intensity, depth/,\n"
      "rgb.txt, depth.txt, camera.yaml) with mask/ (0 background, 1 and 2 the people) and\n"
      "skeleton.jsonl (per frame: joints in camera metres and pixels); render.json indexes\n"
      "the views. Deterministic per --seed.\n\n"
      "Examples:\n"
      "  hsm render --skeletons $HSM_DATA/skeletons/florence --format florence \\\n"
      "      --views 8 --stride 3 --out out/render\n"
      "  hsm render --skeletons $HSM_DATA/skeletons/kard --format kard --people 2 \\\n"
      "      --sequence a01_s01_e01_realworld --views 240 --max-frames 1 --out out/turn");
  AddCommonFlags(c, &f->run, "out/render", kConfigFlag | kSeedFlag);
  c->add_option("--skeletons", f->skeletons, "skeleton data set folder or file")->required();
  c->add_option("--format", f->format, "cad60 | kard | florence | utkinect | hsm | rosbag")
      ->required();
  c->add_option("--labels", f->labels, "labels CSV (file,person,activity), e.g. for CAD-60");
  c->add_option("--sequence", f->sequence,
                "sequence ids, comma-separated (default: the first --max-sequences)");
  c->add_option("--max-sequences", f->max_sequences,
                "sequences rendered without --sequence (0: all)")
      ->capture_default_str();
  c->add_option("--mapping", f->mapping,
                "render only the sequences whose activity this hsm.label-mapping sends to a "
                "context (e.g. datasets/kard/office-contexts.yaml)")
      ->check(CLI::ExistingFile);
  c->add_option("--views", f->views, "viewpoints evenly spaced on the circle")
      ->capture_default_str();
  c->add_option("--view-offset", f->view_offset_deg, "angle of the first viewpoint, degrees")
      ->capture_default_str();
  c->add_option("--radius", f->radius_m, "circle radius, metres")->capture_default_str();
  c->add_option("--people", f->people, "1, or 2 (the next sequence, 2.3 m away)")
      ->capture_default_str();
  c->add_option("--stride", f->stride, "render every n-th frame")->capture_default_str();
  c->add_option("--max-frames", f->max_frames, "frames per view (0: all)")->capture_default_str();
  RunInOutputFolder(c, &f->run, [f] { pipeline::RunRender(*f); });
}

}  // namespace hsm::app
