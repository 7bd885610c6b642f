#pragma once
// The picture of a cloud's planes (perception/planes.h) and object proposals
// (perception/object_proposals.h): the cloud's colour image (grey where it has none) dimmed,
// every plane's points in its kind's colour (floor ochre, wall blue, table green, other planes in
// purples), each plane named at its centre with its height; each proposal's points in its own
// colour (red, orange, cyan, pink, yellow in turn), boxed and numbered as in objects.jsonl, with
// its class when `classes` names one (one entry per proposal, "" for none); and a title.
#include <string>
#include <vector>

#include "hsm/io/pcd.h"
#include "hsm/perception/object_proposals.h"
#include "hsm/perception/planes.h"

namespace hsm::viz {

// Written atomically as PNG; DataError when the cloud is not organised.
void RenderPlanes(const io::PointCloud& cloud, const perception::PlaneSegmentation& planes,
                  const std::vector<perception::ObjectProposal>& objects, const std::string& title,
                  const std::string& path, const std::vector<std::string>& classes = {});

}  // namespace hsm::viz
