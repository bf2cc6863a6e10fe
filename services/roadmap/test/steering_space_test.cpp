// Tests of SteeringSpace: interpolation resolution, Reeds–Shepp curvature and distances.
#include "asymov/roadmap/steering_space.h"

#include <gtest/gtest.h>
#include <ompl/util/RandomNumbers.h>

#include <cmath>

namespace asymov::roadmap {
namespace {

using geometry::Pose2;
using geometry::Steering;

TEST(SteeringSpaceTest, HolonomicInterpolationRespectsResolutionAndYawStep) {
  SteeringSpace space(Steering::kHolonomic, 1.0, 0.02);
  const Pose2 a{0, 0, 0}, b{1.0, 0.5, 2.0};
  const auto poses = space.interpolate(a, b);
  ASSERT_GE(poses.size(), 3u);
  EXPECT_EQ(poses.front(), a);
  EXPECT_EQ(poses.back(), b);
  for (std::size_t i = 1; i < poses.size(); ++i) {
    EXPECT_LE(geometry::distance(poses[i - 1], poses[i]), 0.02 + 1e-12);
    EXPECT_LE(geometry::angleDistance(poses[i - 1], poses[i]), kOneDegree + 1e-12);
  }
  // 2 rad at 1 degree per step needs at least 115 steps, more than the 56 the translation needs.
  EXPECT_GE(poses.size(), 116u);
  // OMPL's SE2 metric: translation + 0.5 * rotation.
  EXPECT_NEAR(space.distance(a, b), std::hypot(1.0, 0.5) + 0.5 * 2.0, 1e-9);
}

TEST(SteeringSpaceTest, HolonomicYawTakesTheShortWayRound) {
  SteeringSpace space(Steering::kHolonomic, 1.0, 0.02);
  const auto poses = space.interpolate({0, 0, 3.0}, {0, 0, -3.0});
  for (const auto& p : poses) EXPECT_GE(std::fabs(p.yaw), 3.0 - 1e-9);
}

TEST(SteeringSpaceTest, ReedsSheppCurvesRespectTheTurningRadius) {
  const double radius = 1.0;
  SteeringSpace space(Steering::kReedsShepp, radius, 0.02);
  ompl::RNG rng(7);
  for (int trial = 0; trial < 50; ++trial) {
    const Pose2 a{rng.uniformReal(0, 5), rng.uniformReal(0, 5), rng.uniformReal(-M_PI, M_PI)};
    const Pose2 b{rng.uniformReal(0, 5), rng.uniformReal(0, 5), rng.uniformReal(-M_PI, M_PI)};
    const auto poses = space.interpolate(a, b);
    ASSERT_GE(poses.size(), 2u);
    EXPECT_NEAR(poses.back().x, b.x, 1e-9);
    EXPECT_NEAR(geometry::distance(poses[poses.size() - 2], b), 0.0, 0.021);
    double length = 0;
    for (std::size_t i = 1; i < poses.size(); ++i) {
      const double ds = geometry::distance(poses[i - 1], poses[i]);
      const double dyaw = geometry::angleDistance(poses[i - 1], poses[i]);
      length += ds;
      ASSERT_LE(ds, 0.02 + 1e-9);
      ASSERT_LE(dyaw, kOneDegree + 1e-6);
      // Curvature |dyaw / ds| <= 1 / radius (chord vs arc: slack of a few percent).
      ASSERT_LE(dyaw, ds / radius * 1.02 + 1e-9) << "trial " << trial << " step " << i;
      // No sideways motion: the chord is aligned with the heading up to half the turn.
      const double lateral = -std::sin(poses[i - 1].yaw) * (poses[i].x - poses[i - 1].x) +
                             std::cos(poses[i - 1].yaw) * (poses[i].y - poses[i - 1].y);
      ASSERT_LE(std::fabs(lateral), ds * (std::sin(dyaw) + 0.01) + 1e-9)
          << "trial " << trial << " step " << i;
    }
    EXPECT_NEAR(length, space.distance(a, b), 0.01 * space.distance(a, b) + 1e-6);
    EXPECT_NEAR(space.distance(a, b), space.distance(b, a), 1e-9);
    EXPECT_GE(space.distance(a, b) + 1e-9, geometry::distance(a, b));
  }
}

TEST(SteeringSpaceTest, RejectsNonPositiveResolution) {
  EXPECT_THROW(SteeringSpace(Steering::kHolonomic, 1.0, 0.0), std::invalid_argument);
  EXPECT_THROW(SteeringSpace(Steering::kReedsShepp, 0.0, 0.02), std::invalid_argument);
}

}  // namespace
}  // namespace asymov::roadmap
