// WorldModel: the geometric services the hybrid search needs — the scene, its collision world, the
// symbolic/geometric binding, and the roadmaps (one per body and roadmap type: TI for robots alone,
// TA for composed robots), created and grown on demand through a RoadmapBackend: embedded (grown in
// this process) or distributed (grown by the roadmap workers over DDS, services/roadmap_rpc). The
// search queries the local copy in both modes; growth is deterministic for (scene, body, settings,
// seed, sequence of operations), so both modes give the same roadmaps and the same plan.
#pragma once

#include <map>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "asymov/geometry/collision_world.h"
#include "asymov/geometry/scene.h"
#include "asymov/hybrid/domain_binding.h"
#include "asymov/hybrid/geometric_state.h"
#include "asymov/roadmap/roadmap.h"
#include "asymov/roadmap/roadmap_backend.h"
#include "asymov/symbolic/task.h"

namespace asymov::hybrid {

struct WorldSettings {
  std::uint64_t seed = 1;
  int initial_nodes = 150;  // nodes grown when a roadmap is created
  double connection_radius = 3.0;
  int region_samples = 12;     // samples drawn into a goal/specific region when it lacks nodes
  bool share_roadmaps = true;  // composed robots of identical geometry share one TA roadmap
};

using roadmap::EmbeddedRoadmapBackend;
using roadmap::RoadmapBackend;
using roadmap::RoadmapSpec;

class WorldModel {
 public:
  // backend == nullptr: an EmbeddedRoadmapBackend.
  WorldModel(geometry::Scene scene, std::shared_ptr<const geometry::CollisionWorld> world,
             std::shared_ptr<const symbolic::GroundTask> task, std::shared_ptr<const DomainBinding> binding,
             WorldSettings settings, std::shared_ptr<RoadmapBackend> backend = nullptr);

  const geometry::Scene& scene() const { return scene_; }
  const geometry::CollisionWorld& world() const { return *world_; }
  std::shared_ptr<const geometry::CollisionWorld> worldPtr() const { return world_; }
  const symbolic::GroundTask& task() const { return *task_; }
  const DomainBinding& binding() const { return *binding_; }
  const WorldSettings& settings() const { return settings_; }

  // The roadmap of a robot or composed robot (created and grown to initial_nodes on first use).
  roadmap::Roadmap& roadmapOf(const std::string& body, const Deadline& deadline);
  bool hasRoadmap(const std::string& body) const { return roadmaps_.count(roadmapKey(body)) != 0; }
  // The roadmap a body's motions are planned on: its own, or for a composed robot the one it shares
  // with the robot's other composites of identical geometry (same robot, grasp and object shapes;
  // named after the first of them).
  std::string roadmapKey(const std::string& body) const;
  // Learning action: grows the body's roadmap by n nodes; returns nodes added.
  int grow(const std::string& body, int n, const Deadline& deadline);
  std::size_t totalNodes() const;
  std::size_t roadmapCount() const { return roadmaps_.size(); }
  // What the roadmap of a robot or composed robot is (settings derived from the world seed and the
  // body name); nullopt for other names.
  std::optional<RoadmapSpec> roadmapSpec(const std::string& body) const;
  // Asks the backend to start growing the initial roadmaps of every robot and composed robot.
  void prefetchRoadmaps();
  RoadmapBackend& backend() { return *backend_; }
  // Version counter: incremented on every growth (the dynamic heuristic and nogoods depend on it).
  int roadmapVersion() const { return version_; }

  // Bodies other than `except` at their configurations in `gs`, plus the conditional obstacles
  // present in the symbolic state `sym` (a closed door).
  std::vector<geometry::PlacedBody> others(const GeometricState& gs, const std::string& except,
                                           const symbolic::State& sym) const;
  // Conditional obstacles present in `sym`.
  std::vector<geometry::BodyId> presentObstacles(const symbolic::State& sym) const;
  // Initial geometric state from the initial `on` facts.
  StatusOr<GeometricState> initialGeometricState() const;
  // Initial configuration of a symbolic body (robots and objects only).
  std::optional<geometry::Pose2> initialPose(const std::string& body) const;

  // Axis-aligned bounds of the object's xy footprint (all shapes) at pose (box corners; round
  // shapes by their radius).
  geometry::Region footprintBounds(const std::string& object, const geometry::Pose2& pose) const;
  // Object's xy footprint (of all shapes) inside region?
  bool footprintInside(const std::string& object, const geometry::Pose2& pose,
                       const geometry::Region& r) const;
  // Object at pose is a valid placement: static validity, and its placement regions.
  bool validPlacement(const std::string& object, const geometry::Pose2& pose) const;

  std::mt19937_64& rng() { return rng_; }

 private:
  geometry::Scene scene_;
  std::shared_ptr<const geometry::CollisionWorld> world_;
  std::shared_ptr<const symbolic::GroundTask> task_;
  std::shared_ptr<const DomainBinding> binding_;
  WorldSettings settings_;
  std::shared_ptr<RoadmapBackend> backend_;
  std::map<std::string, std::unique_ptr<roadmap::Roadmap>> roadmaps_;  // by roadmapKey
  std::map<std::string, std::string> roadmap_keys_;                    // composed body -> key
  struct Conditional {
    geometry::BodyId body;
    std::optional<symbolic::FactId> fact;  // absent while true; nullopt: fact never true -> always there
  };
  std::vector<Conditional> conditionals_;
  int version_ = 0;
  std::mt19937_64 rng_;
};

}  // namespace asymov::hybrid
