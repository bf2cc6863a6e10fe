// Small scenes built in code for the roadmap tests (an open room, two rooms joined by a door), and
// helpers to load the real B1 scene and to check paths.
#pragma once

#include <gtest/gtest.h>

#include <memory>
#include <span>
#include <string>

#include "asymov/geometry/collision_world.h"
#include "asymov/geometry/scene.h"
#include "asymov/roadmap/roadmap.h"

namespace asymov::roadmap::testing {

geometry::Shape box(double sx, double sy, double sz, double x, double y, double z, std::string part = "body");

// 10 x 10 room (bounds only, no walls); robot "r" (0.8 x 0.5 body + 0.6 x 0.3 forks at the front),
// object "o" (0.6 x 0.6 x 0.5 pallet) and grasp r/o with fork overlap; a pillar obstacle "pillar"
// 1 x 1 at (8, 8).
geometry::Scene openRoom(geometry::Steering steering = geometry::Steering::kHolonomic);
// 12 x 6: a wall along x = 6 (0.2 thick) with a door opening y in [2.4, 3.6]; same robot/object.
geometry::Scene twoRooms(geometry::Steering steering = geometry::Steering::kHolonomic);

std::shared_ptr<const geometry::CollisionWorld> makeWorld(const geometry::Scene& scene);

RoadmapSettings settingsFor(const geometry::Scene& scene, const std::string& robot, std::uint64_t seed = 1);

// Every waypoint of `path` is statically valid and free of every body in `others`; consecutive
// waypoints are <= resolution (+ epsilon) apart.
::testing::AssertionResult pathValid(const Roadmap& roadmap, const Path& path,
                                     std::span<const geometry::PlacedBody> others = {},
                                     bool allow_overlap = false);

}  // namespace asymov::roadmap::testing
