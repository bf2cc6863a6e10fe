// Tests of the SVG picture: well-formed XML with the expected elements.
#include "asymov/plan/plan_svg.h"

#include <gtest/gtest.h>

#include <map>
#include <regex>

#include "gantt_strip.h"
#include "plan_fixture.h"

namespace asymov::plan {
namespace {

// A tiny XML well-formedness check: tags balance, attributes are quoted; counts elements by name.
bool wellFormed(const std::string& xml, std::map<std::string, int>& counts, std::string& why) {
  std::vector<std::string> stack;
  std::size_t i = 0;
  while ((i = xml.find('<', i)) != std::string::npos) {
    const std::size_t end = xml.find('>', i);
    if (end == std::string::npos) return why = "unterminated tag", false;
    std::string tag = xml.substr(i + 1, end - i - 1);
    i = end + 1;
    if (tag.starts_with("?") || tag.starts_with("!")) continue;
    if (tag.starts_with("/")) {
      if (stack.empty() || stack.back() != tag.substr(1))
        return why = "mismatched </" + tag.substr(1) + ">", false;
      stack.pop_back();
      continue;
    }
    const bool self_closing = tag.ends_with("/");
    if (self_closing) tag.pop_back();
    const std::string name = tag.substr(0, tag.find_first_of(" \t\n"));
    // Attributes: name="value" pairs only (names may hold digits after the first letter: x1, y2).
    static const std::regex attrs(R"(^[A-Za-z:_-]+(\s+[A-Za-z:_-][A-Za-z0-9:_-]*="[^"<]*")*\s*$)");
    if (!std::regex_match(tag, attrs)) return why = "bad attributes in <" + tag + ">", false;
    ++counts[name];
    if (!self_closing) stack.push_back(name);
  }
  if (!stack.empty()) return why = "unclosed <" + stack.back() + ">", false;
  return true;
}

int countOf(const std::string& s, const std::string& needle) {
  int n = 0;
  for (std::size_t i = s.find(needle); i != std::string::npos; i = s.find(needle, i + 1)) ++n;
  return n;
}

TEST(PlanSvgTest, RendersWellFormedOverviewAndOnePanelPerAction) {
  const PlanFile plan = testing::makeRoomPlan(true);
  const std::string svg = renderPlanSvg(plan);
  std::map<std::string, int> counts;
  std::string why;
  ASSERT_TRUE(wellFormed(svg, counts, why)) << why;
  EXPECT_EQ(counts["svg"], 1);
  // One panel per action; trajectories: every goto once in the overview and once in its panel.
  EXPECT_EQ(countOf(svg, "<g class=\"panel\">"), static_cast<int>(plan.actions.size()));
  EXPECT_EQ(countOf(svg, "class=\"trajectory\""), 2 * 3);
  // Numbered labels for gotos and grasps (the symbolic open-door appears in the list only).
  EXPECT_EQ(countOf(svg, "class=\"action-label\""), 5);
  EXPECT_EQ(countOf(svg, "class=\"action-list\""), 6);
  // Goal region in the overview and in each panel; the door drawn dashed.
  EXPECT_EQ(countOf(svg, "class=\"goal\""), 1 + 6);
  EXPECT_NE(svg.find("(open-door r1 d1 p_init)"), std::string::npos);
  EXPECT_NE(svg.find("stroke-dasharray=\"3 2\""), std::string::npos);
}

TEST(PlanSvgTest, EscapesTextAndWritesAFile) {
  PlanFile plan = testing::makeCrossingPlan(false);
  plan.actions[0].pddl = "(goto r1 a<b & c)";
  const std::string svg = renderPlanSvg(plan, {600.0, 2, false});
  std::map<std::string, int> counts;
  std::string why;
  ASSERT_TRUE(wellFormed(svg, counts, why)) << why;
  EXPECT_NE(svg.find("a&lt;b &amp; c"), std::string::npos);
  EXPECT_EQ(countOf(svg, "<g class=\"panel\">"), 0);
  EXPECT_FALSE(writePlanSvg(plan, "/nonexistent-dir/x.svg").isOk());
}

// The x attribute of every element of class `cls`, in document order.
std::vector<double> xsOf(const std::string& svg, const std::string& cls) {
  std::vector<double> xs;
  const std::regex re("class=\"" + cls + "\" x=\"([-0-9.]+)\"");
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), re); it != std::sregex_iterator(); ++it)
    xs.push_back(std::stod((*it)[1].str()));
  return xs;
}

TEST(PlanSvgTest, GanttStripHasOneRowPerRobotAndOneBarPerTimedAction) {
  const PlanFile plan =
      testing::makeRoomPlan(true);  // r1: open-door, goto, grasp, goto, ungrasp, goto; r2 idle
  const auto bars = internal::ganttBars(plan);
  ASSERT_EQ(bars.size(), plan.actions.size());
  for (const auto& b : bars) EXPECT_EQ(b.robot, "r1");  // the symbolic open-door belongs to r1 too
  const std::string svg = renderPlanSvg(plan);
  std::map<std::string, int> counts;
  std::string why;
  ASSERT_TRUE(wellFormed(svg, counts, why)) << why;
  EXPECT_EQ(countOf(svg, "class=\"gantt-row\""), 2);
  EXPECT_EQ(countOf(svg, "class=\"gantt-bar\""), static_cast<int>(plan.actions.size()));
  // Bars of one robot in time order do not overlap and move right.
  const auto xs = xsOf(svg, "gantt-bar");
  ASSERT_EQ(xs.size(), plan.actions.size());
  for (std::size_t i = 1; i < xs.size(); ++i) EXPECT_GE(xs[i], xs[i - 1]) << "bar " << i;
  SvgOptions off;
  off.gantt_strip = false;
  EXPECT_EQ(countOf(renderPlanSvg(plan, off), "class=\"gantt-bar\""), 0);
}

TEST(PlanSvgTest, GanttStripShowsConcurrentRobotsSideBySide) {
  const auto concurrent = renderPlanSvg(testing::makeCrossingPlan(true));
  const auto sequential = renderPlanSvg(testing::makeCrossingPlan(false));
  const auto xc = xsOf(concurrent, "gantt-bar"), xs = xsOf(sequential, "gantt-bar");
  ASSERT_EQ(xc.size(), 2u);
  ASSERT_EQ(xs.size(), 2u);
  EXPECT_NEAR(xc[0], xc[1], 1e-6);  // both start at t = 0
  EXPECT_GT(xs[1], xs[0] + 100);    // r2 after r1
}

}  // namespace
}  // namespace asymov::plan
