// hsm extract groups: human-human / human-object evidence (thesis eq. 2.12, 2.14, 2.15) and
// conversational groups from F-formation data sets or hsm observation logs.
#include "common.h"
#include "hsm/pipeline/extract_groups.h"

namespace hsm::app {

void RegisterExtractGroups(CLI::App* extract) {
  static pipeline::ExtractGroupsOptions flags;
  auto* f = &flags;
  CLI::App* c = AddCommand(
      extract, "groups",
      "Human-human (and human-object) evidence of every person, and conversational groups.\n"
      "For each person of each frame, over the people (and objects) of their nearby region\n"
      "(human_evidence.nearby_radius_m; line of sight through --map when given): H.mprox, the\n"
      "mean proximity (thesis eq. 2.14), H.ord, the orderliness C(N, 2) / N_line with N_line the\n"
      "minimum line cover (eq. 2.15), and with --objects L.<class> (eq. 2.12).\n\n"
      "Inputs: F-formation data sets (a folder with features.txt / groundtruth.txt, or a root\n"
      "such as $HSM_DATA/groups holding several; positions in --unit-m metres per unit), or hsm\n"
      "observation logs (*.jsonl: the people of every pose record get the evidence terms).\n"
      "Outputs in --out, per data-set sequence <name>/: evidence.jsonl (a pose record per frame:\n"
      "an overhead camera seeing everyone; each person's truth is 'social' in an annotated group,\n"
      "--alone-label otherwise), scene.yaml/.pgm (free space: hsm map-replay --map), groups.jsonl\n"
      "(detected and annotated groups per frame); people.csv (one row per person and frame:\n"
      "evidence, detected group, truth social/alone: hsm fit-logistic input), summary.md/.json\n"
      "(detection precision / recall / F1 at T = 2/3 and 1). Logs: <out>/<stem>.evidence.jsonl\n"
      "and, with --objects, objects-logistic.json (the Table 2-1 prior model).\n\n"
      "Examples:\n"
      "  hsm extract groups $HSM_DATA/groups --out out/groups\n"
      "  hsm map-replay --log out/groups/coffeebreak/seq1/evidence.jsonl \\\n"
      "      --map out/groups/coffeebreak/seq1/scene.yaml --cell-size 0.5 --out out/cb1-map\n"
      "  hsm extract groups observations.jsonl --map office.yaml --objects objects.yaml "
      "--out out/ev");
  AddCommonFlags(c, &f->run, "out/extract-groups", kConfigFlag);
  c->add_option("inputs", f->inputs, "group data set folder(s) and/or observation logs (.jsonl)")
      ->required()
      ->check(CLI::ExistingPath);
  c->add_option("--unit-m", f->unit_m, "metres per position unit of the data sets")
      ->capture_default_str();
  c->add_option("--fps", f->fps, "frame numbers per second (record t = frame / fps)")
      ->capture_default_str();
  c->add_option("--method", f->method, "group detector: ospace (default) or proximity");
  c->add_option("--group-label", f->group_label,
                "truth of people in an annotated group (default social)");
  c->add_option("--alone-label", f->alone_label,
                "truth of people of an annotated frame in no group (default: none)");
  c->add_option("--map", f->map_yaml, "occupancy map for line of sight (logs)")
      ->check(CLI::ExistingFile);
  c->add_option("--objects", f->objects,
                "YAML objects: [{class, x, y, theta?}] of the scene (logs): adds L.<class>")
      ->check(CLI::ExistingFile);
  RunInOutputFolder(c, &f->run, [f] { pipeline::RunExtractGroups(*f); });
}

}  // namespace hsm::app
