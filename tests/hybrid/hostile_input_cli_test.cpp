// Hostile input given to the real binaries (issue 17): deep PDDL, huge scene numbers, deep or
// out-of-range plan JSON, grounding that outlasts --time-limit, bad --time-limit values. Each input is
// generated here; each must end in its documented exit code and message, never a crash or a hang.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "asymov/core/exit_codes.h"
#include "cli_run.h"

namespace {

namespace fs = std::filesystem;

using Run = asymov::testing::CliRun;
using asymov::testing::runBinary;
Run asymov(const std::string& args) { return runBinary(ASYMOV_BIN, args); }
Run asymovTask(const std::string& args) { return runBinary(ASYMOV_TASK_BIN, args); }

std::string src(const std::string& rel) { return std::string(ASYMOV_SOURCE_DIR) + "/" + rel; }

std::string readText(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string repeat(const std::string& s, std::size_t n) {
  std::string out;
  out.reserve(s.size() * n);
  for (std::size_t i = 0; i < n; ++i) out += s;
  return out;
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto pos = text.find(from);
  EXPECT_NE(pos, std::string::npos) << from;
  if (pos != std::string::npos) text.replace(pos, from.size(), to);
  return text;
}

class HostileInput : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = fs::temp_directory_path() / ("asymov_hostile_test_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  static void TearDownTestSuite() { fs::remove_all(dir_); }

  static std::string write(const std::string& name, const std::string& text) {
    const std::string path = (dir_ / name).string();
    std::ofstream(path) << text;
    return path;
  }
  // B5's problem with its goal wrapped in `depth` times `open` ... `)`.
  static std::string deepB5Problem(const std::string& open, std::size_t depth) {
    const std::string goal = "(on box1 p_goal_box1)";
    return write("deep-" + std::to_string(depth) + ".pddl",
                 replaced(readText(src("problems/b5/problem.pddl")), "(:goal " + goal,
                          "(:goal " + repeat(open, depth) + goal + repeat(")", depth)));
  }
  // An action of six parameters over ten objects: a million ground actions, tens of seconds.
  static std::string slowDomain() {
    return write(
        "slow-domain.pddl",
        "(define (domain slow)\n(:requirements :strips)\n(:predicates (p ?x) (q ?a ?b ?c ?d ?e ?f))\n"
        "(:action m :parameters (?a ?b ?c ?d ?e ?f) :precondition (and) :effect (q ?a ?b ?c ?d ?e "
        "?f)))\n");
  }
  static std::string slowProblem() {
    return write("slow-problem.pddl",
                 "(define (problem slow) (:domain slow) (:objects o0 o1 o2 o3 o4 o5 o6 o7 o8 o9)\n"
                 "(:init (p o0)) (:goal (p o1)))\n");
  }
  static std::string b5() {
    return src("problems/b5/scene.yaml") + " " + src("problems/b5/domain.pddl") + " " +
           src("problems/b5/problem.pddl");
  }

  static inline fs::path dir_;
};

TEST_F(HostileInput, PlanGoalNestedTenThousandNotsIsAnInputError) {
  const std::string problem = deepB5Problem("(not ", 10000);
  auto r = asymov("plan " + src("problems/b5/scene.yaml") + " " + src("problems/b5/domain.pddl") + " " +
                  problem + " --quiet -o " + (dir_ / "p.json").string());
  EXPECT_EQ(r.code, asymov::kExitInputError) << r.output.substr(0, 400);
  EXPECT_NE(r.output.find(problem + ":"), std::string::npos) << r.output.substr(0, 400);
  EXPECT_NE(r.output.find(": expressions nest deeper than 512 levels"), std::string::npos)
      << r.output.substr(0, 400);
}

TEST_F(HostileInput, TaskPlanGoalNestedTwentyThousandAndsIsAnInputError) {
  const std::string problem = deepB5Problem("(and ", 20000);
  auto r = asymovTask("plan " + src("problems/b5/domain.pddl") + " " + problem);
  EXPECT_EQ(r.code, asymov::kExitInputError) << r.output.substr(0, 400);
  EXPECT_NE(r.output.find("expressions nest deeper than 512 levels"), std::string::npos)
      << r.output.substr(0, 400);
}

TEST_F(HostileInput, PlanWallThickness1e155IsAnInputError) {
  const std::string scene = write("huge-wall.yaml", replaced(readText(src("problems/b5/scene.yaml")),
                                                             "wall_thickness: 0.2", "wall_thickness: 1e155"));
  auto r = asymov("plan " + scene + " " + src("problems/b5/domain.pddl") + " " +
                  src("problems/b5/problem.pddl") + " --quiet -o " + (dir_ / "p.json").string());
  EXPECT_EQ(r.code, asymov::kExitInputError) << r.output;
  EXPECT_NE(r.output.find(scene + ":7:"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("wall_thickness must be a finite number within ±1e6"), std::string::npos)
      << r.output;
}

TEST_F(HostileInput, ValidateOfAPlanNamingADeepProblemIsNotACrash) {
  const std::string plan = (dir_ / "b5.json").string();
  auto p = asymov("plan " + b5() + " --quiet -o " + plan + " --time-limit 120");
  ASSERT_EQ(p.code, asymov::kExitSolved) << p.output;
  const std::string deep = deepB5Problem("(not ", 10000);
  const std::string text = readText(plan);
  const std::string key = "\"problem_file\": ";
  const auto at = text.find(key);
  ASSERT_NE(at, std::string::npos) << text.substr(0, 400);
  const auto end = text.find('"', at + key.size() + 1);
  const std::string edited = text.substr(0, at + key.size()) + "\"" + deep + text.substr(end);
  auto v = asymov("validate " + write("names-deep.json", edited));
  EXPECT_EQ(v.code, asymov::kExitPlanInvalid) << v.output.substr(0, 400);
  EXPECT_NE(v.output.find("expressions nest deeper than 512 levels"), std::string::npos)
      << v.output.substr(0, 400);

  // The same plan with `statistics` nested 130,000 deep, then with a number beyond double range.
  const std::string deep_stats =
      replaced(text, "\"statistics\": {",
               "\"statistics\": {\"deep\": " + std::string(130000, '[') + std::string(130000, ']') + ",");
  v = asymov("validate " + write("deep-statistics.json", deep_stats));
  EXPECT_EQ(v.code, asymov::kExitInputError) << v.output.substr(0, 400);
  EXPECT_NE(v.output.find("arrays and objects nest deeper than 256 levels"), std::string::npos)
      << v.output.substr(0, 400);
  const std::string path =
      write("overflow.json", replaced(text, "\"statistics\": {", "\"statistics\": {\"big\": 1e309,"));
  v = asymov("validate " + path);
  EXPECT_EQ(v.code, asymov::kExitInputError) << v.output;
  EXPECT_NE(v.output.find(path + ":"), std::string::npos) << v.output;
  EXPECT_NE(v.output.find("number 1e309 is out of the range of a double"), std::string::npos) << v.output;
}

TEST_F(HostileInput, TaskPlanGroundingStopsAtTheTimeLimit) {
  auto r = asymovTask("plan " + slowDomain() + " " + slowProblem() + " --time-limit 1");
  EXPECT_EQ(r.code, asymov::kExitTimeLimit) << r.output;
  // Not a timing test: without the deadline this grounding runs for over a minute (71 s in Release).
  EXPECT_LT(r.seconds, 30.0) << r.output;
  EXPECT_NE(r.output.find("time limit reached while grounding"), std::string::npos) << r.output;
}

TEST_F(HostileInput, PlanGroundingStopsAtTheTimeLimit) {
  auto r = asymov("plan " + src("problems/b5/scene.yaml") + " " + slowDomain() + " " + slowProblem() +
                  " --quiet --time-limit 1 -o " + (dir_ / "p.json").string());
  EXPECT_EQ(r.code, asymov::kExitTimeLimit) << r.output;
  // Not a timing test: without the deadline this grounding runs for over a minute (71 s in Release).
  EXPECT_LT(r.seconds, 30.0) << r.output;
  EXPECT_NE(r.output.find("time limit reached while grounding"), std::string::npos) << r.output;
}

TEST_F(HostileInput, TaskValidateStopsAtTheTimeLimit) {
  // A one-step plan whose precondition quantifies over six variables of 40 objects: 4.1e9
  // assignments for the validator's simulator (it does not ground).
  std::string objects;
  for (int i = 0; i < 40; ++i) objects += " o" + std::to_string(i);
  const auto domain =
      write("quantified-domain.pddl",
            "(define (domain quantified)\n(:requirements :strips :quantified-preconditions "
            ":disjunctive-preconditions)\n(:predicates (p ?x) (done))\n(:action m :parameters () "
            ":precondition (forall (?a ?b ?c ?d ?e ?f) (or (p ?a) (not (p ?a)))) "
            ":effect (done)))\n");
  const auto problem =
      write("quantified-problem.pddl", "(define (problem quantified) (:domain quantified) (:objects" +
                                           objects + ")\n(:init (p o0)) (:goal (done)))\n");
  const auto plan = write("quantified.plan", "(m)\n");
  auto r = asymovTask("validate " + domain + " " + problem + " " + plan + " --time-limit 1");
  EXPECT_EQ(r.code, asymov::kExitTimeLimit) << r.output;
  // Not a timing test: without the deadline the check runs for many minutes.
  EXPECT_LT(r.seconds, 30.0) << r.output;
  EXPECT_NE(r.output.find("time limit reached while checking step 1 of 1"), std::string::npos) << r.output;
}

TEST_F(HostileInput, NonPositiveOrNanTimeLimitIsAnInputError) {
  for (const char* value : {"0", "-1", "nan", "soon"}) {
    auto r = asymovTask("plan " + src("problems/ipc/gripper/domain.pddl") + " " +
                        src("problems/ipc/gripper/prob01.pddl") + " --time-limit " + value);
    EXPECT_EQ(r.code, asymov::kExitInputError) << value << ": " << r.output;
    EXPECT_NE(r.output.find("--time-limit"), std::string::npos) << value << ": " << r.output;
    r = asymov("plan " + b5() + " --quiet --time-limit " + value);
    EXPECT_EQ(r.code, asymov::kExitInputError) << value << ": " << r.output;
    EXPECT_NE(r.output.find("--time-limit"), std::string::npos) << value << ": " << r.output;
  }
}

TEST_F(HostileInput, InfiniteOrHugeTimeLimitMeansNoLimit) {
  for (const char* value : {"inf", "1e10", "1e300"}) {
    auto r = asymovTask("plan " + src("problems/ipc/gripper/domain.pddl") + " " +
                        src("problems/ipc/gripper/prob01.pddl") + " --time-limit " + value);
    EXPECT_EQ(r.code, asymov::kExitSolved) << value << ": " << r.output;
  }
  auto r = asymov("plan " + b5() + " --quiet --time-limit inf -o " + (dir_ / "inf.json").string());
  EXPECT_EQ(r.code, asymov::kExitSolved) << r.output;
}

}  // namespace
