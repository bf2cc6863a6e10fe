// B6 warehouse generator (docs/benchmarks.md "B6"): a grid of 8 x 8 m rooms joined by 2 m
// doors, K fork-lifts (F1/F2 alternating), M boxes on random free placements and a random goal region
// per box, reproducible for a seed. Also the B7 OctoMap maker (static primitives -> surface voxels).
#pragma once

#include <cstdint>
#include <string>

#include "asymov/core/status.h"

namespace asymov::coordinator {

struct WarehouseSpec {
  int rooms = 2;
  int robots = 1;
  int boxes = 2;
  std::uint64_t seed = 1;
};

struct WarehouseInstance {
  std::string scene_yaml;  // in the format of docs/scene-format.md
  std::string domain;      // PDDL domain (the basic-problem skeleton)
  std::string problem;     // PDDL problem: every box into its goal region
};

// INVALID_ARGUMENT when the sizes are out of range (rooms 1..64, robots 1..4 per room, boxes up to
// 4 per room) or no free placement is found.
StatusOr<WarehouseInstance> generateWarehouse(const WarehouseSpec& spec);

// Writes the instance's DIR/scene.yaml, DIR/domain.pddl, DIR/problem.pddl (DIR is created).
Status writeInstance(const WarehouseInstance& instance, const std::string& dir);
// generateWarehouse, then writeInstance.
Status writeWarehouse(const WarehouseSpec& spec, const std::string& dir);

// Samples the surfaces of every static (unconditional) box obstacle of SCENE at less than half a voxel
// spacing, marks the voxels occupied in an OcTree of `resolution` metres and writes it as binary
// OctoMap (.bt). Cylinders and spheres are sampled too; mesh/OctoMap shapes are refused.
// `voxels` receives the number of occupied leaves.
Status writeSceneOctomap(const std::string& scene_file, const std::string& out_bt, double resolution,
                         std::size_t* voxels = nullptr);

}  // namespace asymov::coordinator
