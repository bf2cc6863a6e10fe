// Benchmarks of the plan library: validator throughput (samples and shape-pair tests per second) on
// the hand-made room plan and on a long concurrent two-robot plan; JSON write+read; SVG rendering.
#include <benchmark/benchmark.h>

#include <filesystem>

#include "asymov/plan/plan.h"
#include "plan_fixture.h"

namespace asymov::plan {
namespace {

void BM_ValidateRoomPlan(benchmark::State& state) {
  const PlanFile plan = testing::makeRoomPlan();
  ValidationOptions o;
  o.check_symbolic = false;
  std::size_t samples = 0, pairs = 0;
  for (auto _ : state) {
    auto report = validatePlan(plan, o);
    if (!report.valid) state.SkipWithError("room plan not valid");
    samples += report.samples_checked;
    pairs += report.pair_checks;
  }
  state.counters["samples/s"] = benchmark::Counter(static_cast<double>(samples), benchmark::Counter::kIsRate);
  state.counters["pairs/s"] = benchmark::Counter(static_cast<double>(pairs), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_ValidateRoomPlan)->Unit(benchmark::kMillisecond);

void BM_ValidateWithSymbolic(benchmark::State& state) {
  const PlanFile plan = testing::makeRoomPlan(true);
  for (auto _ : state) {
    auto report = validatePlan(plan, {});
    benchmark::DoNotOptimize(report.valid);
  }
}
BENCHMARK(BM_ValidateWithSymbolic)->Unit(benchmark::kMillisecond);

void BM_ValidateConcurrentCrossing(benchmark::State& state) {
  const PlanFile plan = testing::makeCrossingPlan(false);
  ValidationOptions o;
  o.check_symbolic = false;
  std::size_t samples = 0;
  for (auto _ : state) samples += validatePlan(plan, o).samples_checked;
  state.counters["samples/s"] = benchmark::Counter(static_cast<double>(samples), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_ValidateConcurrentCrossing)->Unit(benchmark::kMillisecond);

void BM_JsonRoundTrip(benchmark::State& state) {
  const PlanFile plan = testing::makeRoomPlan(true);
  const std::string path = (std::filesystem::temp_directory_path() / "asymov_plan_benchmark.json").string();
  for (auto _ : state) {
    if (!writePlanJson(plan, path).isOk()) state.SkipWithError("write failed");
    Diagnostics diagnostics;
    auto back = readPlanJson(path, diagnostics);
    benchmark::DoNotOptimize(back.isOk());
  }
  std::filesystem::remove(path);
}
BENCHMARK(BM_JsonRoundTrip)->Unit(benchmark::kMicrosecond);

void BM_RenderSvg(benchmark::State& state) {
  const PlanFile plan = testing::makeRoomPlan(true);
  std::size_t bytes = 0;
  for (auto _ : state) bytes += renderPlanSvg(plan).size();
  state.SetBytesProcessed(static_cast<std::int64_t>(bytes));
}
BENCHMARK(BM_RenderSvg)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace asymov::plan

BENCHMARK_MAIN();
