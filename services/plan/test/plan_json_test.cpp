// Tests of the plan file reader and writer: round trip, schema errors with their JSON path.
#include "asymov/plan/plan_json.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "asymov/plan/plan_validator.h"
#include "plan_fixture.h"

namespace asymov::plan {
namespace {

std::string tempFile(const std::string& name, const std::string& text = {}) {
  auto dir = std::filesystem::temp_directory_path() / ("asymov_plan_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  auto path = (dir / name).string();
  if (!text.empty()) std::ofstream(path) << text;
  return path;
}

std::string allMessages(const Diagnostics& d) { return d.toString(); }

TEST(PlanJsonTest, RoundTripKeepsEverything) {
  PlanFile plan = testing::makeRoomPlan(true);
  plan.goal_poses.push_back({"r1", {1.5, 4.5, 0}, 0.3, -1});
  geometry::Shape cyl;
  cyl.kind = geometry::Shape::Kind::kCylinder;
  cyl.size_x = 0.3, cyl.size_z = 1.0;
  cyl.offset = {1, 2, 0.5, 0.25};
  cyl.part = "mast";
  plan.bodies[1].shapes.push_back(cyl);
  const std::string path = tempFile("round_trip.json");
  ASSERT_TRUE(writePlanJson(plan, path).isOk());
  Diagnostics diagnostics;
  auto back = readPlanJson(path, diagnostics);
  ASSERT_TRUE(back.isOk()) << diagnostics.toString();
  EXPECT_TRUE(diagnostics.empty());
  EXPECT_EQ(back->actions, plan.actions);
  EXPECT_EQ(back->bodies, plan.bodies);
  EXPECT_EQ(back->obstacles, plan.obstacles);
  EXPECT_EQ(back->grasps, plan.grasps);
  EXPECT_EQ(back->goals, plan.goals);
  EXPECT_EQ(back->goal_poses, plan.goal_poses);
  EXPECT_EQ(back->statistics, plan.statistics);
  EXPECT_EQ(*back, plan);  // absolute paths stay as they are
}

TEST(PlanJsonTest, RelativePathsResolveAgainstThePlanFolder) {
  PlanFile plan = testing::makeCrossingPlan(false);
  plan.domain_file = "domain.pddl";
  const std::string path = tempFile("relative.json");
  ASSERT_TRUE(writePlanJson(plan, path).isOk());
  Diagnostics diagnostics;
  auto back = readPlanJson(path, diagnostics);
  ASSERT_TRUE(back.isOk()) << diagnostics.toString();
  EXPECT_EQ(back->domain_file, (std::filesystem::path(path).parent_path() / "domain.pddl").string());
}

TEST(PlanJsonTest, SyntaxErrorNamesLineAndColumn) {
  const std::string path = tempFile("syntax.json", "{\n  \"version\": 1,\n  \"bodies\": [1, 2,, 3]\n}\n");
  Diagnostics diagnostics;
  auto plan = readPlanJson(path, diagnostics);
  ASSERT_FALSE(plan.isOk());
  ASSERT_EQ(diagnostics.size(), 1u);
  EXPECT_EQ(diagnostics.items()[0].line, 3);
  EXPECT_NE(diagnostics.items()[0].toString().find(path + ":3:"), std::string::npos)
      << diagnostics.toString();
}

TEST(PlanJsonTest, MissingFileIsNotFound) {
  Diagnostics diagnostics;
  auto plan = readPlanJson("/nonexistent/plan.json", diagnostics);
  ASSERT_FALSE(plan.isOk());
  EXPECT_EQ(plan.status().code(), StatusCode::kNotFound);
  EXPECT_NE(diagnostics.toString().find("cannot open"), std::string::npos);
}

TEST(PlanJsonTest, SchemaErrorsAreAllReportedWithTheirPath) {
  nlohmann::json doc = planToJson(testing::makeRoomPlan());
  doc["actions"][2]["kind"] = "teleport";
  doc["actions"][0]["motions"][0]["waypoints"][1] = {1, 2, 3};
  doc["bodies"][1]["shapes"][0]["size"][2] = -1;
  doc["bodies"][3].erase("initial");
  doc["grasps"][0]["object"] = "ghost";
  doc["obstacles"][0]["colour"] = "red";
  doc["workspace"]["xmax"] = "ten";
  doc["version"] = 7;
  Diagnostics diagnostics;
  auto plan = planFromJson(doc, "bad.json", diagnostics);
  ASSERT_FALSE(plan.isOk());
  const std::string all = allMessages(diagnostics);
  EXPECT_NE(all.find("bad.json: /actions/2/kind: expected one of goto, grasp, ungrasp, symbolic"),
            std::string::npos)
      << all;
  EXPECT_NE(all.find("/actions/0/motions/0/waypoints/1: expected an array [t, x, y, yaw]"), std::string::npos)
      << all;
  EXPECT_NE(all.find("/bodies/1/shapes/0/size/2: must be positive"), std::string::npos) << all;
  EXPECT_NE(all.find("/bodies/3/initial: missing required field"), std::string::npos) << all;
  EXPECT_NE(all.find("/grasps/0/object: unknown body 'ghost'"), std::string::npos) << all;
  EXPECT_NE(all.find("/obstacles/0/colour: unknown key"), std::string::npos) << all;
  EXPECT_NE(all.find("/workspace/xmax: expected a number, got string"), std::string::npos) << all;
  EXPECT_NE(all.find("/version: unsupported version 7"), std::string::npos) << all;
  EXPECT_EQ(diagnostics.size(), 8u) << all;
}

TEST(PlanJsonTest, GraspWithoutRobotAndNonObjectRootAreErrors) {
  nlohmann::json doc = planToJson(testing::makeRoomPlan());
  doc["actions"][1].erase("robot");
  Diagnostics diagnostics;
  EXPECT_FALSE(planFromJson(doc, "p.json", diagnostics).isOk());
  EXPECT_NE(diagnostics.toString().find("/actions/1/robot: missing required field"), std::string::npos);
  Diagnostics d2;
  EXPECT_FALSE(planFromJson(nlohmann::json::array(), "p.json", d2).isOk());
  EXPECT_NE(d2.toString().find("p.json: /: expected an object, got array"), std::string::npos)
      << d2.toString();
}

}  // namespace
}  // namespace asymov::plan

namespace asymov::plan {
namespace {

TEST(PlanJsonTest, ValidatePlanFileReadsAndChecks) {
  const std::string path = tempFile("validate_me.json");
  PlanFile plan = testing::makeRoomPlan();
  plan.bodies[2].final_pose.x += 1;  // broken on purpose
  ASSERT_TRUE(writePlanJson(plan, path).isOk());
  ValidationOptions o;
  o.check_symbolic = false;
  Diagnostics diagnostics;
  auto report = validatePlanFile(path, o, diagnostics);
  ASSERT_TRUE(report.isOk()) << diagnostics.toString();
  EXPECT_FALSE(report->valid);
  EXPECT_NE(report->toString().find("final: fb ends at"), std::string::npos) << report->toString();
  Diagnostics d2;
  EXPECT_FALSE(validatePlanFile(tempFile("broken.json", "{"), o, d2).isOk());
  EXPECT_EQ(d2.size(), 1u);
}

// Issue 17: a plan file nested ~130,000 levels deep in `statistics` crashed `asymov validate`; a
// number beyond double range gave exit 50 "number overflow" without a position.
std::string planTextWith(const std::string& statistic) {
  nlohmann::json doc = planToJson(testing::makeRoomPlan(true));
  doc["statistics"]["hostile"] = "PLACEHOLDER";
  std::string text = doc.dump();
  text.replace(text.find("\"PLACEHOLDER\""), 13, statistic);
  return text;
}

TEST(PlanJsonLimits, StatisticsNestedHundredThirtyThousandDeepIsAnInputError) {
  const std::size_t depth = 130000;
  const std::string text = planTextWith(std::string(depth, '[') + std::string(depth, ']'));
  const std::string path = tempFile("deep.json", text);
  Diagnostics diagnostics;
  auto plan = readPlanJson(path, diagnostics);
  ASSERT_FALSE(plan.isOk());
  EXPECT_EQ(plan.status().code(), StatusCode::kInvalidArgument);
  ASSERT_EQ(diagnostics.size(), 1u) << diagnostics.toString();
  // Root object and statistics take two levels: the 255th '[' is one too many.
  const std::size_t column = text.find('[' + std::string(100, '[')) + 255;
  EXPECT_EQ(diagnostics.items()[0].toString(),
            path + ":1:" + std::to_string(column) +
                ": arrays and objects nest deeper than 256 levels (the plan format's limit)");
}

TEST(PlanJsonLimits, NestingAtTheLimitIsRead) {
  const std::size_t depth = kMaxJsonDepth - 2;
  const std::string path =
      tempFile("limit.json", planTextWith(std::string(depth, '[') + std::string(depth, ']')));
  Diagnostics diagnostics;
  auto plan = readPlanJson(path, diagnostics);
  EXPECT_TRUE(plan.isOk()) << diagnostics.toString();
}

TEST(PlanJsonLimits, NumberBeyondDoubleRangeNamesItsPosition) {
  const std::string text = planTextWith("{\n\"big\": 1e309}");
  const std::string path = tempFile("overflow.json", text);
  Diagnostics diagnostics;
  auto plan = readPlanJson(path, diagnostics);
  ASSERT_FALSE(plan.isOk());
  EXPECT_EQ(plan.status().code(), StatusCode::kInvalidArgument);
  ASSERT_EQ(diagnostics.size(), 1u) << diagnostics.toString();
  EXPECT_EQ(diagnostics.items()[0].toString(), path + ":2:8: number 1e309 is out of the range of a double");
}

TEST(PlanJsonLimits, HugeShapeSizeIsASchemaError) {
  nlohmann::json doc = planToJson(testing::makeRoomPlan(true));
  doc["bodies"][0]["shapes"][0]["size"][0] = 1e200;
  const std::string path = tempFile("huge_shape.json", doc.dump(1));
  Diagnostics diagnostics;
  auto plan = readPlanJson(path, diagnostics);
  ASSERT_FALSE(plan.isOk());
  EXPECT_NE(
      diagnostics.toString().find("/bodies/0/shapes/0/size/0: must be within ±1e9 (the plan format's limit)"),
      std::string::npos)
      << diagnostics.toString();
}

}  // namespace
}  // namespace asymov::plan
