// plan / validate sub-commands.
#include "plan_command.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "asymov/core/exit_codes.h"
#include "asymov/core/process_memory.h"
#include "asymov/symbolic/task.h"
#include "asymov/symbolic/validator.h"

namespace asymov::task {
namespace {

std::string formatCost(double c) {
  if (std::floor(c) == c && std::fabs(c) < 1e15) return std::to_string(static_cast<long long>(c));
  std::ostringstream s;
  s << c;
  return s.str();
}

// Exit code of a task that did not load: bad input, the time limit or a size bound of grounding.
int exitCodeOfLoad(const Status& status) {
  switch (status.code()) {
    case StatusCode::kDeadlineExceeded:
    case StatusCode::kCancelled:
      return kExitTimeLimit;
    case StatusCode::kResourceExhausted:
      return kExitMemoryLimit;
    default:
      return kExitInputError;
  }
}

}  // namespace

SolveReport solve(const PlanOptions& options) {
  using symbolic::SearchOptions;
  SolveReport rep;
  auto t0 = Clock::now();
  auto algorithm = symbolic::parseAlgorithm(options.search);
  if (!algorithm.isOk()) {
    rep.exit_code = kExitInputError;
    rep.message = algorithm.status().message();
    std::fprintf(stderr, "error: %s\n", rep.message.c_str());
    return rep;
  }
  Deadline deadline = Deadline::in(std::chrono::duration<double>(options.time_limit));
  Diagnostics diagnostics;
  auto task = symbolic::loadTask(options.domain, options.problem, diagnostics, deadline);
  if (!task.isOk()) {
    rep.exit_code = exitCodeOfLoad(task.status());
    rep.message = diagnostics.empty() ? task.status().message() : diagnostics.items()[0].toString();
    std::fprintf(stderr, "%s", diagnostics.toString().c_str());
    std::fprintf(stderr, "error: %s\n", task.status().message().c_str());
    return rep;
  }
  const auto& t = **task;
  rep.facts = t.numFacts();
  rep.static_facts = t.staticFacts().size();
  rep.actions = t.numActions();
  rep.bytes_per_state = t.bytesPerState();
  rep.ground_seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  if (options.print_plan)
    std::fprintf(
        stderr,
        "; task %s/%s: %zu facts, %zu static facts, %zu actions, %zu bytes/state, grounded in %.3f s\n",
        t.domainName().c_str(), t.problemName().c_str(), rep.facts, rep.static_facts, rep.actions,
        rep.bytes_per_state, rep.ground_seconds);
  SearchOptions so;
  so.algorithm = *algorithm;
  so.improve_seconds = options.improve_seconds;
  so.memory_limit_mb = options.memory_limit_mb > 0 ? options.memory_limit_mb : physicalMegabytes() / 4 * 3;
  auto result = symbolic::search(*task, so, deadline);
  rep.expansions = result.expansions;
  rep.evaluations = result.evaluations;
  rep.search_seconds = result.seconds;
  auto printStats = [&]() {
    if (!options.print_plan) return;
    std::fprintf(
        stderr,
        "; search %s%s: %llu expansions, %llu evaluations, %.0f evaluations/s, %zu states, %.3f s search, "
        "%.3f s total\n",
        options.search.c_str(), result.used_fallback ? " (EHC failed, GBFS fallback)" : "",
        static_cast<unsigned long long>(result.expansions),
        static_cast<unsigned long long>(result.evaluations),
        result.seconds > 0 ? static_cast<double>(result.evaluations) / result.seconds : 0.0,
        result.states_stored, result.seconds, std::chrono::duration<double>(Clock::now() - t0).count());
    if (result.improve_iterations > 0) {
      std::string costs;
      for (double c : result.improvements) costs += (costs.empty() ? "" : " -> ") + formatCost(c);
      std::fprintf(stderr, "; improved: cost %s (%d weighted A* runs%s)\n", costs.c_str(),
                   result.improve_iterations, result.improve_complete ? ", w = 1 found nothing better" : "");
    }
  };
  if (!result.status.isOk()) {
    printStats();
    rep.message = result.status.toString();
    if (options.print_plan) std::fprintf(stderr, "; %s\n", rep.message.c_str());
    switch (result.status.code()) {
      case StatusCode::kNotFound:
        rep.exit_code = kExitUnsolvable;
        break;
      case StatusCode::kResourceExhausted:
        rep.exit_code = kExitMemoryLimit;
        break;
      case StatusCode::kDeadlineExceeded:
      case StatusCode::kCancelled:
        rep.exit_code = kExitTimeLimit;
        break;
      case StatusCode::kInvalidArgument:
        rep.exit_code = kExitInputError;
        break;
      default:
        rep.exit_code = kExitInternalError;
    }
    rep.total_seconds = std::chrono::duration<double>(Clock::now() - t0).count();
    return rep;
  }
  std::vector<std::string> steps;
  for (auto a : result.plan) {
    const auto& act = t.actions()[static_cast<std::size_t>(a)];
    if (!act.internal) steps.push_back(act.toString());
  }
  // Every printed plan passes the independent validator first.
  Diagnostics vdiag;
  auto check = symbolic::validatePlan(options.domain, options.problem, steps, vdiag);
  rep.length = steps.size();
  rep.cost = check.cost;
  rep.total_seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  if (!check.valid) {
    rep.exit_code = kExitInternalError;
    rep.message = "internal error: the plan found fails validation: " + check.message;
    std::fprintf(stderr, "%s%s\n", vdiag.toString().c_str(), rep.message.c_str());
    return rep;
  }
  printStats();
  std::string text;
  for (const auto& s : steps) text += s + "\n";
  // With a numeric metric the validator's cost is the plan's length; the metric line follows.
  text += "; cost = " + formatCost(check.cost) +
          (check.has_metric      ? " (steps)"
           : t.usesActionCosts() ? " (general cost)"
                                 : " (unit cost)") +
          "\n";
  if (check.has_metric) text += "; metric " + check.metric + " = " + formatCost(check.metric_value) + "\n";
  if (options.print_plan) std::fputs(text.c_str(), stdout);
  if (!options.plan_file.empty()) {
    std::ofstream out(options.plan_file);
    out << text;
    if (!out) {
      std::fprintf(stderr, "error: cannot write plan file %s\n", options.plan_file.c_str());
      rep.exit_code = kExitInputError;
      return rep;
    }
  }
  rep.exit_code = kExitSolved;
  rep.message = "solved";
  return rep;
}

int runPlan(const PlanOptions& options) { return solve(options).exit_code; }

int runValidate(const std::string& domain, const std::string& problem, const std::string& plan_file,
                double time_limit) {
  const Deadline deadline = Deadline::in(std::chrono::duration<double>(time_limit));
  Diagnostics diagnostics;
  auto steps = symbolic::parsePlanFile(plan_file, diagnostics);
  if (!steps.isOk()) {
    std::fprintf(stderr, "%s", diagnostics.toString().c_str());
    return kExitInputError;
  }
  auto r = symbolic::validatePlan(domain, problem, *steps, diagnostics, deadline);
  if (!diagnostics.empty()) {
    std::fprintf(stderr, "%s", diagnostics.toString().c_str());
    return kExitInputError;
  }
  if (r.timed_out) {
    std::fprintf(stderr, "time limit (%g s): %s\n", time_limit, r.message.c_str());
    return kExitTimeLimit;
  }
  if (!r.valid) {
    std::printf("plan invalid: %s\n", r.message.c_str());
    return kExitPlanInvalid;
  }
  std::printf("plan valid: %zu steps, cost = %s", steps->size(), formatCost(r.cost).c_str());
  if (r.has_metric) std::printf(", metric %s = %s", r.metric.c_str(), formatCost(r.metric_value).c_str());
  std::printf("\n");
  return kExitSolved;
}

}  // namespace asymov::task
