// hsm extract skeleton: per-frame skeleton features (thesis §2.4.1) from a skeleton data set.
#include "common.h"
#include "hsm/pipeline/extract_skeleton.h"

namespace hsm::app {

void RegisterExtract(CLI::App& app) {
  CLI::App* extract =
      AddCommand(&app, "extract",
                 "Extract per-frame features from recordings (skeleton, groups, rgbd, objects).\n"
                 "Run 'hsm extract skeleton --help', 'hsm extract groups --help', 'hsm extract "
                 "rgbd --help' or 'hsm extract objects --help'.");
  extract->require_subcommand(1);

  static pipeline::ExtractSkeletonOptions flags;
  auto* f = &flags;
  CLI::App* c = AddCommand(
      extract, "skeleton",
      "Skeleton features of every frame of a skeleton data set (thesis §2.4.1).\n"
      "Writes <out>/features.csv (one row per frame: both hands' (r, polar, azimuth) in the\n"
      "body-centred frame, head and back leaning, speed, head height above the feet and the\n"
      "sitting/standing posture), <out>/sequences.json (per sequence: person, activity,\n"
      "frames, invalid frames, the 'up' used) and the effective config.\n\n"
      "Formats: kard, florence, utkinect (file names carry person and activity), cad60\n"
      "(original CSV layout; needs --labels file,person,activity) and hsm (skeleton JSON\n"
      "Lines) and rosbag (a ROS 1 bag's skeleton tracker joints on /tf, e.g. openni_tracker's\n"
      "head_1 ... right_foot_1: one sequence per user; --labels names person and activity per\n"
      "bag). A frame with NaN/infinite coordinates is dropped and counted; a frame with\n"
      "unconfident joints is kept but marked invalid (train and classify skip it).\n\n"
      "Examples:\n"
      "  hsm extract skeleton $HSM_DATA/skeletons/kard --format kard --out out/kard\n"
      "  hsm extract skeleton ~/CAD-60 --format cad60 --labels ~/CAD-60/labels.csv --out "
      "out/cad60\n"
      "  hsm extract skeleton ~/bags --format rosbag --labels ~/bags/labels.csv --out out/bags");
  AddCommonFlags(c, &f->run, "out/extract-skeleton", kConfigFlag);
  c->add_option("data", f->data, "data set folder (or one file)")->required();
  c->add_option("--format", f->format, "kard, florence, utkinect, cad60, hsm or rosbag")
      ->required();
  c->add_option("--labels", f->labels,
                "CSV 'file,person,activity' (required for cad60; overrides file names)")
      ->check(CLI::ExistingFile);
  c->add_option("--fps", f->fps, "frames per second (default: the format's, 30)")
      ->check(CLI::PositiveNumber);
  c->add_option("--up", f->up,
                "where 'up' comes from: hint (the data set's y axis) or legs (estimated per "
                "sequence from the shanks, for a tilted camera); overrides the config");
  RunInOutputFolder(c, &f->run, [f] { pipeline::RunExtractSkeleton(*f); });
  RegisterExtractGroups(extract);
  RegisterExtractRgbd(extract);
  RegisterExtractObjects(extract);
}

}  // namespace hsm::app
