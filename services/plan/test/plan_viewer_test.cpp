// Tests of the HTML viewer's document (the page itself runs in headless chromium: tests/viewer) and
// of the SVG picture's title, legend and panel limit.
#include "asymov/plan/plan_viewer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "asymov/plan/plan_svg.h"
#include "plan_fixture.h"

namespace asymov::plan {
namespace {

nlohmann::json viewData(const std::string& html) {
  const std::string open = "<script id=\"plan-data\" type=\"application/json\">";
  const auto a = html.find(open);
  EXPECT_NE(a, std::string::npos);
  const auto b = html.find("</script>", a);
  return nlohmann::json::parse(html.substr(a + open.size(), b - a - open.size()));
}

// The page's interpolation of keyframes [t, x, y, yaw] (viewer_page.html poseAt).
std::array<double, 3> interpolate(const nlohmann::json& keys, double t) {
  auto at = [&](std::size_t i) {
    return std::array<double, 4>{keys[i][0], keys[i][1], keys[i][2], keys[i][3]};
  };
  if (t <= at(0)[0]) return {at(0)[1], at(0)[2], at(0)[3]};
  const std::size_t n = keys.size();
  if (t >= at(n - 1)[0]) return {at(n - 1)[1], at(n - 1)[2], at(n - 1)[3]};
  std::size_t i = 0;
  while (at(i + 1)[0] <= t) ++i;
  const auto a = at(i), b = at(i + 1);
  const double s = (t - a[0]) / (b[0] - a[0]);
  const double d = std::remainder(b[3] - a[3], 2 * M_PI);
  return {a[1] + (b[1] - a[1]) * s, a[2] + (b[2] - a[2]) * s, a[3] + d * s};
}

TEST(PlanViewerTest, PageIsSelfContainedAndItsKeyframesAreThePlansPoses) {
  const PlanFile plan = testing::makeRoomPlan(true);
  const std::string html = renderPlanHtml(plan);
  EXPECT_EQ(html.rfind("<!DOCTYPE html>", 0), 0u);
  EXPECT_EQ(html.find("http://"), std::string::npos) << "the page must not load anything";
  EXPECT_EQ(html.find("https://"), std::string::npos);
  EXPECT_EQ(html.find("/*PLAN_DATA*/"), std::string::npos);
  const auto data = viewData(html);
  ASSERT_EQ(data["bodies"].size(), plan.bodies.size());
  ASSERT_EQ(data["actions"].size(), plan.actions.size());
  EXPECT_NEAR(data["makespan"].get<double>(), plan.makespan(), 1e-6);
  for (double t = 0.0; t <= plan.makespan() + 0.5; t += plan.makespan() / 37.0) {
    const auto poses = bodyPosesAt(plan, t);
    for (const auto& body : data["bodies"]) {
      const auto want = poses.at(body["name"]);
      const auto shown = interpolate(body["keys"], t);
      EXPECT_NEAR(shown[0], want.x, 1e-3) << body["name"] << " at " << t;
      EXPECT_NEAR(shown[1], want.y, 1e-3) << body["name"] << " at " << t;
      EXPECT_NEAR(std::remainder(shown[2] - want.yaw, 2 * M_PI), 0.0, 1e-3) << body["name"] << " at " << t;
    }
  }
  // Robots first in the palette, as in the SVG and the ROS 2 markers.
  EXPECT_EQ(data["bodies"][0]["colour"], "#d62728");
}

TEST(PlanViewerTest, TextCannotEndTheDataScript) {
  PlanFile plan = testing::makeRoomPlan(true);
  plan.actions[0].pddl = "(goto r1 </script><script>alert(1)</script>)";
  const std::string html = renderPlanHtml(plan);
  EXPECT_EQ(html.find("</script><script>alert"), std::string::npos);
  EXPECT_EQ(viewData(html)["actions"][0]["pddl"], plan.actions[0].pddl);
}

TEST(PlanSvgTest, TitleNamesTheProblemFileAndTheLegendTheRobots) {
  PlanFile plan = testing::makeRoomPlan(true);
  plan.problem_file = "/some/absolute/folder/problem.pddl";
  const std::string svg = renderPlanSvg(plan);
  EXPECT_NE(svg.find("— problem.pddl"), std::string::npos);
  EXPECT_EQ(svg.find("/some/absolute/folder"), std::string::npos);
  EXPECT_NE(svg.find("class=\"legend\""), std::string::npos);
  EXPECT_NE(svg.find("class=\"scale-bar\""), std::string::npos);
  SvgOptions few;
  few.max_action_panels = 2;
  EXPECT_EQ(renderPlanSvg(plan, few).find("class=\"panel\""), std::string::npos);
}

}  // namespace
}  // namespace asymov::plan
