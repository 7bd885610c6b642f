#include "hsm/pipeline/train_objects.h"

#include <optional>

#include "hsm/core/file.h"
#include "hsm/core/log.h"
#include "hsm/core/progress.h"
#include "hsm/eval/object_recognition.h"
#include "hsm/learn/object_classifier.h"
#include "hsm/viz/render.h"

namespace hsm::pipeline {

namespace {

// The recognition: section of a config (absent keys keep their defaults).
void ReadRecognitionOptions(const Config& c, eval::RecognitionOptions* o,
                            eval::MeshSetOptions* mo) {
  c.Get("render_elevations_deg", &mo->elevations_deg);
  c.Get("render_azimuths", &mo->azimuths);
  c.Get("render_distance_m", &mo->distance_m);
  c.Get("render_scale_jitter", &mo->scale_jitter);
  c.Get("render_max_extent_m", &mo->max_extent_m);
  auto& m = o->descriptor.maps;
  c.Get("image_px", &m.image_px);
  c.Get("whiten_px", &m.whiten_px);
  c.Get("spin_grid", &m.spin_grid);
  c.Get("spin_width", &m.spin_width);
  c.Get("spin_radius_m", &m.spin_radius_m);
  c.Get("normal_radius_m", &m.normal_radius_m);
  c.Get("max_points", &m.max_points);
  auto& d = o->descriptor;
  c.Get("patch_px", &d.patch_px);
  c.Get("patch_step", &d.patch_step);
  c.Get("pyramid_levels", &d.pyramid_levels);
  c.Get("patches_per_view", &d.patches_per_view);
  c.Get("layers", &d.layers);
  c.Get("layer2_pool", &d.layer2_pool);
  c.Get("layer2_group", &d.layer2_group);
  c.Get("layer2_dims", &d.layer2_dims);
  c.Get("layer2_atoms", &d.layer2_atoms);
  c.Get("atoms", &d.coding.atoms);
  c.Get("nonzeros", &d.coding.nonzeros);
  c.Get("iterations", &d.coding.iterations);
  c.Get("max_samples", &d.coding.max_samples);
  c.Get("vfh_normal_radius_m", &o->vfh.normal_radius_m);
  c.Get("vfh_max_points", &o->vfh.max_points);
  c.Get("c", &o->svm.c);
  std::string weighting(learn::BlockWeightingName(o->weighting));
  c.Get("block_weights", &weighting);
  try {
    o->weighting = learn::ParseBlockWeighting(weighting);
  } catch (const ConfigError& e) {
    throw ConfigError(std::string("recognition.block_weights: ") + e.what());
  }
}

}  // namespace

void RunTrainObjects(const TrainObjectsOptions& f) {
  SetQuiet(f.run.quiet);
  const auto start = std::chrono::steady_clock::now();
  Config cfg = LoadConfig(f.run);
  eval::RecognitionOptions o;
  eval::MeshSetOptions mo;
  ReadRecognitionOptions(cfg.Child("recognition"), &o, &mo);
  cfg.Finish();
  o.trials = f.trials;
  o.hold_out = f.hold_out;
  o.seed = f.run.seed;
  o.threads = f.run.threads;
  o.descriptor.coding.seed = f.run.seed;
  mo.seed = f.run.seed;
  CheckAsUsage([&] {
    o.Check();
    mo.Check();
  });
  HSM_CHECK(!f.washington.empty() + !f.mosd.empty() + !f.meshes.empty() == 1, UsageError,
            "give one data set: --washington DIR, --mosd DIR or --meshes DIR");

  std::vector<std::string> blocks = SplitList(f.model_blocks);
  if (!blocks.empty()) CheckAsUsage([&] { learn::ChannelsOfBlocks(blocks); });

  const auto t_read = std::chrono::steady_clock::now();
  std::optional<Progress> bar;
  auto load_progress = [&](int done, int total) {
    if (!bar) bar.emplace("reading views", f.run.quiet ? 0 : total);
    bar->Update(done);
  };
  std::vector<std::string> warnings;
  eval::RecognitionSet set;
  if (!f.washington.empty()) {
    set = eval::LoadWashingtonSet(f.washington, load_progress);
  } else if (!f.mosd.empty()) {
    set = eval::LoadMosdShapeSet(f.mosd, 8, load_progress);
  } else {
    set = eval::RenderMeshSet(eval::FindMeshes(f.meshes), mo, &warnings, load_progress);
  }
  for (const auto& w : warnings) LogWarning(w);
  if (bar) bar->Finish();
  bar.reset();
  if (!f.title.empty()) set.title = f.title;
  const double read_s = SecondsSince(t_read);
  bool colour = true;
  for (const auto& v : set.views) colour = colour && v.cloud.rgb.size() == v.cloud.size();
  LogInfo(internal::Concat(set.views.size(), " views of ", set.categories.size(), " categories (",
                           Joined(set.categories), ") read in ", read_s, " s"));
  if (blocks.empty()) {
    blocks = colour ? std::vector<std::string>{"hssd", "intensity", "depth"}
                    : std::vector<std::string>{"hssd", "depth"};
  }
  if (!colour) {
    HSM_CHECK(std::find(blocks.begin(), blocks.end(), "intensity") == blocks.end(), UsageError,
              set.title, ": the views have no colour, so there is no intensity block");
  }
  MakeDirs(f.run.out);
  Json report = JsonHeader("object-training-report", 1);
  Json timing = {{"read_s", read_s}};
  std::string md;
  const std::string model_name = Joined(blocks);
  if (!f.no_protocol) {
    std::optional<Progress> pbar;
    const auto t0 = std::chrono::steady_clock::now();
    const eval::RecognitionReport r =
        eval::RunRecognitionProtocol(set, o, [&](int done, int total) {
          if (!pbar) pbar.emplace("trials", f.run.quiet ? 0 : total);
          pbar->Update(done);
        });
    if (pbar) pbar->Finish();
    timing["protocol_s"] = SecondsSince(t0);
    report["protocol"] = r.ToJson();
    md += r.Markdown();
    WriteJsonFile(JoinPath(f.run.out, "table-4-1.json"), r.ToJson());
    for (const auto& row : r.rows) {
      std::string slug;
      for (const auto& b : row.features.blocks) {
        if (!slug.empty()) slug += '+';
        slug += b;
      }
      viz::RenderConfusionMatrix(row.pooled, set.categories, set.title + ": " + row.features.name,
                                 JoinPath(f.run.out, "confusion-" + slug + ".png"));
    }
    LogInfo(internal::Concat("\n", r.Markdown()));
  }
  // The final model, on every view.
  std::vector<const io::PointCloud*> views;
  std::vector<std::string> names, groups;
  for (const auto& v : set.views) {
    views.push_back(&v.cloud);
    names.push_back(v.name);
    groups.push_back(v.group);
  }
  const auto t_model = std::chrono::steady_clock::now();
  std::optional<Progress> mbar;
  const learn::ObjectClassifier model = learn::ObjectClassifier::Train(
      views, names, set.Labels(), set.categories, blocks, o.descriptor, o.vfh, o.svm, f.run.threads,
      [&](int done, int total) {
        if (!mbar) mbar.emplace("final model", f.run.quiet ? 0 : total);
        mbar->Update(done);
      },
      groups, 3, o.weighting);
  if (mbar) mbar->Finish();
  timing["final_model_s"] = SecondsSince(t_model);
  const std::string model_path = JoinPath(f.run.out, "model.json");
  WriteJsonFile(model_path, model.ToJson(), false);
  md += internal::Concat("\n## Final model\n\n`model.json`: ", model_name, " on all ",
                         set.views.size(), " views (", Joined(set.categories),
                         "); softmax temperature ", model.svm.temperature(),
                         ", fitted on 3 inner folds that hold out whole groups.\n");
  report["title"] = set.title;
  report["warnings"] = warnings;
  report["model"] = {{"blocks", blocks}, {"views", set.views.size()}};
  const Json effective = {{"washington", f.washington},
                          {"mosd", f.mosd},
                          {"meshes", f.meshes},
                          {"render",
                           {{"elevations_deg", mo.elevations_deg},
                            {"azimuths", mo.azimuths},
                            {"distance_m", mo.distance_m},
                            {"scale_jitter", mo.scale_jitter},
                            {"max_extent_m", mo.max_extent_m}}},
                          {"trials", o.trials},
                          {"hold_out", o.hold_out},
                          {"descriptor", o.descriptor.ToJson()},
                          {"vfh", o.vfh.ToJson()},
                          {"svm", o.svm.ToJson()},
                          {"blocks", blocks},
                          {"seed", f.run.seed}};
  WriteTrainingReport(f.run.out, report, md, &timing, effective, model_path, start);
}

}  // namespace hsm::pipeline
