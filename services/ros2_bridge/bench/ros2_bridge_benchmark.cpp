// ros2_bridge_benchmark: the CPU cost of turning a plan into ROS 2 messages (robot paths, plan
// markers, PlanResult with its plan JSON) and of their CDR serialisation, for plans of growing size.
// Run: build/bin/ros2_bridge_benchmark (not a ctest).
#include <asymov_msgs/msg/PlanResultPubSubTypes.h>
#include <benchmark/benchmark.h>
#include <visualization_msgs/msg/MarkerArrayPubSubTypes.h>

#include "asymov/ros2/messages.h"
#include "internal/dds_conversions.h"
#include "internal/markers.h"

namespace {

using namespace asymov;

// Two robots, each driving `waypoints` waypoints per goto, over 4 gotos.
plan::PlanFile syntheticPlan(int waypoints) {
  plan::PlanFile plan;
  for (const char* robot : {"f1", "f2"}) plan.bodies.push_back({robot, "robot", {}, {0, 0, 0}, {1, 1, 0}});
  double t = 0;
  for (int a = 0; a < 8; ++a) {
    plan::PlanAction action{a, "(goto ...)", "goto", t, t + 1, {}, "", ""};
    plan::BodyMotion motion{a % 2 == 0 ? "f1" : "f2", a % 2 == 0 ? "f1" : "f2", {}, {}};
    for (int i = 0; i < waypoints; ++i) {
      motion.waypoints.push_back({t + static_cast<double>(i) / waypoints, 0.01 * i, 0.02 * i, 0.001 * i});
    }
    action.motions.push_back(motion);
    plan.actions.push_back(action);
    t += 1;
  }
  return plan;
}

template <typename PubSubT>
std::uint32_t serializedSize(typename PubSubT::type& sample) {
  PubSubT type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(type.getSerializedSizeProvider(&sample)());
  type.serialize(&sample, &payload);
  return payload.length;
}

void BM_PlanMarkers(benchmark::State& state) {
  auto plan = syntheticPlan(static_cast<int>(state.range(0)));
  std::uint32_t bytes = 0;
  for (auto _ : state) {
    auto paths = ros2::robotPaths(plan);
    auto markers = ros2::internal::planMarkers(plan, paths);
    bytes = serializedSize<visualization_msgs::msg::MarkerArrayPubSubType>(markers);
    benchmark::DoNotOptimize(bytes);
  }
  state.counters["cdr_bytes"] = bytes;
}

void BM_PlanResult(benchmark::State& state) {
  auto plan = syntheticPlan(static_cast<int>(state.range(0)));
  std::uint32_t bytes = 0;
  for (auto _ : state) {
    auto result = ros2::internal::toDds(ros2::solvedResult("id", plan));
    bytes = serializedSize<asymov_msgs::msg::PlanResultPubSubType>(result);
    benchmark::DoNotOptimize(bytes);
  }
  state.counters["cdr_bytes"] = bytes;
}

BENCHMARK(BM_PlanMarkers)->Arg(50)->Arg(500)->Arg(5000)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_PlanResult)->Arg(50)->Arg(500)->Arg(5000)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
