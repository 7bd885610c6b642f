// hsm eval timeline: the ECAI-2016 temporal-context benchmark protocol on hsm's maps.
#include <atomic>
#include <mutex>
#include <thread>

#include "common.h"
#include "hsm/core/error.h"
#include "hsm/core/file.h"
#include "hsm/core/log.h"
#include "hsm/eval/report.h"
#include "hsm/eval/timeline_benchmark.h"
#include "hsm/io/timeline.h"

namespace hsm::app {
namespace {

struct EvalTimelineFlags {
  CommonFlags common;
  std::string dir;
  std::vector<std::string> classifiers = {"0.2", "0.8", "matrix"};
  std::vector<std::string> variants;
  std::string mapping;
  std::string learn_from = "recognition";
  std::string classifier_mode = "row";
};

void RunEvalTimeline(const EvalTimelineFlags& f) {
  SetQuiet(f.common.quiet);
  Config cfg = LoadConfig(f.common);
  const io::Timeline tl = io::LoadTimeline(f.dir);
  std::optional<io::LabelMapping> lm;
  if (!f.mapping.empty()) lm = io::LoadLabelMapping(f.mapping, tl.activity_names);
  const LabelSet data_labels = lm ? lm->to : LabelSet(tl.activity_names);
  const int k = data_labels.size();
  eval::TimelineBenchmarkOptions bo;
  bo.base = mapping::ReadMappingOptions(
      cfg.Child("mapping"), f.common.config.empty() ? "." : DirName(f.common.config), &data_labels);
  cfg.Finish();
  bo.learn_from = f.learn_from;
  bo.seed = f.common.seed;
  HSM_CHECK(f.classifier_mode == "row" || f.classifier_mode == "sampled", UsageError,
            "--classifier-mode must be row or sampled, got '", f.classifier_mode, "'");
  bo.classifier_mode = f.classifier_mode == "row" ? mapping::SimulatedClassifier::Mode::kRow
                                                  : mapping::SimulatedClassifier::Mode::kSampled;

  std::vector<eval::TimelineVariant> variants;
  const auto all = eval::StandardVariants();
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
        LogInfo("[" + std::to_string(d) + "/" + std::to_string(jobs.size()) + "] classifier " +
                results[i].classifier + ", " + results[i].variant + ": pooled accuracy " +
                std::to_string(results[i].pooled_accuracy) + " (" +
                std::to_string(results[i].seconds) + " s)");
      } catch (...) {
        std::lock_guard<std::mutex> lock(mu);
        if (!error) error = std::current_exception();
      }
    }
  };
  std::vector<std::thread> pool;
  for (int i = 0; i < std::max(1, f.common.threads); ++i) pool.emplace_back(worker);
  for (auto& t : pool) t.join();
  if (error) std::rethrow_exception(error);

  eval::TimelineReportInfo info;
  info.dataset = f.dir;
  info.days = tl.days();
  info.labels = lm ? lm->to.names() : tl.activity_names;
  info.learn_from = f.learn_from;
  info.classifier_mode = f.classifier_mode;
  info.seed = f.common.seed;
  MakeDirs(f.common.out);
  Json effective = {{"mapping", bo.base.ToJson()},          {"dataset", f.dir},
                    {"label_mapping", f.mapping},           {"learn_from", f.learn_from},
                    {"classifier_mode", f.classifier_mode}, {"seed", f.common.seed}};
  eval::WriteTimelineReport(f.common.out, info, results);
  WriteProvenance(f.common.out, effective);
  LogInfo("report: " + JoinPath(f.common.out, "timeline-report.md") + " and .json");
}

}  // namespace

void RegisterEval(CLI::App& app) {
  CLI::App* eval = app.add_subcommand("eval", "evaluation protocols and reports");
  eval->require_subcommand(1);
  static EvalTimelineFlags flags;  // outlives parsing: the callbacks run inside app.parse()
  auto* f = &flags;
  CLI::App* t = AddCommand(
      eval, "timeline",
      "ECAI-2016 temporal-context benchmark on an activity timeline.\n\n"
      "For every minute whose true activity is not None, a simulated classifier (confusion\n"
      "matrix C: diagonal d, off-diagonal (1-d)/(K-1), or the dataset's confusion.matrix) gives\n"
      "the likelihood row C[true]; it is fused with the historical maps' priors and the\n"
      "temporal term (eq. 2.18); the posterior is sampled (--seed) to give the recognised\n"
      "label; the maps learn from that recognition only. Reports pooled accuracy and mean\n"
      "per-day accuracy for every variant x classifier as timeline-report.json and .md.\n\n"
      "Example:\n"
      "  hsm eval timeline $HSM_DATA/timelines/aruba --out out/ecai --threads 2");
  AddCommonFlags(t, &f->common, "out/eval-timeline");
  t->add_option("dir", f->dir, "timeline folder (activity.min, location.min, *.names)")
      ->required()
      ->check(CLI::ExistingDirectory);
  t->add_option("--classifiers", f->classifiers,
                "comma-separated: a diagonal d (0.2, 0.8, ...), 'matrix' (the dataset's "
                "confusion.matrix) or a matrix file")
      ->delimiter(',')
      ->capture_default_str();
  t->add_option("--variants", f->variants,
                "comma-separated subset of: none, T, day, day+T, day+week, day+week+T, "
                "'dirichlet day+week', 'dirichlet day+week+T', day+week+T-prior, 'dirichlet "
                "day+week+T-prior' (default all)")
      ->delimiter(',');
  t->add_option("--mapping", f->mapping,
                "label mapping YAML onto other labels, e.g. datasets/aruba/office-contexts.yaml")
      ->check(CLI::ExistingFile);
  t->add_option("--learn-from", f->learn_from,
                "what the historical maps learn from: recognition (one-hot of the sampled "
                "label), recognition-likelihood (its confusion column C[.][j]) or posterior")
      ->capture_default_str();
  t->add_option("--classifier-mode", f->classifier_mode,
                "row: the benchmark's likelihood row C[true]; sampled: a detection j ~ C[true] "
                "and the likelihood column C[.][j]")
      ->capture_default_str();
  t->callback([f] { RunEvalTimeline(*f); });
  RegisterEvalGroups(eval);
}

}  // namespace hsm::app
