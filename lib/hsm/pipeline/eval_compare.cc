#include "hsm/pipeline/eval_compare.h"

#include <cstdio>

#include "hsm/core/error.h"
#include "hsm/core/file.h"
#include "hsm/core/log.h"
#include "hsm/eval/figures.h"

namespace hsm::pipeline {

int RunEvalCompare(const EvalCompareOptions& o) {
  const eval::FigureSet old_set = eval::ReadFigureSet(o.old_run);
  const eval::FigureSet new_set = eval::ReadFigureSet(o.new_run);
  const auto rows = eval::CompareFigureSets(old_set, new_set);
  if (o.json)
    // A path given on the command line need not be UTF-8: replaced, not an exception.
    std::fputs((eval::FigureComparisonToJson(old_set, new_set, rows)
                    .dump(1, ' ', false, Json::error_handler_t::replace) +
                "\n")
                   .c_str(),
               stdout);
  else
    std::fputs(eval::FigureComparisonToText(old_set, new_set, rows, o.all).c_str(), stdout);
  if (!o.bless.empty()) {
    AtomicWriteFile(o.bless, eval::BaselinesYaml(new_set, rows));
    LogInfo("baselines of " + new_set.path + " written to " + o.bless);
  }
  for (const auto& r : rows)
    if (r.change == eval::FigureChange::kRegressed || r.change == eval::FigureChange::kMissing)
      return kExitRegressed;
  return 0;
}

}  // namespace hsm::pipeline
