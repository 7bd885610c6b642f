#include "hsm/pipeline/eval_timeline.h"

#include <atomic>
#include <mutex>
#include <thread>

#include "hsm/core/error.h"
#include "hsm/core/file.h"
#include "hsm/core/log.h"
#include "hsm/eval/report.h"
#include "hsm/eval/timeline_benchmark.h"
#include "hsm/io/timeline.h"

namespace hsm::pipeline {

void RunEvalTimeline(const EvalTimelineOptions& f) {
  SetQuiet(f.run.quiet);
  Config cfg = LoadConfig(f.run);
  const io::Timeline tl = io::LoadTimeline(f.dir);
  std::optional<io::LabelMapping> lm;
  if (!f.mapping.empty()) lm = io::LoadLabelMapping(f.mapping, tl.activity_names);
  const LabelSet data_labels = lm ? lm->to : LabelSet(tl.activity_names);
  const int k = data_labels.size();
  eval::TimelineBenchmarkOptions bo;
  bo.base = mapping::ReadMappingOptions(cfg.Child("mapping"), ConfigDir(f.run), &data_labels);
  cfg.Finish();
  bo.learn_from = f.learn_from;
  bo.seed = f.run.seed;
  HSM_CHECK(f.classifier_mode == "row" || f.classifier_mode == "sampled", UsageError,
            "--classifier-mode must be row or sampled, got '", f.classifier_mode, "'");
  bo.classifier_mode = f.classifier_mode == "row" ? mapping::SimulatedClassifier::Mode::kRow
                                                  : mapping::SimulatedClassifier::Mode::kSampled;

  std::vector<eval::TimelineVariant> variants;
  const auto all = eval::VariantsFor(bo.base);
  if (f.variants.empty()) {
    variants = all;
  } else {
    for (const auto& name : f.variants) {
      bool found = false;
      for (const auto& v : all)
        if (v.name == name) {
          variants.push_back(v);
          found = true;
        }
      std::string names;
      for (const auto& v : all) names += (names.empty() ? "" : ", ") + v.name;
      HSM_CHECK(found, UsageError, "--variants: unknown variant '", name, "' (known: ", names, ")");
    }
  }
  std::vector<mapping::SimulatedClassifier> clfs;
  for (const auto& spec : f.classifiers) {
    HSM_CHECK(!(lm && spec == "matrix"), UsageError,
              "--classifiers matrix needs the dataset's own labels (no --mapping)");
    clfs.push_back(mapping::SimulatedClassifier::FromSpec(spec, k, f.dir));
  }
  // Jobs run in parallel; each has its own seeded stream, so results do not depend on --threads.
  struct Job {
    size_t c, v;
  };
  std::vector<Job> jobs;
  for (size_t c = 0; c < clfs.size(); ++c)
    for (size_t v = 0; v < variants.size(); ++v) jobs.push_back({c, v});
  std::vector<eval::TimelineResult> results(jobs.size());
  std::atomic<size_t> next{0}, done{0};
  std::mutex mu;
  std::exception_ptr error;
  auto worker = [&] {
    for (size_t i; (i = next++) < jobs.size();) {
      try {
        results[i] = eval::RunTimelineVariant(tl, lm ? &*lm : nullptr, clfs[jobs[i].c],
                                              f.classifiers[jobs[i].c], variants[jobs[i].v], bo);
        const size_t d = ++done;
        std::lock_guard<std::mutex> lock(mu);
        LogInfo(internal::Concat("[", d, "/", jobs.size(), "] classifier ", results[i].classifier,
                                 ", ", results[i].variant, ": pooled accuracy ",
                                 std::to_string(results[i].pooled_accuracy), " (",
                                 std::to_string(results[i].seconds), " s)"));
      } catch (...) {
        std::lock_guard<std::mutex> lock(mu);
        if (!error) error = std::current_exception();
      }
    }
  };
  std::vector<std::thread> pool;
  for (int i = 0; i < std::max(1, f.run.threads); ++i) pool.emplace_back(worker);
  for (auto& t : pool) t.join();
  if (error) std::rethrow_exception(error);

  eval::TimelineReportInfo info;
  info.dataset = f.dir;
  info.days = tl.days();
  info.labels = lm ? lm->to.names() : tl.activity_names;
  info.learn_from = f.learn_from;
  info.classifier_mode = f.classifier_mode;
  info.seed = f.run.seed;
  MakeDirs(f.run.out);
  Json effective = {{"mapping", bo.base.ToJson()},          {"dataset", f.dir},
                    {"label_mapping", f.mapping},           {"learn_from", f.learn_from},
                    {"classifier_mode", f.classifier_mode}, {"seed", f.run.seed}};
  eval::WriteTimelineReport(f.run.out, info, results);
  WriteProvenance(f.run.out, effective);
  LogInfo("report: " + JoinPath(f.run.out, "timeline-report.md") + " and .json");
}

}  // namespace hsm::pipeline
