// The `plan` and `validate` sub-commands of asymov-task, and the solve routine shared with `bench`.
#pragma once

#include <cstdint>
#include <string>

#include "asymov/symbolic/search.h"

namespace asymov::task {

struct PlanOptions {
  std::string domain, problem, plan_file;
  std::string search = "ehc";
  double time_limit = 1800;
  std::size_t memory_limit_mb = 0;  // 0: 3/4 of the machine's physical memory
  double improve_seconds = 0;       // anytime weighted A* after the first plan (SearchOptions)
  bool print_plan = true;
};

// Outcome of one planner run (what `bench` tabulates).
struct SolveReport {
  int exit_code = 0;
  std::size_t facts = 0, static_facts = 0, actions = 0, bytes_per_state = 0;
  std::size_t length = 0;
  double cost = 0;
  std::uint64_t expansions = 0, evaluations = 0;
  double ground_seconds = 0, search_seconds = 0, total_seconds = 0;
  std::string message;
};

// Loads, searches, validates with the independent validator; prints the plan (stdout) and stats
// (stderr) when print_plan. Returns the process exit code (asymov/core/exit_codes.h).
SolveReport solve(const PlanOptions& options);
int runPlan(const PlanOptions& options);
// Exit 0 valid, 12 invalid, 20 when `time_limit` seconds pass first (quantifiers over many objects),
// 30 bad input.
int runValidate(const std::string& domain, const std::string& problem, const std::string& plan_file,
                double time_limit);

}  // namespace asymov::task
