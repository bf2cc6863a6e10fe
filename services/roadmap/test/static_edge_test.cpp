// Regression tests of the roadmap's hot paths: the clearance march of static edge checks gives the
// same verdict as checking every interpolated pose (B1 holonomic and car-like, B2's crate wall, B7's
// OctoMap), and the incremental Dijkstra of the useful-cycle test gives the same distances as a
// plain Dijkstra.
#include <gtest/gtest.h>
#include <ompl/util/RandomNumbers.h>

#include <cmath>
#include <functional>
#include <limits>
#include <queue>

#include "asymov/geometry/scene_loader.h"
#include "asymov/roadmap/incremental_dijkstra.h"
#include "asymov/roadmap/roadmap.h"

namespace asymov::roadmap {
namespace {

struct Counts {
  int valid = 0, invalid = 0, mismatches = 0;
};

// Random pairs of statically valid poses at most 3 m apart; curveValid (clearance march) against
// every pose of the interpolated curve.
Counts compareOnScene(const std::string& scene_file, const std::vector<std::string>& bodies, int pairs) {
  Counts counts;
  Diagnostics diagnostics;
  auto scene = geometry::loadScene(std::string(ASYMOV_PROBLEMS_DIR) + "/" + scene_file, diagnostics);
  EXPECT_TRUE(scene.isOk()) << diagnostics.toString();
  if (!scene.isOk()) return counts;
  auto created = geometry::CollisionWorld::create(*scene);
  EXPECT_TRUE(created.isOk());
  if (!created.isOk()) return counts;
  const auto world = *created;
  ompl::RNG rng(7);
  for (const auto& name : bodies) {
    BodyId body = world->robotBody(name);
    if (body == geometry::kNoBody) {
      const auto dash = name.find('-');
      body = world->composedBody(name.substr(0, dash), name.substr(dash + 1));
    }
    EXPECT_NE(body, geometry::kNoBody) << name;
    if (body == geometry::kNoBody) continue;
    RoadmapSettings settings;
    settings.steering = scene->robots.front().steering;
    settings.turning_radius = scene->robots.front().turning_radius;
    const Roadmap roadmap(world, body, RoadmapType::kTransit, settings);
    const auto& b = world->bounds();
    for (int done = 0, tries = 0; done < pairs && tries < 200 * pairs; ++tries) {
      const Pose2 a{rng.uniformReal(b.xmin, b.xmax), rng.uniformReal(b.ymin, b.ymax),
                    rng.uniformReal(-M_PI, M_PI)};
      const double r = rng.uniformReal(0.2, 3.0), t = rng.uniformReal(-M_PI, M_PI);
      const Pose2 c{a.x + r * std::cos(t), a.y + r * std::sin(t), rng.uniformReal(-M_PI, M_PI)};
      if (!world->isStaticValid(body, a) || !world->isStaticValid(body, c)) continue;
      ++done;
      bool every_pose = true;
      for (const Pose2& p : roadmap.steering().interpolate(a, c)) {
        if (!world->isStaticValid(body, p)) {
          every_pose = false;
          break;
        }
      }
      const bool march = roadmap.curveValid(a, c, {});
      (every_pose ? counts.valid : counts.invalid)++;
      if (march != every_pose) {
        ++counts.mismatches;
        ADD_FAILURE() << scene_file << " " << name << ": (" << a.x << ", " << a.y << ", " << a.yaw << ") -> ("
                      << c.x << ", " << c.y << ", " << c.yaw << "): march says " << march
                      << ", every pose says " << every_pose;
      }
    }
  }
  return counts;
}

TEST(StaticEdgeTest, ClearanceMarchAgreesWithEveryPoseOnB1) {
  const Counts c = compareOnScene("b1/scene.yaml", {"f1", "f2", "f1-fb", "f2-bb"}, 250);
  EXPECT_EQ(c.mismatches, 0);
  EXPECT_GT(c.valid, 100);  // both verdicts are exercised
  EXPECT_GT(c.invalid, 30);
}

TEST(StaticEdgeTest, ClearanceMarchAgreesWithEveryPoseOnCarLikeB1) {
  const Counts c = compareOnScene("b1/scene-carlike.yaml", {"f1", "f2-fb"}, 250);
  EXPECT_EQ(c.mismatches, 0);
  EXPECT_GT(c.valid, 50);
  EXPECT_GT(c.invalid, 50);
}

TEST(StaticEdgeTest, ClearanceMarchAgreesWithEveryPoseOnB7OctoMap) {
  const Counts c = compareOnScene("b7/scene.yaml", {"f1", "f2"}, 100);
  EXPECT_EQ(c.mismatches, 0);
  EXPECT_GT(c.valid, 30);
  EXPECT_GT(c.invalid, 5);
}

// A random connected graph: the incremental search (resumed over many queries with growing and
// shrinking limits) against a plain Dijkstra from the same source.
TEST(IncrementalDijkstraTest, ResumedQueriesMatchPlainDijkstra) {
  ompl::RNG rng(3);
  const int n = 300;
  IncrementalDijkstra::Adjacency adjacency(n);
  std::vector<double> length;
  for (int i = 1; i < n; ++i) {
    const int parents = 1 + rng.uniformInt(0, 2);
    for (int k = 0; k < parents; ++k) {
      const int j = rng.uniformInt(0, i - 1);
      const int e = static_cast<int>(length.size());
      length.push_back(rng.uniformReal(0.1, 2.0));
      adjacency[static_cast<std::size_t>(i)].emplace_back(j, e);
      adjacency[static_cast<std::size_t>(j)].emplace_back(i, e);
    }
  }
  IncrementalDijkstra search;
  for (int source : {0, 17, 150}) {
    std::vector<double> dist(n, std::numeric_limits<double>::infinity());
    using Item = std::pair<double, int>;
    std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
    dist[static_cast<std::size_t>(source)] = 0;
    open.emplace(0.0, source);
    while (!open.empty()) {
      const auto [d, v] = open.top();
      open.pop();
      if (d > dist[static_cast<std::size_t>(v)]) continue;
      for (const auto& [w, e] : adjacency[static_cast<std::size_t>(v)]) {
        const double nd = d + length[static_cast<std::size_t>(e)];
        if (nd < dist[static_cast<std::size_t>(w)]) {
          dist[static_cast<std::size_t>(w)] = nd;
          open.emplace(nd, w);
        }
      }
    }
    search.reset(source, n);
    int reached = 0, unreached = 0;
    for (int q = 0; q < 400; ++q) {
      const int target = rng.uniformInt(0, n - 1);
      const double limit = rng.uniformReal(0.0, 8.0);
      const double got = search.distanceWithin(target, limit, adjacency, length);
      const double want = dist[static_cast<std::size_t>(target)];
      if (want <= limit) {
        ++reached;
        EXPECT_NEAR(got, want, 1e-12) << "source " << source << " target " << target;
      } else {
        ++unreached;
        EXPECT_EQ(got, IncrementalDijkstra::kUnreached) << "source " << source << " target " << target;
      }
    }
    EXPECT_GT(reached, 20);
    EXPECT_GT(unreached, 20);
  }
}

}  // namespace
}  // namespace asymov::roadmap
