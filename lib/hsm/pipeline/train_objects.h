#pragma once
// hsm train objects: object category recognition (thesis §2.3.1, §4.1.1.1, Table 4-1) from
// labelled object views: every descriptor and combination of Table 4-1 against VFH, accuracy
// over trials that hold out whole instances or scenes, and a final model.
#include <string>

#include "hsm/pipeline/common.h"

namespace hsm::pipeline {

struct TrainObjectsOptions {
  RunOptions run;
  std::string washington;    // --washington: a Washington RGB-D Object Dataset folder
  std::string mosd;          // --mosd: a folder of mOSD learn scenes (box vs cylinder)
  std::string meshes;        // --meshes: a folder of meshes (*.obj, *.dae) to render views of
  int trials = 10;           // --trials
  int hold_out = 1;          // --hold-out: groups (instances / scenes) per category and trial
  std::string model_blocks;  // --descriptor: the final model's blocks, e.g. hssd,intensity,depth
  bool no_protocol = false;  // --no-protocol: the final model only
  std::string title;         // --title
};

// Runs `hsm train objects` (docs/commands/objects.md): reads, evaluates, writes into o.run.out.
void RunTrainObjects(const TrainObjectsOptions& o);

}  // namespace hsm::pipeline
