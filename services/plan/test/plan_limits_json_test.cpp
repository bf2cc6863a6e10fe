// Plan format 2 fields: robots' motion limits and symbolic actions' robot and places, read back as
// written; version-1 files without them still read; their schema errors with their JSON path.
#include <gtest/gtest.h>

#include "asymov/plan/plan_json.h"
#include "plan_fixture.h"

namespace asymov::plan {
namespace {

TEST(PlanLimitsJsonTest, LimitsAndPlacesRoundTrip) {
  PlanFile plan = testing::makeRoomPlan(true);
  plan.bodies[0].steering = "reeds_shepp";
  plan.bodies[0].turning_radius = 1.25;
  const int open = testing::findAction(plan, "(open-door r1 d1 p_init)");
  ASSERT_GE(open, 0);
  plan.actions[static_cast<std::size_t>(open)].robot = "r1";
  plan.actions[static_cast<std::size_t>(open)].places.push_back({"p_init", "door_area", 1, 3, 2, 4});
  const nlohmann::json doc = planToJson(plan);
  EXPECT_EQ(doc["version"], 2);
  EXPECT_EQ(doc["bodies"][0]["max_speed"], 1.0);
  EXPECT_EQ(doc["bodies"][0]["turning_radius"], 1.25);
  Diagnostics diagnostics;
  auto back = planFromJson(doc, "p.json", diagnostics);
  ASSERT_TRUE(back.isOk()) << diagnostics.toString();
  EXPECT_EQ(back->bodies, plan.bodies);
  EXPECT_EQ(back->actions, plan.actions);
}

TEST(PlanLimitsJsonTest, Version1FilesHaveNoLimits) {
  nlohmann::json doc = planToJson(testing::makeRoomPlan());
  doc["version"] = 1;
  for (auto& b : doc["bodies"])
    for (const char* key : {"max_speed", "max_yaw_rate", "steering"}) b.erase(key);
  Diagnostics diagnostics;
  auto plan = planFromJson(doc, "old.json", diagnostics);
  ASSERT_TRUE(plan.isOk()) << diagnostics.toString();
  EXPECT_EQ(plan->version, 1);
  EXPECT_EQ(plan->bodies[0].max_speed, 0.0);
  EXPECT_TRUE(plan->bodies[0].steering.empty());
}

TEST(PlanLimitsJsonTest, BadLimitsAndPlacesAreSchemaErrors) {
  PlanFile p = testing::makeRoomPlan(true);
  nlohmann::json doc = planToJson(p);
  doc["bodies"][0].erase("max_yaw_rate");
  doc["bodies"][0]["max_speed"] = -1.0;
  doc["bodies"][0]["steering"] = "tank";
  std::size_t object = 0;
  while (doc["bodies"][object]["kind"] != "object") ++object;
  doc["bodies"][object]["max_speed"] = 2.0;
  const int open = testing::findAction(p, "(open-door r1 d1 p_init)");
  doc["actions"][open]["places"] = nlohmann::json::array({{{"position", "p_init"}, {"region", "door_area"}}});
  const int grasp = testing::findAction(p, "(grasp r1 fb p_take b_init)");
  ASSERT_GE(grasp, 0);
  doc["actions"][grasp]["places"] = nlohmann::json::array();
  doc["version"] = 3;
  Diagnostics diagnostics;
  EXPECT_FALSE(planFromJson(doc, "bad.json", diagnostics).isOk());
  const std::string all = diagnostics.toString();
  for (const std::string& expected : std::vector<std::string>{
           "/bodies/0/max_yaw_rate: missing required field", "/bodies/0/max_speed: must be positive",
           "/bodies/0/steering: expected \"holonomic\" or \"reeds_shepp\", got \"tank\"",
           "/bodies/" + std::to_string(object) + "/max_speed: only robots have motion limits",
           "/actions/" + std::to_string(open) + "/robot: an action with places needs its robot",
           "/actions/" + std::to_string(open) + "/places/0/xmin: missing required field",
           "/actions/" + std::to_string(grasp) + "/places: only symbolic actions have places",
           "/version: unsupported version 3 (this reader knows versions 1 to 2)"})
    EXPECT_NE(all.find(expected), std::string::npos) << expected << "\n" << all;
}

}  // namespace
}  // namespace asymov::plan
