// Building an OctoMap of a scene's obstacles from points sampled on their surfaces (benchmark B7:
// "the environment as an OctoMap, 5 cm voxels, made from sampled surface points").
#pragma once

#include <octomap/OcTree.h>

#include <memory>
#include <string>

#include "asymov/core/status.h"
#include "asymov/geometry/scene.h"

namespace asymov::geometry {

struct OctoMapOptions {
  double resolution = 0.05;          // voxel size (m)
  bool include_conditional = false;  // also obstacles with absent_when
};

// Samples the surfaces of every box, cylinder and sphere obstacle at spacing resolution/2 and marks
// the voxels holding the points occupied. Mesh and OctoMap obstacles are refused (INVALID_ARGUMENT).
StatusOr<std::shared_ptr<octomap::OcTree>> buildOctoMap(const Scene& scene,
                                                        const OctoMapOptions& options = {});

// Writes the tree as a binary .bt file (or a full .ot file if `path` ends in .ot).
Status writeOctoMap(const octomap::OcTree& tree, const std::string& path);

}  // namespace asymov::geometry
