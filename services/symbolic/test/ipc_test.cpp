// IPC benchmark problems: every problem parses and grounds; a fast subset per domain is solved by
// each search and every plan passes the independent validator. (asymov-task bench runs them all.)
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include "asymov/symbolic/search.h"
#include "asymov/symbolic/validator.h"
#include "test_util.h"

namespace asymov::symbolic {
namespace {

namespace fs = std::filesystem;
const std::string kIpc = std::string(ASYMOV_PROBLEMS_DIR) + "/ipc";

std::string domainFor(const fs::path& problem) {
  fs::path specific = problem.parent_path() / (problem.stem().string() + "-domain.pddl");
  return fs::exists(specific) ? specific.string() : (problem.parent_path() / "domain.pddl").string();
}

TEST(Ipc, EveryProblemParsesAndGrounds) {
  int problems = 0;
  for (const auto& dir : fs::directory_iterator(kIpc)) {
    if (!dir.is_directory()) continue;
    for (const auto& f : fs::directory_iterator(dir.path())) {
      if (f.path().extension() != ".pddl" || f.path().filename().string().find("domain") != std::string::npos)
        continue;
      Diagnostics d;
      auto t = loadTask(domainFor(f.path()), f.path().string(), d);
      ASSERT_TRUE(t.isOk()) << f.path() << "\n" << d.toString();
      EXPECT_GT((*t)->numActions(), 0u) << f.path();
      EXPECT_FALSE((*t)->isGoal((*t)->initialState())) << f.path();
      ++problems;
    }
  }
  EXPECT_GE(problems, 40);
}

struct Case {
  const char* dir;
  const char* problem;
  SearchOptions::Algorithm algorithm;
};

class IpcSolve : public ::testing::TestWithParam<Case> {};

TEST_P(IpcSolve, SolvesAndValidates) {
  const Case& c = GetParam();
  fs::path problem = fs::path(kIpc) / c.dir / c.problem;
  std::string domain = domainFor(problem);
  Diagnostics d;
  auto t = loadTask(domain, problem.string(), d);
  ASSERT_TRUE(t.isOk()) << d.toString();
  SearchOptions o;
  o.algorithm = c.algorithm;
  auto r = search(*t, o, Deadline::in(std::chrono::seconds(60)));
  ASSERT_TRUE(r.status.isOk()) << r.status.toString();
  EXPECT_TRUE(testing::simulates(**t, r.plan));
  std::vector<std::string> steps;
  for (auto a : r.plan) steps.push_back((*t)->actions()[static_cast<std::size_t>(a)].toString());
  auto v = validatePlan(domain, problem.string(), steps, d);
  EXPECT_TRUE(v.valid) << v.message;
  EXPECT_DOUBLE_EQ(v.cost, r.cost);
}

using A = SearchOptions::Algorithm;
INSTANTIATE_TEST_SUITE_P(
    Domains, IpcSolve,
    ::testing::Values(
        Case{"blocks", "probBLOCKS-6-0.pddl", A::kEhc}, Case{"blocks", "probBLOCKS-10-0.pddl", A::kWAstar},
        Case{"briefcaseworld", "pfile5.pddl", A::kEhc}, Case{"briefcaseworld", "pfile8.pddl", A::kGbfs},
        Case{"depot", "pfile7.pddl", A::kEhc}, Case{"depot", "pfile10.pddl", A::kGbfs},
        Case{"elevators-sat08-strips", "p05.pddl", A::kEhc},
        Case{"elevators-sat08-strips", "p01.pddl", A::kWAstar}, Case{"gripper", "prob10.pddl", A::kEhc},
        Case{"gripper", "prob05.pddl", A::kWAstar}, Case{"logistics00", "problogistics-12-0.pddl", A::kEhc},
        Case{"logistics00", "problogistics-4-0.pddl", A::kWAstar},
        Case{"miconic-simpleadl", "s15-0.pddl", A::kEhc}, Case{"miconic-simpleadl", "s5-0.pddl", A::kGbfs},
        Case{"rovers", "p10.pddl", A::kEhc}, Case{"rovers", "p01.pddl", A::kWAstar},
        Case{"satellite", "p10-pfile10.pddl", A::kEhc}, Case{"satellite", "p01-pfile1.pddl", A::kGbfs},
        // LAMA's first search on one problem of every domain (conditional effects and costs included).
        Case{"blocks", "probBLOCKS-14-0.pddl", A::kLama}, Case{"briefcaseworld", "pfile8.pddl", A::kLama},
        Case{"depot", "pfile10.pddl", A::kLama}, Case{"elevators-sat08-strips", "p10.pddl", A::kLama},
        Case{"gripper", "prob20.pddl", A::kLama}, Case{"logistics00", "problogistics-30-0.pddl", A::kLama},
        Case{"miconic-simpleadl", "s20-0.pddl", A::kLama}, Case{"rovers", "p20.pddl", A::kLama},
        Case{"satellite", "p15-pfile15.pddl", A::kLama}),
    [](const ::testing::TestParamInfo<Case>& info) {
      std::string n =
          std::string(info.param.dir) + "_" + info.param.problem + "_" + std::to_string(info.index);
      for (auto& ch : n)
        if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
      return n;
    });

}  // namespace
}  // namespace asymov::symbolic

namespace asymov::symbolic {
namespace {

// LAMA's anytime phase: gripper prob05's first lama plan (45 steps) is improved by restarting
// weighted A* down to 35 (the optimum), and the phase ends on its own when w = 1 finds nothing
// better, long before its budget.
TEST(IpcImprove, RestartingWeightedAStarLowersTheCostAndEndsOnItsOwn) {
  fs::path problem = fs::path(kIpc) / "gripper" / "prob05.pddl";
  Diagnostics d;
  auto t = loadTask(domainFor(problem), problem.string(), d);
  ASSERT_TRUE(t.isOk()) << d.toString();
  SearchOptions o;
  o.algorithm = SearchOptions::Algorithm::kLama;
  auto first = search(*t, o, Deadline::in(std::chrono::seconds(60)));
  ASSERT_TRUE(first.status.isOk());
  EXPECT_TRUE(first.improvements.empty());
  o.improve_seconds = 300;
  auto r = search(*t, o, Deadline::in(std::chrono::seconds(600)));
  ASSERT_TRUE(r.status.isOk()) << r.status.toString();
  ASSERT_GE(r.improvements.size(), 2u);
  EXPECT_EQ(r.improvements.front(), first.cost);
  EXPECT_EQ(r.improvements.back(), r.cost);
  EXPECT_TRUE(std::is_sorted(r.improvements.rbegin(), r.improvements.rend()));
  EXPECT_LT(r.cost, first.cost);
  EXPECT_EQ(r.cost, 35);
  EXPECT_TRUE(r.improve_complete);  // ended by w = 1 exhausting its pruned space, not by the budget
  std::vector<std::string> steps;
  for (ActionId a : r.plan) steps.push_back((*t)->actions()[static_cast<std::size_t>(a)].toString());
  auto v = validatePlan(domainFor(problem), problem.string(), steps, d);
  EXPECT_TRUE(v.valid) << v.message;
  EXPECT_EQ(v.cost, 35);
}

}  // namespace
}  // namespace asymov::symbolic
