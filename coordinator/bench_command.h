// `asymov bench`, `asymov bench-gen` and `asymov bench-octomap`: the TAMP benchmark suite
// (docs/benchmarks.md). `bench` runs every problem over seeds, each run a
// subprocess of `asymov plan --json-stats` killed at the time limit, and prints a table of figures.
#pragma once

#include <CLI/CLI.hpp>
#include <cstdint>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "bench_families.h"
#include "bench_gen.h"

namespace asymov::coordinator {

struct BenchOptions {
  int seeds = 20;
  std::uint64_t first_seed = 1;
  double time_limit = 60;
  double kill_grace = 5;  // seconds after the time limit before the child is killed
  // Names: b1, b1-carlike, b2, b3, b4, b5, b7, b6-K-M-R (a generated instance per seed),
  // b6-series (the six B6 sizes), or a folder holding scene.yaml, domain.pddl, problem.pddl.
  std::string problems = "b1,b1-carlike,b2,b3,b4,b5,b7";
  std::string problems_dir;            // default: the `problems` folder found above the cwd or the binary
  std::string work_dir;                // plans and logs; default: a fresh folder under /tmp
  std::string csv;                     // one row per run
  std::string svg;                     // B6 curve: planning time against size
  std::string asymov_exe;              // default: this executable
  std::vector<std::string> plan_args;  // extra arguments for `asymov plan` (ablations)
  // Runs every problem once per variant: the full planner, then each ablation of kAblations (rows
  // named "b1 --no-backprop" ...), on the same seeds.
  bool ablations = false;
  bool quiet = false;
  // --suite random: `instances` generated instances (randomSuiteSpec(suite_seed, i)), each planned once
  // (plan seed first_seed) and its plan re-checked by the validator against the written files; a
  // table per family. The instances go to `instances_dir` when set (to replay a failure), else into
  // the work dir.
  std::string suite;
  int instances = 20;
  std::uint64_t suite_seed = 1;
  std::string instances_dir;
};

// One `asymov plan` subprocess run.
struct BenchRun {
  std::string problem;
  std::uint64_t seed = 0;
  int exit_code = -1;   // the child's exit code; -1 when killed by a signal
  bool killed = false;  // killed at time limit + grace
  bool solved = false;  // exit 0 and a plan file that validates
  double wall_seconds = 0, planning_seconds = 0;
  double path_length = 0;  // sum over all motions of the robots' xy path lengths
  double makespan = 0;
  double actions = 0, roadmap_nodes = 0, back_propagations = 0, learning_actions = 0;
  // The first plan's figures, before the anytime improvement phase (statistics "improvement").
  double actions_before_improvement = 0, duration = 0, duration_before_improvement = 0;
  long peak_rss_kb = 0;  // ru_maxrss of the child (wait4)
  std::string note;      // e.g. "exact primitives: valid"
};

struct BenchRow {
  std::string problem;
  int solved = 0, total = 0;
  double median_time = 0, max_time = 0, actions = 0, path_length = 0, makespan = 0, roadmap_nodes = 0,
         back_propagations = 0, learning_actions = 0;
  long peak_rss_kb = 0;
};

// The ablations of `asymov bench --ablations` (flags of `asymov plan`), after the full planner.
inline const std::vector<std::string> kAblations = {
    "--no-backprop",          "--no-learning",         "--no-lazy",
    "--no-distance-tiebreak", "--no-blocker-subgoals", "--no-helpful-actions",
    "--no-shared-roadmaps",   "--no-portfolio"};

// Median over solved runs (figures) / over all (counts). Pure: used by the tests.
BenchRow summarize(const std::string& problem, const std::vector<BenchRun>& runs);
std::string formatTable(const std::vector<BenchRow>& rows);
// For B6 sizes differing only in boxes M: the exponent of M in the median time (log-log fit), per
// (robots, rooms). Empty without such sizes.
std::string formatGrowth(const std::vector<BenchRow>& rows);
// The B6 curve as an SVG plot (x: boxes M, y: median planning time), one point per size.
std::string renderScalingSvg(const std::vector<BenchRow>& rows, double time_limit);
// Sum of the xy lengths of every motion's waypoints in a plan JSON document.
double planPathLength(const nlohmann::json& plan);

// One row of the random suite's table: a family's instances.
struct SuiteRow {
  std::string family;
  int instances = 0, solved = 0;
  double median_time = 0, max_time = 0, median_actions = 0;  // over solved instances
  double median_actions_before = 0;                          // the first plans, before the improvement phase
  int improved = 0;  // solved instances whose improvement phase removed actions
};
std::vector<SuiteRow> summarizeSuite(const std::vector<std::pair<std::string, BenchRun>>& runs);
std::string formatSuiteTable(const std::vector<SuiteRow>& rows);

// Runs the suite; returns a process exit code (0 when every run was made, whatever it gave).
int runBench(const BenchOptions& options);

// Registers bench, bench-gen and bench-octomap on APP; after app.parse(), dispatch() returns the exit
// code of the subcommand that was given, or nullopt when none of them was.
class BenchCommands {
 public:
  std::optional<int> dispatch() const;

 private:
  friend std::unique_ptr<BenchCommands> addBenchCommands(CLI::App& app);
  CLI::App* bench_ = nullptr;
  CLI::App* gen_ = nullptr;
  CLI::App* octomap_ = nullptr;
  BenchOptions bench_options_;
  WarehouseSpec gen_spec_;
  FamilySpec family_spec_;
  CLI::Option* gen_rooms_ = nullptr;
  CLI::Option* gen_robots_ = nullptr;
  CLI::Option* gen_boxes_ = nullptr;
  std::string gen_dir_, octomap_scene_, octomap_out_;
  double octomap_resolution_ = 0.05;
};
std::unique_ptr<BenchCommands> addBenchCommands(CLI::App& app);

}  // namespace asymov::coordinator
