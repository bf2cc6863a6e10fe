// Generated families (bench-gen --family): every family is reproducible for two seeds and differs
// between them; the written files load (scene loader, PDDL loader + grounding) with the goals of the
// family; every mirrored/rotated variant stays within the scene bounds and keeps its distances; one
// small instance per family is planned end to end by `asymov plan` and its plan accepted by
// `asymov validate`; bad options are input errors; the random suite's specs cover every family.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "asymov/core/diagnostics.h"
#include "asymov/geometry/scene_loader.h"
#include "asymov/symbolic/task.h"
#include "bench_command.h"
#include "bench_families.h"
#include "bench_test_files.h"

namespace asymov::coordinator {
namespace {

using bench_test::run;
using bench_test::slurp;
using bench_test::tempDir;

FamilySpec spec(const std::string& family, std::uint64_t seed) {
  FamilySpec s;
  s.family = family;
  s.seed = seed;
  return s;
}

TEST(FamilyGen, EveryFamilyIsReproducibleForTwoSeeds) {
  for (const auto& family : kFamilies) {
    for (std::uint64_t seed : {3u, 11u}) {
      auto a = generateFamily(spec(family, seed));
      auto b = generateFamily(spec(family, seed));
      ASSERT_TRUE(a.isOk()) << family << ": " << a.status().toString();
      ASSERT_TRUE(b.isOk());
      EXPECT_EQ(a->scene_yaml, b->scene_yaml) << family;
      EXPECT_EQ(a->domain, b->domain) << family;
      EXPECT_EQ(a->problem, b->problem) << family;
    }
    auto a = generateFamily(spec(family, 3));
    auto c = generateFamily(spec(family, 11));
    ASSERT_TRUE(a.isOk() && c.isOk());
    EXPECT_NE(a->scene_yaml, c->scene_yaml) << family;
  }
}

TEST(FamilyGen, WrittenFilesLoadWithTheirGoals) {
  for (const auto& family : kFamilies) {
    for (std::uint64_t seed : {3u, 11u}) {
      auto instance = generateFamily(spec(family, seed));
      ASSERT_TRUE(instance.isOk()) << instance.status().toString();
      const std::string dir = tempDir(family + std::to_string(seed));
      ASSERT_TRUE(writeInstance(*instance, dir).isOk());
      EXPECT_EQ(slurp(dir + "/scene.yaml"), instance->scene_yaml);
      Diagnostics diagnostics;
      auto scene = geometry::loadScene(dir + "/scene.yaml", diagnostics);
      ASSERT_TRUE(scene.isOk()) << family << " " << seed << ": " << diagnostics.toString();
      auto task = symbolic::loadTask(dir + "/domain.pddl", dir + "/problem.pddl", diagnostics);
      ASSERT_TRUE(task.isOk()) << family << " " << seed << ": " << diagnostics.toString();
      // One (on OBJECT p_REGION_OBJECT) goal per goal region entry of the problem text.
      std::size_t goals = 0;
      for (auto p = instance->problem.find("(on "); p != std::string::npos;
           p = instance->problem.find("(on ", p + 1))
        goals += instance->problem.find(" p_goal", p) < instance->problem.find(')', p) ? 1 : 0;
      EXPECT_GE(goals, 1u) << family;
      EXPECT_EQ((*task)->goalFacts().size(), goals) << family << " " << seed;
      EXPECT_GE(scene->robots.size(), 1u);
      EXPECT_EQ(scene->grasps.size(), scene->robots.size() * scene->objects.size()) << family;
      std::filesystem::remove_all(dir);
    }
  }
}

TEST(FamilyGen, FamilyShapes) {
  FamilySpec s = spec("crate-wall", 5);
  s.columns = 3, s.rows = 4, s.payloads = 2, s.robots = 2, s.orientation = 0;
  auto wall = generateFamily(s);
  ASSERT_TRUE(wall.isOk()) << wall.status().toString();
  Diagnostics d;
  auto scene = geometry::loadSceneFromString(wall->scene_yaml, "wall.yaml", d);
  ASSERT_TRUE(scene.isOk()) << d.toString();
  EXPECT_EQ(scene->objects.size(), 2u + 3 * 4);  // payloads + crates
  EXPECT_DOUBLE_EQ(scene->robots[0].shapes[0].size_y, 0.8);
  EXPECT_DOUBLE_EQ(scene->robots[1].shapes[0].size_y, 1.3);
  for (const auto& r : scene->robots) EXPECT_LT(r.initial.x, 4.5);  // robots start west of the wall
  EXPECT_NE(scene->obstacle("wall-top"), nullptr);                  // 4 rows do not reach the north wall
  s.rows = 6;
  auto full = generateFamily(s);
  ASSERT_TRUE(full.isOk());
  EXPECT_EQ(full->scene_yaml.find("wall-top"), std::string::npos);

  FamilySpec r = spec("relay", 2);
  r.rooms = 3, r.robots = 2, r.payloads = 1, r.orientation = 0, r.steering = "carlike";
  auto relay = generateFamily(r);
  ASSERT_TRUE(relay.isOk()) << relay.status().toString();
  auto rs = geometry::loadSceneFromString(relay->scene_yaml, "relay.yaml", d);
  ASSERT_TRUE(rs.isOk()) << d.toString();
  for (const auto& robot : rs->robots) {
    EXPECT_EQ(robot.steering, geometry::Steering::kReedsShepp);
    EXPECT_DOUBLE_EQ(robot.turning_radius, 1.0);
  }
  EXPECT_NE(rs->obstacle("wall-1"), nullptr);
  EXPECT_NE(rs->obstacle("wall-2"), nullptr);

  FamilySpec c = spec("clutter", 4);
  c.boxes = 5, c.payloads = 3, c.robots = 1, c.steering = "holonomic";
  auto clutter = generateFamily(c);
  ASSERT_TRUE(clutter.isOk()) << clutter.status().toString();
  auto cs = geometry::loadSceneFromString(clutter->scene_yaml, "clutter.yaml", d);
  ASSERT_TRUE(cs.isOk()) << d.toString();
  EXPECT_EQ(cs->objects.size(), 8u);
  EXPECT_EQ(cs->regions.size(), 3u);
  EXPECT_EQ(cs->robots[0].steering, geometry::Steering::kHolonomic);
}

// With one robot, every leg of a relay is one its model passes: no beam for F1 (2.2 m tall), no
// 1.1 m opening for F2 (1.3 m wide); with two robots or more, some seeds need a hand-over.
TEST(FamilyGen, RelayLegsFitTheirCarriers) {
  int handovers = 0, beams = 0, narrows = 0;
  for (std::uint64_t seed = 1; seed <= 30; ++seed) {
    FamilySpec s = spec("relay", seed);
    s.rooms = 3, s.robots = 1, s.orientation = 0;
    auto one = generateFamily(s);
    ASSERT_TRUE(one.isOk()) << one.status().toString();
    Diagnostics d;
    auto scene = geometry::loadSceneFromString(one->scene_yaml, "relay.yaml", d);
    ASSERT_TRUE(scene.isOk()) << d.toString();
    const bool f1 = scene->robots[0].shapes[0].size_y == 0.8;
    bool beam = false, narrow = false;
    for (const auto& o : scene->obstacles) {
      beam = beam || o.name.rfind("beam", 0) == 0;
      // A wall split by a 1.1 m opening: two consecutive pieces 1.1 m apart along y.
      for (std::size_t i = 1; i < o.shapes.size(); ++i) {
        const auto& a = o.shapes[i - 1];
        const auto& b = o.shapes[i];
        const double gap = std::abs(b.offset.y - a.offset.y) - (a.size_y + b.size_y) / 2;
        if (a.size_x < 0.3 && std::abs(gap - 1.1) < 1e-6) narrow = true;
      }
    }
    beams += beam ? 1 : 0;
    narrows += narrow ? 1 : 0;
    EXPECT_FALSE(f1 && beam) << "seed " << seed << ": F1 alone cannot pass a beam";
    EXPECT_FALSE(!f1 && narrow) << "seed " << seed << ": F2 alone cannot pass a 1.1 m opening";
    EXPECT_EQ(one->scene_yaml.find("hand-over needed"), std::string::npos) << seed;
    s.robots = 3;
    auto three = generateFamily(s);
    ASSERT_TRUE(three.isOk());
    handovers += three->scene_yaml.find("hand-over needed") != std::string::npos ? 1 : 0;
  }
  EXPECT_GT(handovers, 0);
  EXPECT_GT(beams, 0);  // the checks above saw both kinds of leg
  EXPECT_GT(narrows, 0);
}

// Every orientation keeps every body, obstacle and region inside the bounds, and keeps the distance
// from each object to each region (a rigid motion).
TEST(FamilyGen, MirroredAndRotatedVariantsStayWithinBounds) {
  for (const std::string family : {"crate-wall", "relay", "clutter"}) {
    std::vector<std::vector<double>> reference;
    std::set<std::string> texts;
    for (int code = 0; code < 16; ++code) {
      FamilySpec s = spec(family, 9);
      s.orientation = code;
      auto instance = generateFamily(s);
      ASSERT_TRUE(instance.isOk()) << family << " " << code << ": " << instance.status().toString();
      texts.insert(instance->scene_yaml);
      Diagnostics d;
      auto scene = geometry::loadSceneFromString(instance->scene_yaml, "turned.yaml", d);
      ASSERT_TRUE(scene.isOk()) << family << " " << code << ": " << d.toString();
      const auto& b = scene->bounds;
      const double eps = 1e-6;
      auto inside = [&](double x, double y) {
        return x >= b.xmin - eps && x <= b.xmax + eps && y >= b.ymin - eps && y <= b.ymax + eps;
      };
      for (const auto& r : scene->robots)
        EXPECT_TRUE(inside(r.initial.x, r.initial.y)) << family << code << r.name;
      for (const auto& o : scene->objects)
        EXPECT_TRUE(inside(o.initial.x, o.initial.y)) << family << code << o.name;
      for (const auto& g : scene->regions) {
        EXPECT_TRUE(inside(g.xmin, g.ymin) && inside(g.xmax, g.ymax)) << family << code << g.name;
      }
      for (const auto& obstacle : scene->obstacles) {
        for (const auto& shape : obstacle.shapes) {
          const double hx = shape.size_x / 2, hy = shape.size_y / 2;
          EXPECT_TRUE(inside(shape.offset.x - hx, shape.offset.y - hy) &&
                      inside(shape.offset.x + hx, shape.offset.y + hy))
              << family << code << obstacle.name;
        }
      }
      std::vector<double> distances;
      for (const auto& o : scene->objects) {
        for (const auto& g : scene->regions) {
          distances.push_back(
              std::hypot(o.initial.x - (g.xmin + g.xmax) / 2, o.initial.y - (g.ymin + g.ymax) / 2));
        }
      }
      if (code == 0) {
        reference.push_back(distances);
      } else {
        ASSERT_EQ(distances.size(), reference[0].size());
        for (std::size_t i = 0; i < distances.size(); ++i)
          EXPECT_NEAR(distances[i], reference[0][i], 2e-3) << family << " orientation " << code;
      }
    }
    EXPECT_EQ(texts.size(), 16u) << family << ": every orientation gives another scene";
  }
}

TEST(FamilyGen, RefusesBadOptions) {
  EXPECT_FALSE(generateFamily(spec("nosuch", 1)).isOk());
  FamilySpec s = spec("crate-wall", 1);
  s.columns = 5;
  EXPECT_FALSE(generateFamily(s).isOk());
  s = spec("relay", 1);
  s.rooms = 1;
  EXPECT_FALSE(generateFamily(s).isOk());
  s = spec("clutter", 1);
  s.steering = "diagonal";
  EXPECT_FALSE(generateFamily(s).isOk());
  s = spec("clutter", 1);
  s.orientation = 16;
  EXPECT_FALSE(generateFamily(s).isOk());
}

TEST(FamilySuite, SpecsCoverEveryFamilyAndTheTableCountsPerFamily) {
  std::set<std::string> families;
  for (int i = 0; i < 8; ++i) families.insert(randomSuiteSpec(1, i).family);
  EXPECT_EQ(families.size(), kFamilies.size());
  EXPECT_NE(randomSuiteSpec(1, 0).seed, randomSuiteSpec(2, 0).seed);
  std::vector<std::pair<std::string, BenchRun>> runs(3);
  runs[0].first = runs[1].first = "relay";
  runs[2].first = "clutter";
  runs[0].second.solved = true;
  runs[0].second.planning_seconds = 4;
  runs[0].second.actions = 12;
  const auto rows = summarizeSuite(runs);
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].family, "relay");
  EXPECT_EQ(rows[0].instances, 2);
  EXPECT_EQ(rows[0].solved, 1);
  EXPECT_DOUBLE_EQ(rows[0].median_time, 4);
  EXPECT_DOUBLE_EQ(rows[0].median_actions, 12);
  EXPECT_EQ(rows[1].solved, 0);
  EXPECT_NE(formatSuiteTable(rows).find("relay"), std::string::npos);
}

TEST(FamilyGenCli, ReproducibleFilesAndInputErrors) {
  const std::string a = tempDir("cli-a"), b = tempDir("cli-b");
  const std::string gen = std::string(ASYMOV_BIN) + " bench-gen --family relay --seed 4 --rooms 2 -o ";
  ASSERT_EQ(run(gen + a + " > /dev/null"), 0);
  ASSERT_EQ(run(gen + b + " > /dev/null"), 0);
  for (const char* f : {"/scene.yaml", "/domain.pddl", "/problem.pddl"}) {
    EXPECT_FALSE(slurp(a + f).empty()) << f;
    EXPECT_EQ(slurp(a + f), slurp(b + f)) << f;
  }
  const std::string bin = std::string(ASYMOV_BIN);
  EXPECT_EQ(run(bin + " bench-gen --family nosuch -o " + a + " 2> /dev/null"), 30);
  EXPECT_EQ(run(bin + " bench-gen --family crate-wall --rows 7 -o " + a + " 2> /dev/null"), 30);
  EXPECT_EQ(run(bin + " bench-gen --family relay --rooms 0 -o " + a + " 2> /dev/null"), 30);
  EXPECT_EQ(run(bin + " bench-gen --columns 2 -o " + a + " 2> /dev/null"), 30);  // needs --family
  EXPECT_EQ(run(bin + " bench --suite nosuch 2> /dev/null"), 30);
  std::filesystem::remove_all(a);
  std::filesystem::remove_all(b);
}

// A car-like F1 whose Reeds-Shepp way in to the forks-under pose crosses the payload it is to take:
// only the payload blocks its approach. Moving the payload cannot help, a denser roadmap can: the
// failure is diagnosed as the roadmap's (learning grows it) and F1 takes the payload within seconds.
// Before, the approach was "blocked by payload1" and F1 never grasped it (the search ended after
// 22 s with exit 11, having only tried F2).
TEST(FamilyPlansCli, CarLikeApproachBlockedOnlyByItsObjectGrowsTheRoadmap) {
  const std::string dir = tempDir("carlike-approach");
  ASSERT_EQ(
      run(std::string(ASYMOV_BIN) +
          " bench-gen --family relay --seed 1000028 --rooms 2 --payloads 1 --robots 2 --steering carlike "
          "--orientation 14 -o " +
          dir + " > /dev/null"),
      0);
  const std::string files = dir + "/scene.yaml " + dir + "/domain.pddl " + dir + "/problem.pddl";
  run(std::string(ASYMOV_BIN) + " plan " + files + " -o " + dir +
      "/plan.json --seed 1 --time-limit 10 --trace > " + dir + "/trace.log 2>&1");
  const std::string trace = slurp(dir + "/trace.log");
  EXPECT_NE(
      trace.find(
          "(grasp r1 payload1 r1-payload1 p_ti_ta_payload1_r1 p_init_payload1 p_ti_ta_r1-payload1) -> ok"),
      std::string::npos)
      << trace.substr(0, 4000);
  EXPECT_EQ(trace.find("blocked on its way to p_ti_ta_payload1_r1 blockers: payload1"), std::string::npos);
  std::filesystem::remove_all(dir);
}

// One small instance per family through `asymov plan`, its plan through `asymov validate`.
struct Small {
  const char* family;
  int columns, rows, payloads, robots, rooms, boxes;
};

class FamilyPlans : public ::testing::TestWithParam<Small> {};

TEST_P(FamilyPlans, SmallInstanceIsPlannedAndItsPlanValidates) {
  const Small& p = GetParam();
  FamilySpec s = spec(p.family, 1);
  s.columns = p.columns, s.rows = p.rows, s.payloads = p.payloads, s.robots = p.robots, s.rooms = p.rooms,
  s.boxes = p.boxes, s.steering = "holonomic";
  auto instance = generateFamily(s);
  ASSERT_TRUE(instance.isOk()) << instance.status().toString();
  const std::string dir = tempDir(std::string("plan-") + p.family);
  ASSERT_TRUE(writeInstance(*instance, dir).isOk());
  const std::string files = dir + "/scene.yaml " + dir + "/domain.pddl " + dir + "/problem.pddl";
  const int rc = run(std::string(ASYMOV_BIN) + " plan " + files + " -o " + dir +
                     "/plan.json --seed 1 --time-limit 25 --quiet > " + dir + "/plan.log 2>&1");
  ASSERT_EQ(rc, 0) << p.family << ": " << slurp(dir + "/plan.log");
  const int valid = run(std::string(ASYMOV_BIN) + " validate " + dir + "/plan.json --scene " + dir +
                        "/scene.yaml --domain " + dir + "/domain.pddl --problem " + dir + "/problem.pddl > " +
                        dir + "/validate.log 2>&1");
  EXPECT_EQ(valid, 0) << slurp(dir + "/validate.log");
  std::filesystem::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(Families, FamilyPlans,
                         ::testing::Values(Small{"crate-wall", 1, 1, 1, 1, 0, 0},
                                           Small{"relay", 0, 0, 1, 1, 2, 0},
                                           Small{"clutter", 0, 0, 1, 1, 0, 1},
                                           Small{"warehouse", 0, 0, 0, 1, 1, 1}),
                         [](const auto& info) {
                           std::string n = info.param.family;
                           n.erase(std::remove(n.begin(), n.end(), '-'), n.end());
                           return n;
                         });

}  // namespace
}  // namespace asymov::coordinator
