// roadmap_benchmark: growth rate (nodes/s, edges/s, memory per node) of asymov roadmaps for F1 and F2
// in the B1 scene (holonomic and car-like), next to OMPL's own PRM with the same validity checker
// (CollisionWorld::isStaticValid) and the same edge resolution, in the same run. Not a test.
#include <benchmark/benchmark.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/ReedsSheppStateSpace.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/util/Console.h>

#include <chrono>
#include <climits>
#include <iostream>
#include <memory>

#include "asymov/geometry/collision_world.h"
#include "asymov/geometry/scene_loader.h"
#include "asymov/roadmap/roadmap.h"

namespace {

using namespace asymov;
namespace ob = ompl::base;

constexpr double kGrowSeconds = 1.5;

struct B1 {
  geometry::Scene scene;
  std::shared_ptr<const geometry::CollisionWorld> world;
  std::string error;
};

const B1& b1(bool car_like) {
  static B1 cache[2];
  B1& b = cache[car_like ? 1 : 0];
  if (!b.world && b.error.empty()) {
    const std::string file =
        std::string(ASYMOV_PROBLEMS_DIR) + (car_like ? "/b1/scene-carlike.yaml" : "/b1/scene.yaml");
    Diagnostics diagnostics;
    auto scene = geometry::loadScene(file, diagnostics);
    if (!scene.isOk()) {
      b.error = file + ": " + scene.status().toString() + "\n" + diagnostics.toString();
      return b;
    }
    b.scene = *scene;
    auto world = geometry::CollisionWorld::create(b.scene);
    if (!world.isOk()) {
      b.error = world.status().toString();
      return b;
    }
    b.world = *world;
  }
  return b;
}

roadmap::RoadmapSettings settingsFor(const geometry::Scene& scene, const std::string& robot) {
  roadmap::RoadmapSettings s;
  const auto* model = scene.robot(robot);
  s.steering = model->steering;
  s.turning_radius = model->turning_radius > 0 ? model->turning_radius : 1.0;
  return s;
}

void asymovGrowth(benchmark::State& state, const std::string& robot, bool car_like, double cycle_factor) {
  const B1& b = b1(car_like);
  if (!b.world) {
    state.SkipWithError(b.error.c_str());
    return;
  }
  const geometry::BodyId body = b.world->robotBody(robot);
  double nodes = 0, edges = 0, samples = 0, seconds = 0, bytes = 0, components = 0;
  for (auto _ : state) {
    auto settings = settingsFor(b.scene, robot);
    settings.cycle_factor = cycle_factor;
    settings.max_consecutive_failures = INT_MAX;  // grow for the whole time budget
    roadmap::Roadmap rm(b.world, body, roadmap::RoadmapType::kTransit, settings);
    const auto t0 = std::chrono::steady_clock::now();
    rm.extend(INT_MAX, Deadline::in(std::chrono::duration<double>(kGrowSeconds)));
    seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    nodes += static_cast<double>(rm.numNodes());
    edges += static_cast<double>(rm.numEdges());
    samples += static_cast<double>(rm.samplesDrawn());
    bytes += static_cast<double>(rm.memoryBytes());
    components += rm.numComponents();
  }
  const double runs = static_cast<double>(state.iterations());
  state.counters["nodes"] = nodes / runs;
  state.counters["edges"] = edges / runs;
  state.counters["components"] = components / runs;
  state.counters["nodes/s"] = nodes / seconds;
  state.counters["edges/s"] = edges / seconds;
  state.counters["samples/s"] = samples / seconds;
  state.counters["bytes/node"] = nodes > 0 ? bytes / nodes : 0;
}

void omplPrmGrowth(benchmark::State& state, const std::string& robot, bool car_like) {
  const B1& b = b1(car_like);
  if (!b.world) {
    state.SkipWithError(b.error.c_str());
    return;
  }
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  const geometry::BodyId body = b.world->robotBody(robot);
  const auto settings = settingsFor(b.scene, robot);
  double nodes = 0, edges = 0, seconds = 0;
  for (auto _ : state) {
    std::shared_ptr<ob::SE2StateSpace> space;
    if (car_like)
      space = std::make_shared<ob::ReedsSheppStateSpace>(settings.turning_radius);
    else
      space = std::make_shared<ob::SE2StateSpace>();
    ob::RealVectorBounds bounds(2);
    const auto& wb = b.world->bounds();
    bounds.setLow(0, wb.xmin);
    bounds.setHigh(0, wb.xmax);
    bounds.setLow(1, wb.ymin);
    bounds.setHigh(1, wb.ymax);
    space->setBounds(bounds);
    auto si = std::make_shared<ob::SpaceInformation>(space);
    const geometry::CollisionWorld* world = b.world.get();
    si->setStateValidityChecker([world, body](const ob::State* s) {
      const auto* se2 = s->as<ob::SE2StateSpace::StateType>();
      return world->isStaticValid(body, {se2->getX(), se2->getY(), se2->getYaw()});
    });
    si->setStateValidityCheckingResolution(settings.resolution / space->getMaximumExtent());
    si->setup();
    auto pdef = std::make_shared<ob::ProblemDefinition>(si);
    const auto* model = b.scene.robot(robot);
    ob::ScopedState<ob::SE2StateSpace> start(space);
    start->setXY(model->initial.x, model->initial.y);
    start->setYaw(model->initial.yaw);
    pdef->setStartAndGoalStates(start, start);
    ompl::geometric::PRM prm(si);
    prm.setMaxNearestNeighbors(static_cast<unsigned>(settings.max_neighbours));
    prm.setProblemDefinition(pdef);
    prm.setup();
    const auto t0 = std::chrono::steady_clock::now();
    prm.growRoadmap(kGrowSeconds);
    seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    nodes += static_cast<double>(prm.milestoneCount());
    edges += static_cast<double>(prm.edgeCount());
  }
  const double runs = static_cast<double>(state.iterations());
  state.counters["nodes"] = nodes / runs;
  state.counters["edges"] = edges / runs;
  state.counters["nodes/s"] = nodes / seconds;
  state.counters["edges/s"] = edges / seconds;
}

BENCHMARK_CAPTURE(asymovGrowth, F1_holonomic_visibility, std::string("f1"), false, 2.0)
    ->Iterations(1)
    ->Unit(benchmark::kSecond);
BENCHMARK_CAPTURE(asymovGrowth, F2_holonomic_visibility, std::string("f2"), false, 2.0)
    ->Iterations(1)
    ->Unit(benchmark::kSecond);
BENCHMARK_CAPTURE(asymovGrowth, F1_holonomic_dense, std::string("f1"), false, 1.2)
    ->Iterations(1)
    ->Unit(benchmark::kSecond);
BENCHMARK_CAPTURE(asymovGrowth, F2_holonomic_dense, std::string("f2"), false, 1.2)
    ->Iterations(1)
    ->Unit(benchmark::kSecond);
BENCHMARK_CAPTURE(omplPrmGrowth, F1_holonomic, std::string("f1"), false)
    ->Iterations(1)
    ->Unit(benchmark::kSecond);
BENCHMARK_CAPTURE(omplPrmGrowth, F2_holonomic, std::string("f2"), false)
    ->Iterations(1)
    ->Unit(benchmark::kSecond);
BENCHMARK_CAPTURE(asymovGrowth, F1_carlike_visibility, std::string("f1"), true, 2.0)
    ->Iterations(1)
    ->Unit(benchmark::kSecond);
BENCHMARK_CAPTURE(asymovGrowth, F2_carlike_visibility, std::string("f2"), true, 2.0)
    ->Iterations(1)
    ->Unit(benchmark::kSecond);
BENCHMARK_CAPTURE(omplPrmGrowth, F1_carlike, std::string("f1"), true)
    ->Iterations(1)
    ->Unit(benchmark::kSecond);
BENCHMARK_CAPTURE(omplPrmGrowth, F2_carlike, std::string("f2"), true)
    ->Iterations(1)
    ->Unit(benchmark::kSecond);

}  // namespace

BENCHMARK_MAIN();
