// RoadmapWorkerApp: the roadmap worker process's core — one scene (CollisionWorld) and the roadmaps
// of the robots (TI) and robot+object compositions (TA) learned on it, served over DDS by an
// RpcServer (role "roadmap") with the methods of idl/roadmap.idl: load_scene, extend, grow, path,
// validate_path, status, grasp_set, placement_set. The handlers are plain functions too (payload in, payload
// or status out). "grow" serves the coordinator's distributed roadmaps: every roadmap state it produced is
// kept by history hash (in memory, and with a roadmap directory also on disk, in the persistence format), so
// a restarted coordinator (or this worker restarted with the same --roadmap-dir) gets them back
// without regrowing.
#pragma once

#include <asymov/idl/common.h>
#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <shared_mutex>
#include <string>
#include <tuple>
#include <vector>

#include "asymov/core/deadline.h"
#include "asymov/core/status.h"
#include "asymov/geometry/collision_world.h"
#include "asymov/geometry/scene.h"
#include "asymov/roadmap/roadmap.h"
#include "asymov/transport/cdr_codec.h"
#include "asymov/transport/participant.h"
#include "asymov/transport/rpc_server.h"
#include "asymov/transport/rpc_types.h"

namespace asymov::roadmap_worker {

// CDR encoding of the roadmap.idl payload types (shared with every DDS service).
using transport::decodeMessage;
using transport::encodeMessage;

struct RoadmapWorkerOptions {
  std::string worker_id = "roadmap-worker";
  std::size_t threads = 2;
  std::string roadmap_dir;               // non-empty: persist every grown state there (<hash>.asyrm)
  std::size_t max_stored_states = 4096;  // in-memory states kept for reuse (oldest dropped first)
  int grow_delay_ms = 0;  // fault tests and benchmarks: each grow first waits this long (a slow host)
};

class RoadmapWorkerApp {
 public:
  // Without DDS (handlers called directly); participant == nullptr.
  RoadmapWorkerApp() = default;
  explicit RoadmapWorkerApp(RoadmapWorkerOptions options) : options_(std::move(options)) {}
  // Creates the RpcServer on `participant` and registers the handlers.
  static StatusOr<std::unique_ptr<RoadmapWorkerApp>> create(
      std::shared_ptr<transport::Participant> participant, RoadmapWorkerOptions options);
  RoadmapWorkerApp(const RoadmapWorkerApp&) = delete;
  RoadmapWorkerApp& operator=(const RoadmapWorkerApp&) = delete;
  ~RoadmapWorkerApp();

  StatusOr<transport::Bytes> handleLoadScene(const transport::RequestContext& context,
                                             const transport::Bytes& payload);
  StatusOr<transport::Bytes> handleExtend(const transport::RequestContext& context,
                                          const transport::Bytes& payload);
  StatusOr<transport::Bytes> handleGrow(const transport::RequestContext& context,
                                        const transport::Bytes& payload);
  StatusOr<transport::Bytes> handlePath(const transport::RequestContext& context,
                                        const transport::Bytes& payload);
  StatusOr<transport::Bytes> handleValidatePath(const transport::RequestContext& context,
                                                const transport::Bytes& payload);
  StatusOr<transport::Bytes> handleGraspSet(const transport::RequestContext& context,
                                            const transport::Bytes& payload);
  StatusOr<transport::Bytes> handlePlacementSet(const transport::RequestContext& context,
                                                const transport::Bytes& payload);
  StatusOr<transport::Bytes> handleStatus(const transport::RequestContext& context,
                                          const transport::Bytes& payload);

  std::size_t roadmapCount() const;

 private:
  // One learned roadmap; its mutex serialises extend/addNode against queries.
  struct Entry {
    std::unique_ptr<roadmap::Roadmap> roadmap;
    std::mutex mutex;
  };
  // The scene and its roadmaps; replaced as a whole by load_scene.
  struct World {
    std::string file_name;
    std::string yaml_text;
    std::vector<common::SceneFile> files;  // what the scene reads, as sent
    std::filesystem::path files_dir;       // where they were written (removed with the world)
    ~World() {
      std::error_code ignored;
      if (!files_dir.empty()) std::filesystem::remove_all(files_dir, ignored);
    }
    geometry::Scene scene;
    std::shared_ptr<const geometry::CollisionWorld> collision;
    std::mutex roadmaps_mutex;
    std::map<geometry::BodyId, std::shared_ptr<Entry>> roadmaps;
    // "grow" roadmaps at their latest state, by history hash (taken out while being grown).
    std::map<std::uint64_t, std::unique_ptr<roadmap::Roadmap>> live;
  };
  // A roadmap state served by "grow".
  struct StoredState {
    transport::Bytes snapshot;
    std::uint32_t nodes_added = 0, num_nodes = 0, num_edges = 0;
  };
  void storeState(std::uint64_t hash, StoredState state);
  std::optional<StoredState> storedState(std::uint64_t hash);
  std::string statePath(std::uint64_t hash) const;

  std::shared_ptr<World> currentWorld() const;
  // The roadmap of robot[+object] (created with `seed` when `create`); NOT_FOUND / INVALID_ARGUMENT
  // for unknown names, FAILED_PRECONDITION when there is no scene or (create == false) no roadmap.
  StatusOr<std::shared_ptr<Entry>> roadmapFor(World& world, const std::string& robot,
                                              const std::string& object, bool reversed, std::uint64_t seed,
                                              bool create);

  RoadmapWorkerOptions options_;
  std::mutex states_mutex_;
  std::map<std::uint64_t, StoredState> states_;
  std::vector<std::uint64_t> state_order_;  // insertion order, for eviction
  std::atomic<std::uint64_t> grow_requests_{0}, grow_reused_{0}, grow_loaded_{0}, validations_{0};
  mutable std::mutex world_mutex_;
  std::shared_ptr<World> world_;
  std::atomic<std::uint64_t> scene_loads_{0};  // names the folders of scene files
  std::unique_ptr<transport::RpcServer> server_;
};

// The body of `world` named `name` (as CollisionWorld::bodyName gives it); kNoBody if none.
geometry::BodyId findBody(const geometry::CollisionWorld& world, const std::string& name);
// The roadmap settings the worker uses for a robot of the scene (steering and turning radius from
// the robot model, everything else the library's defaults).
roadmap::RoadmapSettings settingsFor(const geometry::RobotModel& robot, std::uint64_t seed);
// Is the object's xy footprint (every shape's corners; circles by their bounding square) inside r?
bool footprintInside(const geometry::ObjectModel& object, const geometry::Pose2& pose,
                     const geometry::Region& r);
// Validity of `body` along the waypoints and the straight interpolation between consecutive ones
// (every <= 2 cm and <= 1 degree): -1 when valid, else the index of the first invalid waypoint (or
// of the end of the first invalid segment).
// kDeadlineReached when `deadline` passed first (a path across a large scene is ~1e8 checks).
inline constexpr int kDeadlineReached = -2;
int firstInvalidWaypoint(const geometry::CollisionWorld& world, geometry::BodyId body,
                         const std::vector<geometry::Pose2>& waypoints,
                         const std::vector<geometry::PlacedBody>& others, bool allow_grasp_overlap,
                         const Deadline& deadline = Deadline::never());

}  // namespace asymov::roadmap_worker
