// Motion limits on timed waypoints: speed and yaw rate, and for a car-like robot its turning radius,
// no turning on the spot and no sideways motion.
#include "motion_limits.h"

#include <gtest/gtest.h>

#include <cmath>

namespace asymov::plan::internal {
namespace {

BodyInfo robot(std::string steering = "holonomic", double radius = 0) {
  BodyInfo b;
  b.name = "f1";
  b.kind = "robot";
  b.max_speed = 1.0;
  b.max_yaw_rate = 0.5;
  b.steering = std::move(steering);
  b.turning_radius = radius;
  return b;
}

// A circular arc of radius r (left turn, forwards), `n` steps of `step` radians, timed at the limits.
BodyMotion arc(double r, int n, double step) {
  BodyMotion m;
  m.robot = "f1";
  double t = 0;
  for (int k = 0; k <= n; ++k) {
    const double th = k * step;
    if (k > 0) t += std::max(2 * r * std::sin(step / 2) / 1.0, step / 0.5);
    m.waypoints.push_back({t, r * std::sin(th), r * (1 - std::cos(th)), th});
  }
  return m;
}

TEST(MotionLimitsTest, AtTheLimitsIsFine) {
  EXPECT_TRUE(checkMotionLimits(robot(), arc(2.0, 20, 0.05)).empty());
  EXPECT_TRUE(checkMotionLimits(robot("reeds_shepp", 2.0), arc(2.0, 20, 0.05)).empty());
  // Backwards along the same arc.
  BodyMotion back = arc(2.0, 20, 0.05);
  for (auto& w : back.waypoints) w.yaw += M_PI;
  EXPECT_TRUE(checkMotionLimits(robot("reeds_shepp", 2.0), back).empty());
}

TEST(MotionLimitsTest, TooFastOrTurningTooFastIsReported) {
  BodyMotion m = arc(1.0, 20, 0.05);
  for (auto& w : m.waypoints) w.t /= 1.01;
  const auto errors = checkMotionLimits(robot(), m);
  ASSERT_EQ(errors.size(), 1u);  // the yaw rate binds here (0.05 rad at 0.5 rad/s vs 0.05 m at 1 m/s)
  EXPECT_NE(errors[0].find("above its max_yaw_rate 0.500"), std::string::npos) << errors[0];
  BodyMotion straight;
  straight.waypoints = {{0, 0, 0, 0}, {1, 1.5, 0, 0}};
  const auto fast = checkMotionLimits(robot(), straight);
  ASSERT_EQ(fast.size(), 1u);
  EXPECT_NE(fast[0].find("f1 moves at 1.500 m/s between t=0.000 and t=1.000"), std::string::npos) << fast[0];
}

TEST(MotionLimitsTest, CarLikeRadiusSpotTurnsAndSidewaysMotion) {
  const auto tight = checkMotionLimits(robot("reeds_shepp", 2.5), arc(2.0, 20, 0.05));
  ASSERT_EQ(tight.size(), 1u);
  EXPECT_NE(tight[0].find("turns with radius 2.000 m"), std::string::npos) << tight[0];
  EXPECT_NE(tight[0].find("below its turning_radius 2.500 m"), std::string::npos) << tight[0];
  BodyMotion spot;
  spot.waypoints = {{0, 1, 1, 0}, {1, 1, 1, 0.3}};
  const auto turned = checkMotionLimits(robot("reeds_shepp", 1.0), spot);
  ASSERT_EQ(turned.size(), 1u);
  EXPECT_NE(turned[0].find("turns on the spot by 0.300 rad"), std::string::npos) << turned[0];
  EXPECT_TRUE(checkMotionLimits(robot(), spot).empty());  // holonomic: fine
  BodyMotion crab;
  crab.waypoints = {{0, 0, 0, 0}, {1, 0, 0.5, 0}};
  const auto sideways = checkMotionLimits(robot("reeds_shepp", 1.0), crab);
  ASSERT_EQ(sideways.size(), 1u);
  EXPECT_NE(sideways[0].find("moves sideways, 1.571 rad off its heading"), std::string::npos) << sideways[0];
}

TEST(MotionLimitsTest, UnknownLimitsAreNotChecked) {
  BodyInfo old = robot();
  old.max_speed = old.max_yaw_rate = 0;
  old.steering.clear();
  BodyMotion straight;
  straight.waypoints = {{0, 0, 0, 0}, {0.01, 100, 0, 3}};
  EXPECT_TRUE(checkMotionLimits(old, straight).empty());
}

}  // namespace
}  // namespace asymov::plan::internal
