#pragma once
// hsm render: RGB-D sequences (TUM layout) rendered from real skeleton motion: depth,
// intensity, person masks and the ground-truth skeleton, from viewpoints on a circle around the
// person, in a simple office scene.
#include <string>
#include <vector>

#include "hsm/pipeline/common.h"

namespace hsm::pipeline {

struct RenderCommandOptions {
  RunOptions run;         // the common flags the command takes
  std::string skeletons;  // --skeletons: skeleton data set folder or file
  std::string format;     // --format: cad60 | kard | florence | utkinect | hsm
  std::string labels;     // --labels: labels CSV (file,person,activity), e.g. for CAD-60
  // --sequence: sequence ids, comma-separated (default: the first --max-sequences)
  std::string sequence;
  // --mapping: render only the sequences whose activity this hsm.label-mapping sends to a context
  // (e.g. datasets/kard/office-contexts.yaml)
  std::string mapping;
  int max_sequences = 1;       // --max-sequences: sequences rendered without --sequence (0: all)
  int views = 8;               // --views: viewpoints evenly spaced on the circle
  double view_offset_deg = 0;  // --view-offset: angle of the first viewpoint, degrees
  double radius_m = 1.5;       // --radius: circle radius, metres
  int people = 1;              // --people: 1, or 2 (the next sequence, 2.3 m away)
  int stride = 1;              // --stride: render every n-th frame
  int max_frames = 0;          // --max-frames: frames per view (0: all)
};

// Runs `hsm render` (docs/commands/rgbd.md): reads, computes and writes into o.run.out;
// hsm::Error subclasses on bad input (their exit codes in apps/hsm/main.cc).
void RunRender(const RenderCommandOptions& o);

}  // namespace hsm::pipeline
