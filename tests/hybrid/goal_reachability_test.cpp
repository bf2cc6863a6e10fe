// Goals no sequence of actions can reach are said before the search (issue 18, part 2): B1 with
// its door walled up stops with exit 11 and a reason naming the object, the region and the walls
// in the way; every benchmark problem (all solvable) passes the check.
#include "asymov/hybrid/goal_reachability.h"

#include <gtest/gtest.h>

#include <string>

#include "asymov/core/exit_codes.h"
#include "asymov/hybrid/planning_pipeline.h"
#include "test_support.h"

namespace asymov::hybrid {
namespace {

using testing::source;

TEST(GoalReachability, B1WithItsDoorWalledUpIsUnsolvableAndSaysWhy) {
  PlanningRequest request;
  request.scene_file = std::string(ASYMOV_TEST_DATA) + "/b1-door-walled/scene.yaml";
  request.domain_file = source("problems/b1/domain.pddl");
  request.problem_file = source("problems/b1/problem.pddl");
  request.time_limit = 60;
  const PlanningResult r = runPlanningPipeline(request);
  EXPECT_FALSE(r.plan.has_value());
  EXPECT_EQ(r.exit_code, kExitGeometricFailure);
  const std::string why = r.status.message();
  EXPECT_NE(why.find("fb cannot be brought"), std::string::npos) << why;
  EXPECT_NE(why.find("region goal"), std::string::npos) << why;
  EXPECT_NE(why.find("door-wall"), std::string::npos) << why;
  EXPECT_NE(why.find("wall-middle"), std::string::npos) << why;
  EXPECT_EQ(why.find("beam"), std::string::npos) << why;  // FB passes under the beam
  EXPECT_EQ(r.stats.expansions, 0u);                      // said before the search
}

void expectReachable(const std::string& folder, const std::string& scene = "scene.yaml") {
  auto loaded = testing::loadModel(source("problems/" + folder + "/" + scene),
                                   source("problems/" + folder + "/domain.pddl"),
                                   source("problems/" + folder + "/problem.pddl"));
  ASSERT_NE(loaded, nullptr);
  const Status st =
      checkGoalRegionsReachable(loaded->scene, *loaded->task, *loaded->binding, Deadline::never());
  EXPECT_TRUE(st.isOk()) << st.toString();
}

TEST(GoalReachability, EveryBenchmarkProblemPassesTheCheck) {
  for (const char* folder : {"b1", "b2", "b3", "b4", "b5", "b7"}) {
    SCOPED_TRACE(folder);
    expectReachable(folder);
  }
  expectReachable("b1", "scene-carlike.yaml");
}

}  // namespace
}  // namespace asymov::hybrid
