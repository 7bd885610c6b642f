#include "hsm/pipeline/eval_presence.h"

#include <cmath>
#include <cstdio>

#include "hsm/core/error.h"
#include "hsm/core/file.h"
#include "hsm/core/log.h"
#include "hsm/eval/presence_eval.h"
#include "hsm/io/timeline.h"
#include "hsm/viz/render.h"

namespace hsm::pipeline {

void RunEvalPresence(const EvalPresenceOptions& f) {
  SetQuiet(f.run.quiet);
  Config cfg = LoadConfig(f.run);
  const io::Timeline tl = io::LoadTimeline(f.dir);
  const LabelSet places(tl.location_names);
  eval::PresenceEvalOptions o;
  o.presence = mapping::ReadMappingOptions(cfg.Child("mapping"), ConfigDir(f.run), &places);
  cfg.Finish();
  o.first_test_week = f.first_test_week;
  o.fremen_order = f.fremen_order;
  CheckAsUsage([&] { o.Check(tl); }, /*as_flag=*/true);
  const eval::PresenceEvalResult r = eval::RunPresenceEval(tl, o);

  MakeDirs(f.run.out);
  Json report = JsonHeader("presence-eval", 1);
  report["dataset"] = f.dir;
  report["places"] = tl.location_names;
  report["fremen_order"] = o.fremen_order;
  report.update(r.ToJson());
  WriteJsonFile(JoinPath(f.run.out, "presence.json"), report);
  std::string md = "# Presence a week ahead: " + f.dir + "\n\n";
  md += internal::Concat(
      "Every (minute, place) of the ", r.test_weeks, " test weeks (from week ", r.first_test_week,
      "; the models learn from every week before the one they predict) is one outcome: is the "
      "person there. Log-loss with p clipped to [0.001, 0.999].\n\n");
  md += "| model | outcomes | Brier | log-loss | ECE |\n| --- | ---: | ---: | ---: | ---: |\n";
  for (const auto& m : r.models) {
    char row[256];
    std::snprintf(row, sizeof row, "| %s | %lld | %.4f | %.4f | %.4f |\n", m.model.c_str(),
                  m.samples, m.brier, m.log_loss, m.reliability.ece);
    md += row;
    const std::string title = m.model == "fremen"
                                  ? internal::Concat("FreMEn order ", o.fremen_order, ": presence")
                                  : m.model + ": presence";
    viz::RenderReliabilityDiagram(m.reliability, title,
                                  JoinPath(f.run.out, "reliability-presence-" + m.model + ".png"),
                                  /*binary=*/true);
  }
  AtomicWriteFile(JoinPath(f.run.out, "presence.md"), md);
  WriteProvenance(f.run.out, {{"mapping", o.presence.ToJson()},
                              {"dataset", f.dir},
                              {"first_test_week", o.first_test_week},
                              {"fremen_order", o.fremen_order}});
  for (const auto& m : r.models)
    LogInfo(internal::Concat(m.model, ": Brier ", m.brier, ", log-loss ", m.log_loss, ", ECE ",
                             m.reliability.ece));
  LogInfo("report: " + JoinPath(f.run.out, "presence.md") + ", .json and reliability diagrams");
}

}  // namespace hsm::pipeline
