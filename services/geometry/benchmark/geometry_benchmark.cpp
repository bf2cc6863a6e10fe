// geometry_benchmark: configuration checks per second for F1 in the B1 scene through CollisionWorld,
// against a raw FCL loop over the same shapes (every F1 shape against every static obstacle shape,
// stopping at the first contact) on the same poses, and the ratio of the two costs (goal <= 1.3).
#include <benchmark/benchmark.h>

#include <cstdio>
#include <map>
#include <random>

#include "asymov/geometry/collision_world.h"
#include "asymov/geometry/fcl_shapes.h"
#include "asymov/geometry/octomap_builder.h"
#include "asymov/geometry/scene_loader.h"

namespace asymov::geometry {
namespace {

struct Fixture {
  Scene scene;
  std::shared_ptr<const CollisionWorld> world;
  std::vector<Pose2> poses;
  // Raw FCL: geometry and world transform of every static shape; geometry + local transform of F1's.
  std::vector<std::pair<std::shared_ptr<fcl::CollisionGeometryd>, fcl::Transform3d>> statics, robot;

  Fixture() {
    Diagnostics d;
    auto loaded = loadScene(std::string(ASYMOV_PROBLEMS_DIR) + "/b1/scene.yaml", d);
    if (!loaded.isOk()) {
      std::fprintf(stderr, "%s\n", d.toString().c_str());
      std::exit(1);
    }
    scene = *loaded;
    world = *CollisionWorld::create(scene);
    std::mt19937 rng(42);
    std::uniform_real_distribution<double> ux(scene.bounds.xmin, scene.bounds.xmax),
        uy(scene.bounds.ymin, scene.bounds.ymax), uyaw(-M_PI, M_PI);
    for (int i = 0; i < 4096; ++i) poses.push_back({ux(rng), uy(rng), uyaw(rng)});
    for (const auto& o : scene.obstacles) {
      if (!o.absent_when.empty()) continue;
      for (const auto& s : o.shapes) statics.emplace_back(*makeFclGeometry(s), offsetTransform(s.offset));
    }
    for (const auto& s : scene.robot("f1")->shapes)
      robot.emplace_back(*makeFclGeometry(s), offsetTransform(s.offset));
  }
};

Fixture& fixture() {
  static Fixture f;
  return f;
}

void BM_CollisionWorld_F1(benchmark::State& state) {
  auto& f = fixture();
  const BodyId f1 = f.world->robotBody("f1");
  std::size_t i = static_cast<std::size_t>(state.thread_index()) * 997, valid = 0;
  for (auto _ : state) {
    valid += f.world->isStaticValid(f1, f.poses[i++ % f.poses.size()]);
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["valid_fraction"] = benchmark::Counter(
      static_cast<double>(valid) / static_cast<double>(state.iterations()), benchmark::Counter::kAvgThreads);
}
BENCHMARK(BM_CollisionWorld_F1);
BENCHMARK(BM_CollisionWorld_F1)->Threads(2)->UseRealTime();

void BM_RawFcl_F1(benchmark::State& state) {
  auto& f = fixture();
  std::size_t i = 0, valid = 0;
  for (auto _ : state) {
    const fcl::Transform3d base = poseTransform(f.poses[i++ % f.poses.size()]);
    bool hit = false;
    for (const auto& [geometry, local] : f.robot) {
      const fcl::Transform3d tf = base * local;
      for (const auto& [other, other_tf] : f.statics) {
        fcl::CollisionRequestd request;
        fcl::CollisionResultd result;
        if (fcl::collide(geometry.get(), tf, other.get(), other_tf, request, result) > 0) {
          hit = true;
          break;
        }
      }
      if (hit) break;
    }
    valid += !hit;
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["valid_fraction"] = benchmark::Counter(
      static_cast<double>(valid) / static_cast<double>(state.iterations()), benchmark::Counter::kAvgThreads);
}
BENCHMARK(BM_RawFcl_F1);

// Raw FCL with the same broadphase as CollisionWorld: a DynamicAABBTree manager of the static shapes
// and one CollisionObject per F1 shape (what CollisionWorld wraps, minus bounds check and bookkeeping).
bool rawCallback(fcl::CollisionObjectd* o1, fcl::CollisionObjectd* o2, void* data) {
  auto* hit = static_cast<bool*>(data);
  fcl::CollisionRequestd request;
  fcl::CollisionResultd result;
  if (fcl::collide(o1, o2, request, result) > 0) *hit = true;
  return *hit;
}

void BM_RawFclManager_F1(benchmark::State& state) {
  auto& f = fixture();
  std::vector<std::unique_ptr<fcl::CollisionObjectd>> statics;
  std::vector<fcl::CollisionObjectd*> pointers;
  for (const auto& [geometry, tf] : f.statics) {
    statics.push_back(std::make_unique<fcl::CollisionObjectd>(geometry, tf));
    pointers.push_back(statics.back().get());
  }
  fcl::DynamicAABBTreeCollisionManagerd manager;
  manager.registerObjects(pointers);
  manager.setup();
  std::vector<std::unique_ptr<fcl::CollisionObjectd>> robot;
  for (const auto& part : f.robot) robot.push_back(std::make_unique<fcl::CollisionObjectd>(part.first));
  std::size_t i = 0, valid = 0;
  for (auto _ : state) {
    const fcl::Transform3d base = poseTransform(f.poses[i++ % f.poses.size()]);
    bool hit = false;
    for (std::size_t k = 0; k < robot.size() && !hit; ++k) {
      robot[k]->setTransform(base * f.robot[k].second);
      robot[k]->computeAABB();
      manager.collide(robot[k].get(), &hit, rawCallback);
    }
    valid += !hit;
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["valid_fraction"] = benchmark::Counter(
      static_cast<double>(valid) / static_cast<double>(state.iterations()), benchmark::Counter::kAvgThreads);
}
BENCHMARK(BM_RawFclManager_F1);

// B7-style: the same B1 obstacles as one 5 cm OctoMap (built in memory, written to a temp file).
void BM_CollisionWorld_F1OctoMap(benchmark::State& state) {
  auto& f = fixture();
  static std::shared_ptr<const CollisionWorld> world = [&] {
    auto tree = buildOctoMap(f.scene);
    const std::string file = "/tmp/asymov_geometry_benchmark_b7.bt";
    if (!tree.isOk() || !writeOctoMap(**tree, file).isOk()) std::exit(1);
    Scene mapped = f.scene;
    Shape map;
    map.kind = Shape::Kind::kOcTree;
    map.file = file;
    mapped.obstacles = {{"environment", {map}, ""}};
    auto created = CollisionWorld::create(mapped);
    std::remove(file.c_str());
    return *created;
  }();
  const BodyId f1 = world->robotBody("f1");
  std::size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(world->isStaticValid(f1, f.poses[i++ % f.poses.size()]));
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_CollisionWorld_F1OctoMap);

void BM_CollisionWorld_F1CarryingFb(benchmark::State& state) {
  auto& f = fixture();
  const BodyId body = f.world->composedBody("f1", "fb");
  std::size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(f.world->isStaticValid(body, f.poses[i++ % f.poses.size()]));
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_CollisionWorld_F1CarryingFb);

void BM_CollisionWorld_F2VsBb(benchmark::State& state) {
  auto& f = fixture();
  const BodyId f2 = f.world->robotBody("f2"), bb = f.world->objectBody("bb");
  const Pose2 bb_pose = f.scene.object("bb")->initial;
  std::size_t i = 0;
  for (auto _ : state) {
    Pose2 p = f.poses[i++ % f.poses.size()];
    p.x = bb_pose.x + (p.x - 10.0) * 0.3;  // near BB, so the narrow phase runs often
    p.y = bb_pose.y + (p.y - 5.0) * 0.6;
    benchmark::DoNotOptimize(f.world->collide(f2, p, bb, bb_pose, true));
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_CollisionWorld_F2VsBb);

void BM_CollisionWorld_F1Clearance(benchmark::State& state) {
  auto& f = fixture();
  const BodyId f1 = f.world->robotBody("f1");
  std::size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(f.world->staticClearance(f1, f.poses[i++ % f.poses.size()]));
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_CollisionWorld_F1Clearance);

// Console output plus the per-check times, to print the CollisionWorld / raw FCL ratio at the end.
class RatioReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const auto& run : runs) {
      if (run.run_type == Run::RT_Iteration && run.iterations > 0) {
        times_[run.benchmark_name()] = run.GetAdjustedCPUTime();
      }
    }
    ConsoleReporter::ReportRuns(runs);
  }
  double time(const std::string& name) const {
    auto it = times_.find(name);
    return it == times_.end() ? 0.0 : it->second;
  }

 private:
  std::map<std::string, double> times_;
};

}  // namespace
}  // namespace asymov::geometry

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  asymov::geometry::RatioReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  const double ours = reporter.time("BM_CollisionWorld_F1"), raw = reporter.time("BM_RawFcl_F1"),
               raw_manager = reporter.time("BM_RawFclManager_F1");
  if (ours > 0 && raw > 0) {
    std::printf(
        "\nF1 in B1 (CPU time): CollisionWorld %.0f checks/s, raw FCL pair loop %.0f checks/s, cost ratio "
        "%.2f "
        "(goal <= 1.3)\n",
        1e9 / ours, 1e9 / raw, ours / raw);
  }
  if (ours > 0 && raw_manager > 0) {
    std::printf(
        "F1 in B1 (CPU time): raw FCL broadphase manager %.0f checks/s, CollisionWorld / raw manager cost "
        "ratio %.2f\n",
        1e9 / raw_manager, ours / raw_manager);
  }
  benchmark::Shutdown();
  return 0;
}
