// RoadmapBackend: where roadmaps grow — in this process (EmbeddedRoadmapBackend) or on the roadmap
// workers over DDS (roadmap_rpc's DistributedRoadmapBackend). The hybrid search's WorldModel holds
// one; a worker links only this library, not the search.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "asymov/core/deadline.h"
#include "asymov/geometry/collision_world.h"
#include "asymov/roadmap/roadmap.h"

namespace asymov::roadmap {

// What a roadmap is: the body it belongs to and everything its growth depends on.
struct RoadmapSpec {
  std::string name;       // the symbolic body ("f1", "f1-bb")
  std::string body_name;  // CollisionWorld::bodyName ("f1", "f1-bb", "f1-bb~")
  geometry::BodyId body = geometry::kNoBody;
  RoadmapType type = RoadmapType::kTransit;
  RoadmapSettings settings;
  std::shared_ptr<const geometry::CollisionWorld> world;
};

// Both calls must give exactly the roadmap that local growth would give (the same nodes and edges in
// the same order); they never fail (a distributed backend falls back to local growth when no worker
// can serve, and reports it in its statistics).
class RoadmapBackend {
 public:
  virtual ~RoadmapBackend() = default;
  // The initial roadmaps of these bodies will be needed: a backend may start growing them now.
  virtual void prefetch(const std::vector<RoadmapSpec>& /*specs*/, int /*n_nodes*/) {}
  // A new roadmap grown by n_nodes.
  virtual std::unique_ptr<Roadmap> create(const RoadmapSpec& spec, int n_nodes, const Deadline& deadline) = 0;
  // Grows `map` (which may hold nodes the search added with addNode since the backend delivered it)
  // by n_nodes; may replace `map` by an equal roadmap. Returns the number of nodes added.
  virtual int extend(const RoadmapSpec& spec, std::unique_ptr<Roadmap>& map, int n_nodes,
                     const Deadline& deadline) = 0;
};

// Grows every roadmap in this process (the default).
class EmbeddedRoadmapBackend : public RoadmapBackend {
 public:
  std::unique_ptr<Roadmap> create(const RoadmapSpec& spec, int n_nodes, const Deadline& deadline) override;
  int extend(const RoadmapSpec& spec, std::unique_ptr<Roadmap>& map, int n_nodes,
             const Deadline& deadline) override;
};

}  // namespace asymov::roadmap
