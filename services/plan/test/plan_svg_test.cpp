// Tests of the SVG picture: well-formed XML with the expected elements.
#include "asymov/plan/plan_svg.h"

#include <map>
#include <regex>

#include <gtest/gtest.h>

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
      if (stack.empty() || stack.back() != tag.substr(1)) return why = "mismatched </" + tag.substr(1) + ">", false;
      stack.pop_back();
      continue;
    }
    const bool self_closing = tag.ends_with("/");
    if (self_closing) tag.pop_back();
    const std::string name = tag.substr(0, tag.find_first_of(" \t\n"));
    // Attributes: name="value" pairs only.
    static const std::regex attrs(R"(^[A-Za-z:_-]+(\s+[A-Za-z:_-]+="[^"<]*")*\s*$)");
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

}  // namespace
}  // namespace asymov::plan
