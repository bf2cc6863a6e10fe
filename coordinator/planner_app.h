// PlannerApp: the `asymov` command line — plan (the embedded default: coordinator search, roadmap
// and task services in one process; --distributed: sent to a running asymov-coordinator) and
// validate (the independent plan checker).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "asymov/hybrid/planning_pipeline.h"
#include "asymov/transport/transport_options.h"

namespace asymov::coordinator {

struct PlanCommandOptions {
  std::string scene, domain, problem, output = "plan.json", svg, html;
  std::uint64_t seed = 1;
  double time_limit = 60;
  double improve = -1;  // seconds of anytime improvement (< 0: automatic; hybrid::PlanningRequest::improve)
  bool no_portfolio = false;  // ablation: the team search only (hybrid::PortfolioSettings::enabled off)
  bool quiet = false, json_stats = false;
  bool trace = false;
  bool no_backprop = false, no_learning = false, no_lazy = false, no_blocker_hint = false,
       no_distance_tiebreak = false, no_blocker_subgoals = false, no_helpful_actions = false,
       no_shared_roadmaps = false;
  int initial_nodes = 150;
  int threads = 0;  // in-process heuristic threads; 0 = the machine's cores
  // --distributed: the request goes to a running asymov-coordinator over DDS.
  bool distributed = false;
  double wait_coordinator = 10;  // seconds to find a coordinator
  std::string coordinator_id;    // empty: the first live coordinator
  transport::TransportFlagValues transport;
};

struct InitCommandOptions {
  std::string scene, domain_out = "domain.pddl", problem_out = "problem.pddl";
  std::vector<std::string> goals;  // OBJECT:REGION
  std::vector<std::string> areas;  // ROBOT:REGION
};

// Threads of the in-process heuristic when none is asked for: the machine's cores.
int defaultThreads();
// Each returns a process exit code (asymov/core/exit_codes.h).
int runPlan(const PlanCommandOptions& options);
// Writes the plan (JSON, SVG) and prints what `asymov plan` prints; returns the exit code.
int reportPlanningResult(const PlanCommandOptions& options, const hybrid::PlanningResult& result);
// `asymov plan --distributed` (distributed_plan.cpp).
int runPlanDistributed(const PlanCommandOptions& options);
// `asymov validate PLAN [--scene S] [--domain D] [--problem P] [--self-contained]`.
struct ValidateCommandOptions {
  std::string plan_file;
  bool quiet = false;
  std::string scene, domain, problem;  // instead of the files the plan names
  bool self_contained = false;         // do not compare the plan's world with its scene and problem
};
int runValidate(const ValidateCommandOptions& options);
int runInit(const InitCommandOptions& options);
// `asymov view PLAN [-o plan.html] [--at T]...`: the HTML viewer; --at prints every body's pose at T
// (JSON, one line per T) from the plan's world timeline.
struct ViewCommandOptions {
  std::string plan_file, output;
  std::vector<double> at;
  bool quiet = false;
};
int runView(const ViewCommandOptions& options);

}  // namespace asymov::coordinator
