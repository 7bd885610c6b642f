#include "hsm/pipeline/eval_groups.h"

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
  const std::vector<eval::GroupSet> sets = eval::LoadGroupSets(f.dir, read);
  eval::GroupCvOptions o;
  o.threads = f.run.threads;
  const eval::GroupCvResult r = eval::RunGroupCrossValidation(sets, o);
  MakeDirs(f.run.out);
  WriteJsonFile(JoinPath(f.run.out, "groups-eval.json"), eval::GroupCvToJson(r));
  AtomicWriteFile(JoinPath(f.run.out, "groups-eval.md"), eval::GroupCvMarkdown(r));
  WriteProvenance(f.run.out, {{"data", f.dir}, {"unit_m", f.unit_m}});
  for (const auto& m : r.methods)
    LogInfo(internal::Concat(m.method, ": held-out F1 ", m.pooled_held_out.loose.F1(), " (T=2/3), ",
                             m.pooled_held_out.strict.F1(), " (T=1), pooled over the sets"));
  LogInfo(internal::Concat(r.candidates, " parameter sets in ", r.seconds,
                           " s; report: ", JoinPath(f.run.out, "groups-eval.md")));
}

}  // namespace hsm::pipeline
