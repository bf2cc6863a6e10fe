// Wire helpers of the roadmap service (idl/roadmap.idl), shared by asymov-roadmap-worker and its
// clients: poses and roadmap settings to and from their wire forms, a roadmap as bytes (the
// persistence format of Roadmap::save, so a snapshot is exactly what a restart would load), and the
// history hash that names a roadmap state (persistence key + every operation applied to it).
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <string>

#include "asymov/core/status.h"
#include "asymov/geometry/collision_world.h"
#include "asymov/geometry/pose2.h"
#include "asymov/idl/roadmap.h"
#include "asymov/roadmap/roadmap.h"
#include "asymov/transport/cdr_codec.h"
#include "asymov/transport/rpc_types.h"

namespace asymov::roadmap_rpc {

using transport::Bytes;
using transport::decodeMessage;
using transport::encodeMessage;

// Method names of the roadmap worker.
inline constexpr const char* kLoadSceneMethod = "load_scene";
inline constexpr const char* kExtendMethod = "extend";
inline constexpr const char* kGrowMethod = "grow";
inline constexpr const char* kPathMethod = "path";
inline constexpr const char* kValidatePathMethod = "validate_path";
inline constexpr const char* kStatusMethod = "status";
inline constexpr const char* kGraspSetMethod = "grasp_set";
inline constexpr const char* kPlacementSetMethod = "placement_set";
// Presence role of roadmap workers.
inline constexpr const char* kRoadmapRole = "roadmap";

geometry::Pose2 poseFromWire(const Pose& pose);
Pose poseToWire(const geometry::Pose2& pose);
roadmap::RoadmapSettings settingsFromWire(const RoadmapSettings& wire);
RoadmapSettings settingsToWire(const roadmap::RoadmapSettings& settings);
// INVALID_ARGUMENT naming the field when settings would make a Roadmap throw or never terminate.
Status checkSettings(const roadmap::RoadmapSettings& settings);

// The roadmap in the persistence format (Roadmap::save).
StatusOr<Bytes> snapshotBytes(const roadmap::Roadmap& map);
// The roadmap of a snapshot (Roadmap::load: stale -> FAILED_PRECONDITION, corrupt -> DATA_LOSS).
StatusOr<std::unique_ptr<roadmap::Roadmap>> roadmapFromSnapshot(
    const Bytes& snapshot, std::shared_ptr<const geometry::CollisionWorld> world, geometry::BodyId body,
    roadmap::RoadmapType type, const roadmap::RoadmapSettings& settings);

// The state reached from `base` (a history hash, or the persistence key of a new roadmap) by adding
// `inserted` (addNode, in order) then extending by n_nodes.
std::uint64_t nextHistoryHash(std::uint64_t base, std::span<const geometry::Pose2> inserted,
                              std::uint32_t n_nodes);

}  // namespace asymov::roadmap_rpc
