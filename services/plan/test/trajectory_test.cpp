// Tests of trajectory interpolation and re-sampling.
#include "asymov/plan/trajectory.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace asymov::plan {
namespace {

TEST(TrajectoryTest, InterpolatesLinearlyAndClamps) {
  std::vector<Waypoint> wps{{0, 0, 0, 0}, {2, 2, 4, 1}};
  auto p = poseAt(wps, 1);
  EXPECT_DOUBLE_EQ(p.x, 1);
  EXPECT_DOUBLE_EQ(p.y, 2);
  EXPECT_DOUBLE_EQ(p.yaw, 0.5);
  EXPECT_DOUBLE_EQ(poseAt(wps, -5).x, 0);
  EXPECT_DOUBLE_EQ(poseAt(wps, 50).y, 4);
}

TEST(TrajectoryTest, YawTakesTheShorterArc) {
  const double pi = std::numbers::pi;
  std::vector<Waypoint> wps{{0, 0, 0, pi - 0.1}, {1, 0, 0, -pi + 0.1}};
  auto p = poseAt(wps, 0.5);
  EXPECT_NEAR(std::fabs(p.yaw), pi, 1e-9);
}

TEST(TrajectoryTest, ResampledStepsRespectBothBounds) {
  std::vector<Waypoint> wps{{0, 0, 0, 0}, {1, 1.0, 0, 0}, {3, 1.0, 0, 0.5}};
  auto times = resampleTimes(wps, 0.02, std::numbers::pi / 180);
  ASSERT_GE(times.size(), 2u);
  EXPECT_DOUBLE_EQ(times.front(), 0);
  EXPECT_DOUBLE_EQ(times.back(), 3);
  // 1 m at 2 cm = 50 steps; 0.5 rad at 1 deg = 29 steps.
  EXPECT_EQ(times.size(), 1u + 50u + 29u);
  for (std::size_t i = 1; i < times.size(); ++i) {
    auto a = poseAt(wps, times[i - 1]), b = poseAt(wps, times[i]);
    EXPECT_LE(std::hypot(a.x - b.x, a.y - b.y), 0.02 + 1e-12);
    EXPECT_LE(std::fabs(a.yaw - b.yaw), std::numbers::pi / 180 + 1e-12);
  }
  EXPECT_DOUBLE_EQ(pathLength(wps), 1.0);
}

}  // namespace
}  // namespace asymov::plan
