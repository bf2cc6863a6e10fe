// The `asymov` command line as a user runs it: plan → validate, exit codes for bad input, and the
// independent validator rejecting hand-broken plans (a collision, a teleported body, a wrong grasp, a
// plan whose world is not its scene's).
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <string>

#include "asymov/core/exit_codes.h"
#include "asymov/plan/plan_json.h"
#include "cli_run.h"

namespace {

using Run = asymov::testing::CliRun;
Run run(const std::string& args) { return asymov::testing::runBinary(ASYMOV_BIN, args); }

std::string src(const std::string& rel) { return std::string(ASYMOV_SOURCE_DIR) + "/" + rel; }

class AsymovCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = std::filesystem::temp_directory_path() / ("asymov_cli_test_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir_);
    plan_ = (dir_ / "b5.json").string();
    auto r = run("plan " + src("problems/b5/scene.yaml") + " " + src("problems/b5/domain.pddl") + " " +
                 src("problems/b5/problem.pddl") + " -o " + plan_ + " --svg " + (dir_ / "b5.svg").string() +
                 " --quiet --time-limit 120");
    plan_code_ = r.code;
    plan_output_ = r.output;
  }
  static void TearDownTestSuite() { std::filesystem::remove_all(dir_); }

  // Reads the good plan, lets `edit` break it, writes it beside and returns the path.
  template <typename Edit>
  std::string broken(const std::string& name, Edit edit) {
    asymov::Diagnostics d;
    auto p = asymov::plan::readPlanJson(plan_, d);
    EXPECT_TRUE(p.isOk()) << d.toString();
    edit(*p);
    const std::string path = (dir_ / name).string();
    EXPECT_TRUE(asymov::plan::writePlanJson(*p, path).isOk());
    return path;
  }

  static inline std::filesystem::path dir_;
  static inline std::string plan_;
  static inline int plan_code_ = -1;
  static inline std::string plan_output_;
};

TEST_F(AsymovCli, PlansAndValidates) {
  ASSERT_EQ(plan_code_, asymov::kExitSolved) << plan_output_;
  EXPECT_TRUE(std::filesystem::exists(dir_ / "b5.svg"));
  auto v = run("validate " + plan_);
  EXPECT_EQ(v.code, asymov::kExitSolved) << v.output;
  EXPECT_NE(v.output.find("valid"), std::string::npos);
}

TEST_F(AsymovCli, ValidateComparesThePlanWithTheSceneItIsGiven) {
  ASSERT_EQ(plan_code_, asymov::kExitSolved) << plan_output_;
  // B5's plan is not a plan of B1's scene.
  auto other = run("validate " + plan_ + " --scene " + src("problems/b1/scene.yaml"));
  EXPECT_EQ(other.code, asymov::kExitPlanInvalid) << other.output;
  EXPECT_NE(other.output.find("world: obstacle beam of the scene is missing from the plan"),
            std::string::npos)
      << other.output;
  // A plan file that lost an obstacle: rejected against its scene, accepted on its own.
  const std::string lost =
      broken("lost-wall.json", [](asymov::plan::PlanFile& p) { p.obstacles.erase(p.obstacles.begin()); });
  auto against = run("validate " + lost);
  EXPECT_EQ(against.code, asymov::kExitPlanInvalid) << against.output;
  EXPECT_NE(against.output.find("of the scene is missing from the plan"), std::string::npos)
      << against.output;
  auto alone = run("validate " + lost + " --self-contained");
  EXPECT_EQ(alone.code, asymov::kExitSolved) << alone.output;
  // Bad command lines are input errors.
  EXPECT_EQ(run("validate " + plan_ + " --scene " + (dir_ / "nowhere.yaml").string()).code,
            asymov::kExitInputError);
  EXPECT_EQ(run("validate " + plan_ + " --self-contained --scene " + src("problems/b5/scene.yaml")).code,
            asymov::kExitInputError);
}

// The `"roadmaps"` figure of --json-stats (-1 if absent).
long roadmapsIn(const std::string& output) {
  const auto at = output.find("\"roadmaps\":");
  return at == std::string::npos ? -1 : std::stol(output.substr(at + 11));
}

TEST(AsymovCliRoadmaps, IdenticalCompositesShareARoadmapUnlessAblated) {
  // B3: two forklifts, twelve identical boxes. Shared: f1, f2 and one transfer roadmap per robot.
  const std::string args = "plan " + src("problems/b3/scene.yaml") + " " + src("problems/b3/domain.pddl") +
                           " " + src("problems/b3/problem.pddl") +
                           " --seed 1 --quiet --json-stats --time-limit 120";
  auto shared = run(args);
  ASSERT_EQ(shared.code, asymov::kExitSolved) << shared.output;
  EXPECT_NE(shared.output.find("\"validated\":true"), std::string::npos) << shared.output;
  EXPECT_GE(roadmapsIn(shared.output), 3);
  EXPECT_LE(roadmapsIn(shared.output), 4);
  auto own = run(args + " --no-shared-roadmaps");
  ASSERT_EQ(own.code, asymov::kExitSolved) << own.output;
  EXPECT_NE(own.output.find("\"validated\":true"), std::string::npos) << own.output;
  EXPECT_GT(roadmapsIn(own.output), 4);  // one per composite the search moved
}

TEST_F(AsymovCli, ValidateRejectsACollision) {
  ASSERT_EQ(plan_code_, asymov::kExitSolved) << plan_output_;
  auto path = broken("collision.json", [](asymov::plan::PlanFile& p) {
    for (auto& a : p.actions) {
      if (a.kind != "goto" || a.motions.empty() || a.motions[0].waypoints.size() < 3) continue;
      auto& w = a.motions[0].waypoints[a.motions[0].waypoints.size() / 2];
      w.x = 10.0;  // inside the wall between the rooms
      w.y = 2.0;
      return;
    }
  });
  auto v = run("validate " + path);
  EXPECT_EQ(v.code, asymov::kExitPlanInvalid) << v.output;
  EXPECT_NE(v.output.find("collide"), std::string::npos) << v.output;
}

TEST_F(AsymovCli, ValidateRejectsATeleport) {
  ASSERT_EQ(plan_code_, asymov::kExitSolved) << plan_output_;
  auto path = broken("teleport.json", [](asymov::plan::PlanFile& p) {
    for (auto& a : p.actions) {
      if (a.kind == "goto" && !a.motions.empty()) {
        a.motions[0].waypoints.front().x += 1.0;  // the motion no longer starts where the robot is
        return;
      }
    }
  });
  auto v = run("validate " + path);
  EXPECT_EQ(v.code, asymov::kExitPlanInvalid) << v.output;
}

TEST_F(AsymovCli, ValidateRejectsAWrongGrasp) {
  ASSERT_EQ(plan_code_, asymov::kExitSolved) << plan_output_;
  auto path =
      broken("grasp.json", [](asymov::plan::PlanFile& p) { p.grasps.at(0).object_in_robot.x += 0.3; });
  auto v = run("validate " + path);
  EXPECT_EQ(v.code, asymov::kExitPlanInvalid) << v.output;
}

TEST_F(AsymovCli, SceneProblemMismatchIsAnInputError) {
  auto r = run("plan " + src("problems/b1/scene.yaml") + " " + src("problems/b1/domain.pddl") + " " +
               std::string(ASYMOV_TEST_DATA) + "/b1-unknown-robot.pddl -o " + (dir_ / "x.json").string() +
               " --quiet");
  EXPECT_EQ(r.code, asymov::kExitInputError) << r.output;
  EXPECT_NE(r.output.find("b1-unknown-robot.pddl"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("robot 'f3'"), std::string::npos) << r.output;
}

TEST_F(AsymovCli, MissingFileIsAnInputError) {
  auto r =
      run("plan /nonexistent.yaml " + src("problems/b1/domain.pddl") + " " + src("problems/b1/problem.pddl"));
  EXPECT_EQ(r.code, asymov::kExitInputError) << r.output;
}

TEST_F(AsymovCli, PddlSyntaxErrorNamesFileAndLine) {
  const auto bad = dir_ / "bad-problem.pddl";
  FILE* f = std::fopen(bad.c_str(), "w");
  ASSERT_NE(f, nullptr);
  std::fputs(
      "(define (problem p)\n  (:domain asymov-locked-door)\n  (:objects f1 - robot\n  (:init (on f1 "
      "nowhere))\n",
      f);
  std::fclose(f);
  auto r = run("plan " + src("problems/b5/scene.yaml") + " " + src("problems/b5/domain.pddl") + " " +
               bad.string() + " --quiet");
  EXPECT_EQ(r.code, asymov::kExitInputError) << r.output;
  EXPECT_NE(r.output.find("bad-problem.pddl:"), std::string::npos) << r.output;
}

}  // namespace

namespace {

// `asymov init` writes the basic problem of a scene; with the goal added on the command line the
// generated files plan B1 as the hand-written ones do.
TEST(AsymovInit, GeneratedBasicProblemPlansB1) {
  const auto dir =
      std::filesystem::temp_directory_path() / ("asymov_init_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string d = (dir / "domain.pddl").string(), p = (dir / "problem.pddl").string();
  auto r = run("init " + src("problems/b1/scene.yaml") + " --goal fb:goal -d " + d + " -p " + p);
  ASSERT_EQ(r.code, asymov::kExitSolved) << r.output;
  auto plan = run("plan " + src("problems/b1/scene.yaml") + " " + d + " " + p + " -o " +
                  (dir / "plan.json").string() + " --quiet --time-limit 120");
  EXPECT_EQ(plan.code, asymov::kExitSolved) << plan.output;
  auto v = run("validate " + (dir / "plan.json").string());
  EXPECT_EQ(v.code, asymov::kExitSolved) << v.output;
  std::filesystem::remove_all(dir);
}

TEST(AsymovInit, UnknownObjectIsAnInputError) {
  auto r =
      run("init " + src("problems/b1/scene.yaml") + " --goal nothing:goal -d /tmp/x.pddl -p /tmp/y.pddl");
  EXPECT_EQ(r.code, asymov::kExitInputError) << r.output;
  EXPECT_NE(r.output.find("no object 'nothing'"), std::string::npos) << r.output;
}

}  // namespace
