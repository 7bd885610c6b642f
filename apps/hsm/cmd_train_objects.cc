// hsm train objects: object category recognition (thesis §2.3.1, §4.1.1.1, Table 4-1).
#include "common.h"
#include "hsm/pipeline/train_objects.h"

namespace hsm::app {

void RegisterTrainObjects(CLI::App* train) {
  static pipeline::TrainObjectsOptions flags;
  auto* f = &flags;
  CLI::App* c = AddCommand(
      train, "objects",
      "Train and evaluate object category recognition (thesis §2.3.1, Table 4-1).\n"
      "Views of objects (organised crops with a mask) are described by HSSD (sparse codes of\n"
      "spin images), depth HSSL and intensity HSSL (sparse codes of 8 x 8 patches), each over a\n"
      "dictionary of 64 words learned from the training views, max-pooled over a 1/2/4 spatial\n"
      "pyramid, and by VFH (PCL) as the baseline; blocks are concatenated and classified by a\n"
      "linear SVM (liblinear). Every row of Table 4-1 is scored over --trials trials, each\n"
      "holding out --hold-out groups of every category (Washington: instances, the data set's\n"
      "own protocol; mOSD: scenes; rendered meshes: camera heights), dictionaries learned in each "
      "trial from its training views\n"
      "only. Then a final model on every view.\n"
      "--config may hold recognition: (image_px, whiten_px, spin_grid, spin_width, spin_radius_m,\n"
      "normal_radius_m, max_points, patch_px, patch_step, pyramid_levels, patches_per_view,\n"
      "layers (2: the second layer of §4.1.1.1), layer2_pool, layer2_group, layer2_dims,\n"
      "layer2_atoms, atoms, nonzeros, iterations, max_samples, vfh_normal_radius_m,\n"
      "vfh_max_points, c, block_weights (equal or inner-cv: how combinations weight blocks); for\n"
      "--meshes render_elevations_deg, render_azimuths, render_distance_m, render_scale_jitter,\n"
      "render_max_extent_m).\n\n"
      "Writes <out>/model.json, report.md / report.json, table-4-1.json, one\n"
      "confusion-<blocks>.png per row, timing.json and the effective config.\n\n"
      "Examples:\n"
      "  hsm train objects --washington $HSM_DATA/objects/uw-rgbd --threads 2 --out out/uw\n"
      "  hsm train objects --mosd $HSM_DATA/objects/mosd/learn --hold-out 3 --out out/mosd\n"
      "  hsm train objects --meshes $HSM_DATA/objects/meshes --threads 2 --out out/meshes");
  AddCommonFlags(c, &f->run, "out/train-objects");
  c->add_option("--washington", f->washington,
                "a Washington RGB-D Object Dataset folder (<category>/<instance>/*_crop.png ...)")
      ->check(CLI::ExistingDirectory);
  c->add_option("--mosd", f->mosd, "a folder of mOSD learn scenes (learn<N>.pcd): box vs cylinder")
      ->check(CLI::ExistingDirectory);
  c->add_option("--meshes", f->meshes,
                "a folder of meshes (*.obj, *.dae; category = the model folder): views rendered "
                "with Kinect-like noise, camera heights held out")
      ->check(CLI::ExistingDirectory);
  c->add_option("--trials", f->trials, "trials of the protocol")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  c->add_option("--hold-out", f->hold_out, "groups of every category held out per trial")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  c->add_option("--descriptor", f->model_blocks,
                "the final model's blocks, comma-separated from hssd, depth, intensity, vfh "
                "(default hssd,intensity,depth; without colour hssd,depth)");
  c->add_flag("--no-protocol", f->no_protocol, "train the final model only");
  c->add_option("--title", f->title, "data set name for the report and figures");
  RunInOutputFolder(c, &f->run, [f] { pipeline::RunTrainObjects(*f); });
}

}  // namespace hsm::app
