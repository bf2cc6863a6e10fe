// The exact clearance of z-extruded oriented boxes against FCL's distance of the same boxes, and the
// worlds' static clearance (which uses it for all-box scenes) against the minimum over obstacles.
#include "prism_distance.h"

#include <fcl/fcl.h>
#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace asymov::geometry::internal {
namespace {

fcl::Transform3d transformOf(const Prism& p) {
  fcl::Transform3d t = fcl::Transform3d::Identity();
  t.linear() << p.c, -p.s, 0, p.s, p.c, 0, 0, 0, 1;
  t.translation() << p.cx, p.cy, (p.zmin + p.zmax) / 2;
  return t;
}

double fclDistance(const Prism& a, const Prism& b) {
  fcl::Boxd ba(2 * a.hx, 2 * a.hy, a.zmax - a.zmin), bb(2 * b.hx, 2 * b.hy, b.zmax - b.zmin);
  fcl::DistanceRequestd request;
  // libccd: FCL's own GJK (GST_INDEP, which the world's FCL path uses for speed) overestimated one
  // of these pairs by 0.5 mm (0.42450 m against 0.42399 m from libccd and the exact distance).
  request.gjk_solver_type = fcl::GST_LIBCCD;
  request.distance_tolerance = 1e-9;
  fcl::DistanceResultd result;
  fcl::distance(&ba, transformOf(a), &bb, transformOf(b), request, result);
  return std::max(0.0, result.min_distance);
}

bool fclCollide(const Prism& a, const Prism& b) {
  fcl::Boxd ba(2 * a.hx, 2 * a.hy, a.zmax - a.zmin), bb(2 * b.hx, 2 * b.hy, b.zmax - b.zmin);
  fcl::CollisionRequestd request;
  fcl::CollisionResultd result;
  return fcl::collide(&ba, transformOf(a), &bb, transformOf(b), request, result) > 0;
}

TEST(PrismDistance, AxisAlignedCases) {
  const Prism a = placePrism(0, 0, 0, 0, 0, 1, 0, 1, 0.5, 1);  // x [-1, 1], y [-0.5, 0.5], z [0, 2]
  EXPECT_DOUBLE_EQ(prismDistance(a, placePrism(0, 0, 0, 3, 0, 1, 0, 1, 1, 1)), 1.0);      // side by side
  EXPECT_DOUBLE_EQ(prismDistance(a, placePrism(0, 0, 0, 2, 0, 1, 0, 1, 1, 1)), 0.0);      // touching
  EXPECT_DOUBLE_EQ(prismDistance(a, placePrism(0, 0, 0, 0, 0, 1, 0, 0.2, 0.2, 1)), 0.0);  // inside
  EXPECT_NEAR(prismDistance(a, placePrism(0, 0, 0, 4, 4.5, 1, 0, 1, 1, 1)), std::hypot(2.0, 3.0),
              1e-12);                                                                     // corners
  EXPECT_NEAR(prismDistance(a, placePrism(0, 0, 0, 0, 0, 4, 0, 1, 1, 0.5)), 1.5, 1e-12);  // above (z gap)
  EXPECT_NEAR(prismDistance(a, placePrism(0, 0, 0, 3, 0, 4, 0, 1, 1, 0.5)), std::hypot(1.0, 1.5), 1e-12);
  // Rotated by 45 degrees, a corner pointing at a's side.
  const double r = std::sqrt(0.5);
  EXPECT_NEAR(prismDistance(a, placePrism(0, 0, 0, 3, 0, 1, M_PI / 4, r, r, 1)), 1.0, 1e-12);
}

TEST(PrismDistance, AgreesWithFclOnRandomBoxPairs) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> pos(-3, 3), half(0.05, 1.5), yaw(-M_PI, M_PI), z(0, 2);
  int separated = 0;
  for (int i = 0; i < 2000; ++i) {
    const Prism a = placePrism(pos(rng), pos(rng), yaw(rng), pos(rng) / 3, pos(rng) / 3, z(rng), yaw(rng),
                               half(rng), half(rng), half(rng));
    const Prism b =
        placePrism(0, 0, 0, pos(rng), pos(rng), z(rng), yaw(rng), half(rng), half(rng), half(rng));
    const double exact = prismDistance(a, b), reference = fclDistance(a, b);
    EXPECT_NEAR(exact, reference, 1e-6) << i;
    EXPECT_EQ(prismsIntersect(a, b), fclCollide(a, b)) << i;
    EXPECT_EQ(prismsIntersect(a, b), exact == 0.0) << i;
    EXPECT_LE(prismBoundsDistance(a, b), exact + 1e-12) << i;
    separated += exact > 0;
  }
  EXPECT_GT(separated, 500);
}

}  // namespace
}  // namespace asymov::geometry::internal

#include "asymov/geometry/collision_world.h"
#include "asymov/geometry/scene_loader.h"

namespace asymov::geometry {
namespace {

// On the B1 and B2 scenes (boxes only: the exact clearance and collision test are used), a pose
// with clearance is free and a pose in collision has none.
TEST(PrismDistance, StaticClearanceAgreesWithTheCollisionTest) {
  for (const char* problem : {"b1", "b2"}) {
    Diagnostics d;
    auto scene = loadScene(std::string(ASYMOV_PROBLEMS_DIR) + "/" + problem + "/scene.yaml", d);
    ASSERT_TRUE(scene.isOk()) << d.toString();
    auto world = CollisionWorld::create(*scene);
    ASSERT_TRUE(world.isOk());
    const auto& w = **world;
    std::mt19937 rng(3);
    const auto& b = w.bounds();
    std::uniform_real_distribution<double> x(b.xmin, b.xmax), y(b.ymin, b.ymax), yaw(-M_PI, M_PI);
    std::vector<BodyId> bodies;
    for (const auto& r : scene->robots) bodies.push_back(w.robotBody(r.name));
    for (const auto& g : scene->grasps) bodies.push_back(w.composedBody(g.robot, g.object));
    int free = 0, blocked = 0;
    for (BodyId body : bodies) {
      for (int i = 0; i < 400; ++i) {
        const Pose2 p{x(rng), y(rng), yaw(rng)};
        if (!w.insideBounds(body, p)) continue;
        const double c = w.staticClearance(body, p);
        if (w.isStaticValid(body, p)) {
          ++free;
          EXPECT_GT(c, 0.0) << problem << " body " << body << " at " << p.x << ", " << p.y << ", " << p.yaw;
        } else {
          ++blocked;
          EXPECT_EQ(c, 0.0) << problem << " body " << body << " at " << p.x << ", " << p.y << ", " << p.yaw;
        }
      }
    }
    EXPECT_GT(free, 100) << problem;
    EXPECT_GT(blocked, 20) << problem;
  }
}

}  // namespace
}  // namespace asymov::geometry
