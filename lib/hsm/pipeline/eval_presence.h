#pragma once
// hsm eval presence: P(the person is at a place | t) a week ahead on an activity timeline's
// locations, hsm's presence map beside per-slot frequencies and FreMEn (eval/presence_eval.h).
#include <string>

#include "hsm/pipeline/common.h"

namespace hsm::pipeline {

struct EvalPresenceOptions {
  RunOptions run;           // the common flags the command takes
  std::string dir;          // <dir>: timeline folder (activity.min, location.min, *.names)
  int first_test_week = 2;  // --first-test-week
  int fremen_order = 2;     // --fremen-order
};

// Runs `hsm eval presence` (docs/commands/timeline.md): writes presence.json, presence.md and a
// reliability diagram per model into o.run.out; hsm::Error subclasses on bad input.
void RunEvalPresence(const EvalPresenceOptions& o);

}  // namespace hsm::pipeline
