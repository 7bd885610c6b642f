// hsm eval groups: conversational-group detection on the F-formation data sets, its parameters
// chosen by leave-one-set-out cross-validation.
#include "common.h"
#include "hsm/core/error.h"
#include "hsm/core/file.h"
#include "hsm/core/log.h"
#include "hsm/eval/group_eval.h"

namespace hsm::app {
namespace {

struct EvalGroupsFlags {
  CommonFlags common;
  std::string dir;
  double unit_m = 0.01;
};

void RunEvalGroups(const EvalGroupsFlags& f) {
  SetQuiet(f.common.quiet);
  io::GroupReadOptions read;
  read.unit_m = f.unit_m;
  try {
    read.Check();
  } catch (const ConfigError& e) {
    throw UsageError(e.what());
  }
  const std::vector<eval::GroupSet> sets = eval::LoadGroupSets(f.dir, read);
  eval::GroupCvOptions o;
  o.threads = f.common.threads;
  const eval::GroupCvResult r = eval::RunGroupCrossValidation(sets, o);
  MakeDirs(f.common.out);
  WriteJsonFile(JoinPath(f.common.out, "groups-eval.json"), eval::GroupCvToJson(r));
  AtomicWriteFile(JoinPath(f.common.out, "groups-eval.md"), eval::GroupCvMarkdown(r));
  WriteProvenance(f.common.out, {{"data", f.dir}, {"unit_m", f.unit_m}});
  for (const auto& m : r.methods)
    LogInfo(internal::Concat(m.method, ": held-out F1 ", m.pooled_held_out.loose.F1(), " (T=2/3), ",
                             m.pooled_held_out.strict.F1(), " (T=1), pooled over the sets"));
  LogInfo(internal::Concat(r.candidates, " parameter sets in ", r.seconds,
                           " s; report: ", JoinPath(f.common.out, "groups-eval.md")));
}

}  // namespace

void RegisterEvalGroups(CLI::App* eval) {
  static EvalGroupsFlags flags;
  auto* f = &flags;
  CLI::App* c = AddCommand(
      eval, "groups",
      "Conversational-group detection on F-formation data sets, cross-validated across sets.\n"
      "The data sets are the first folders below DIR (coffeebreak, gdet, synth in\n"
      "$HSM_DATA/groups). Leave-one-set-out: for each set, the detector and its parameters are\n"
      "chosen on the other sets and scored on it with the F-formation metric (a detected group\n"
      "matches a ground-truth one when |G n GT| / max(|G|, |GT|) >= T, T = 2/3 and T = 1;\n"
      "precision, recall, F1 over the annotated frames). Methods, each on its own grid: the\n"
      "thesis' proximity index thresholded (eq. 2.3) with connected components, GCFF's o-space\n"
      "energy (Setti et al. 2015), hsm's o-space voting with a crowding prior and a facing limit\n"
      "(the default detector), and the best over all grids. Writes groups-eval.md and\n"
      "groups-eval.json (deterministic, whatever --threads).\n\n"
      "Example:\n"
      "  hsm eval groups $HSM_DATA/groups --out out/groups-eval --threads 2");
  AddCommonFlags(c, &f->common, "out/eval-groups", kThreadsFlag);
  c->add_option("dir", f->dir, "root folder of the group data sets")
      ->required()
      ->check(CLI::ExistingDirectory);
  c->add_option("--unit-m", f->unit_m, "metres per position unit of the data sets")
      ->capture_default_str();
  c->callback([f] { RunEvalGroups(*f); });
}

}  // namespace hsm::app
