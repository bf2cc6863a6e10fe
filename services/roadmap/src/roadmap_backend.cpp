// EmbeddedRoadmapBackend: roadmaps grown in this process.
#include "asymov/roadmap/roadmap_backend.h"

namespace asymov::roadmap {

std::unique_ptr<Roadmap> EmbeddedRoadmapBackend::create(const RoadmapSpec& spec, int n_nodes,
                                                        const Deadline& deadline) {
  auto map = std::make_unique<Roadmap>(spec.world, spec.body, spec.type, spec.settings);
  map->extend(n_nodes, deadline);
  return map;
}

int EmbeddedRoadmapBackend::extend(const RoadmapSpec& /*spec*/, std::unique_ptr<Roadmap>& map, int n_nodes,
                                   const Deadline& deadline) {
  return map->extend(n_nodes, deadline);
}

}  // namespace asymov::roadmap
