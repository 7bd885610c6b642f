#include "hsm/pipeline/eval_groups.h"

#include <cmath>

#include "hsm/core/error.h"
#include "hsm/core/file.h"
#include "hsm/core/log.h"
#include "hsm/eval/group_eval.h"

namespace hsm::pipeline {

void RunEvalGroups(const EvalGroupsOptions& f) {
  SetQuiet(f.run.quiet);
  io::GroupReadOptions read;
  read.unit_m = f.unit_m;
  CheckAsUsage([&] { read.Check(); });
  HSM_CHECK(
      std::isfinite(f.heading_noise_deg) && f.heading_noise_deg >= 0 && f.heading_noise_deg <= 180,
      UsageError, "--heading-noise-deg must be in [0, 180], got ", f.heading_noise_deg);
  HSM_CHECK(f.resample >= 1 && f.resample <= 100, UsageError, "--resample must be in 1..100, got ",
            f.resample);
  HSM_CHECK(
      std::isfinite(f.noisy_copies_deg) && f.noisy_copies_deg >= 0 && f.noisy_copies_deg <= 180,
      UsageError, "--noisy-copies-deg must be in [0, 180], got ", f.noisy_copies_deg);
  std::vector<eval::GroupSet> sets = eval::LoadGroupSets(f.dir, read);
  eval::ResampleSequences(&sets, f.resample);  // first: a faster tracker's every frame is noisy
  std::vector<eval::GroupSet> copies;
  if (f.noisy_copies_deg > 0) {
    copies = sets;
    for (eval::GroupSet& c : copies) {
      c.recording = c.name;
      c.name += internal::Concat("+noise", f.noisy_copies_deg, "deg");
    }
    eval::PerturbHeadings(&copies, f.noisy_copies_deg * M_PI / 180, f.run.seed + 1);
  }
  eval::PerturbHeadings(&sets, f.heading_noise_deg * M_PI / 180, f.run.seed);
  for (eval::GroupSet& c : copies) sets.push_back(std::move(c));
  eval::GroupCvOptions o;
  o.threads = f.run.threads;
  o.heading_smoothing_frames = f.heading_smoothing;
  for (int w : f.heading_smoothing)
    HSM_CHECK(w >= 1 && w <= 1000, UsageError,
              "--heading-smoothing values must be in 1..1000, got ", w);
  const eval::GroupCvResult r = eval::RunGroupCrossValidation(sets, o);
  Json j = eval::GroupCvToJson(r);
  std::string md = eval::GroupCvMarkdown(r);
  j["heading_smoothing"] = f.heading_smoothing;
  const size_t title_end = md.find("\n\n") + 2;
  if (f.heading_noise_deg > 0) {
    j["heading_noise_deg"] = f.heading_noise_deg;
    j["seed"] = f.run.seed;
    md.insert(title_end,
              internal::Concat("Every heading perturbed by von Mises noise of about ",
                               f.heading_noise_deg, " deg (seed ", f.run.seed, ").\n\n"));
  }
  if (f.noisy_copies_deg > 0) {
    j["noisy_copies_deg"] = f.noisy_copies_deg;
    md.insert(title_end, internal::Concat(
                             "Every set also as a copy with von Mises heading noise of about ",
                             f.noisy_copies_deg, " deg (seed ", f.run.seed + 1,
                             "), named +noise; a copy is held out together with its original "
                             "and scored with the parameters chosen on the other recordings.\n\n"));
  }
  if (f.resample > 1) {
    j["resample"] = f.resample;
    md.insert(title_end, internal::Concat("Every sequence resampled ", f.resample,
                                          " times as densely (interpolated frames between the "
                                          "recorded ones; annotations on the recorded ones).\n\n"));
  }
  MakeDirs(f.run.out);
  WriteJsonFile(JoinPath(f.run.out, "groups-eval.json"), j);
  AtomicWriteFile(JoinPath(f.run.out, "groups-eval.md"), md);
  WriteProvenance(f.run.out, {{"data", f.dir},
                              {"unit_m", f.unit_m},
                              {"heading_noise_deg", f.heading_noise_deg},
                              {"heading_smoothing", f.heading_smoothing},
                              {"resample", f.resample},
                              {"noisy_copies_deg", f.noisy_copies_deg},
                              {"seed", f.run.seed}});
  for (const auto& m : r.methods)
    LogInfo(internal::Concat(m.method, ": held-out F1 ", m.pooled_held_out.loose.F1(), " (T=2/3), ",
                             m.pooled_held_out.strict.F1(), " (T=1), pooled over the sets"));
  LogInfo(internal::Concat(r.candidates, " parameter sets in ", r.seconds,
                           " s; report: ", JoinPath(f.run.out, "groups-eval.md")));
}

}  // namespace hsm::pipeline
