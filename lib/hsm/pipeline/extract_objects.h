#pragma once
// hsm extract objects: the planes of organised point clouds (PCD files) and the large structures
// they are (thesis §2.3.2: floor, walls, table and desk surfaces; perception/planes.h), and the
// object proposals standing on the table plane (perception/object_proposals.h), classified by an
// object model (learn/object_classifier.h) when one is given, with a picture per cloud; scored
// against labelled clouds (mOSD's labels) when asked.
#include <string>
#include <vector>

#include "hsm/pipeline/common.h"

namespace hsm::pipeline {

struct ExtractObjectsOptions {
  RunOptions run;  // the common flags the command takes
  // <inputs>: PCD files, TUM RGB-D sequence folders, or folders searched for both
  std::vector<std::string> inputs;
  double focal_px = 525.0;  // --focal-px: the camera's focal length, pixels (areas)
  // --labels: how a labelled cloud's `label` field names the table and the objects, to score
  // the table plane (point IoU) and the proposals (precision / recall at IoU >= 0.5): "mosd"
  // (0 invalid, 1-9 the table, 10 k + j part j of object k), or "" (no scoring)
  std::string labels;
  // --model: an object model of hsm train objects (hsm.object-model): every proposal's crop is
  // classified, its class and confidence written; "" = proposals stay unclassified
  std::string model;
  // --camera-pose: "x,y,z,yaw,pitch[,roll]" (metres, degrees; geometry::CameraInMap) of the
  // camera in the map: objects.jsonl gains map-frame centroids, extents and headings
  std::string camera_pose;
  // --intrinsics: "fx,fy,cx,cy,width,height" to re-grid unorganised clouds (without it, a
  // cloud's own pixel lattice when its points have one)
  std::string intrinsics;
  int frame_stride = 30;  // --frame-stride: every n-th frame of a TUM RGB-D sequence
};

// Runs `hsm extract objects` (docs/commands/objects.md): reads, computes and writes into
// o.run.out; hsm::Error subclasses on bad input (their exit codes in apps/hsm/main.cc).
void RunExtractObjects(const ExtractObjectsOptions& o);

}  // namespace hsm::pipeline
