// The planning pipeline: files -> bound problem -> hybrid search -> shortening -> extraction ->
// team schedule -> independent validation.
#include "asymov/hybrid/planning_pipeline.h"

#include <filesystem>

#include "asymov/core/diagnostics.h"
#include "asymov/core/exit_codes.h"
#include "asymov/geometry/scene_loader.h"
#include "asymov/hybrid/goal_reachability.h"
#include "asymov/hybrid/plan_builder.h"
#include "asymov/hybrid/plan_shortening.h"
#include "asymov/hybrid/robot_portfolio.h"
#include "asymov/hybrid/team_schedule.h"
#include "asymov/plan/plan.h"
#include "asymov/symbolic/task.h"

namespace asymov::hybrid {

namespace {

PlanningResult inputError(const Diagnostics& diagnostics, const Status& status) {
  PlanningResult r;
  r.exit_code = kExitInputError;
  r.status = status;
  r.diagnostics = diagnostics.toString();
  if (diagnostics.empty()) r.diagnostics = "error: " + status.toString() + "\n";
  return r;
}

std::string absolute(const std::string& path) {
  return std::filesystem::absolute(path).lexically_normal().string();
}

int exitCodeOf(const Status& status) {
  switch (status.code()) {
    case StatusCode::kNotFound:
      return kExitUnsolvable;
    case StatusCode::kFailedPrecondition:
      return kExitGeometricFailure;
    case StatusCode::kDeadlineExceeded:
    case StatusCode::kCancelled:
      return kExitTimeLimit;
    case StatusCode::kResourceExhausted:
      return kExitMemoryLimit;
    case StatusCode::kInvalidArgument:
      return kExitInputError;
    default:
      return kExitInternalError;
  }
}

}  // namespace

PlanningResult runPlanningPipeline(const PlanningRequest& request, const ProgressFn& progress) {
  // The time limit covers grounding as well as the search.
  const Deadline deadline = Deadline::in(std::chrono::duration<double>(request.time_limit), request.cancel);
  Diagnostics diagnostics;
  auto scene = geometry::loadScene(request.scene_file, diagnostics);
  if (!scene.isOk()) return inputError(diagnostics, scene.status());
  auto task = symbolic::loadTask(request.domain_file, request.problem_file, diagnostics, deadline);
  if (!task.isOk()) {
    if (task.status().code() == StatusCode::kInvalidArgument) return inputError(diagnostics, task.status());
    PlanningResult r;
    r.status = task.status();
    r.exit_code = exitCodeOf(task.status());
    return r;
  }
  auto world = geometry::CollisionWorld::create(*scene);
  if (!world.isOk()) return inputError(diagnostics, world.status());
  auto binding = DomainBinding::create(**task, *scene, **world, request.problem_file, diagnostics);
  if (!binding.isOk()) return inputError(diagnostics, binding.status());

  // Goals no sequence of actions can reach (an object walled off from its goal region) are said
  // before the search, with the obstacles in the way.
  if (Status reachable =
          checkGoalRegionsReachable(*scene, **task, **binding, Deadline::in(std::chrono::seconds(5)));
      !reachable.isOk()) {
    PlanningResult r;
    r.status = reachable;
    r.exit_code = exitCodeOf(reachable);
    return r;
  }
  WorldModel model(*scene, *world, *task, *binding, request.world, request.roadmaps);
  model.prefetchRoadmaps();
  PlanningResult result;
  SearchSettings search = request.search;
  if (request.heuristic) {
    if (auto service = request.heuristic(**task)) search.heuristic = std::move(service);
  }
  PortfolioOutcome searched = searchWithRobotPortfolio(model, search, request.portfolio, deadline, progress);
  SearchOutcome outcome = std::move(searched.outcome);
  result.stats = outcome.stats;
  if (!outcome.status.isOk()) {
    result.status = outcome.status;
    result.exit_code = exitCodeOf(outcome.status);
    return result;
  }
  PlanInputs inputs{absolute(request.scene_file), absolute(request.domain_file),
                    absolute(request.problem_file), request.world.seed};
  // Post-processing (freeing robots, shortening) is kept only when the independent validator
  // accepts its plan; else the plan as the search found it.
  struct Finished {
    SearchOutcome outcome;
    plan::PlanFile plan;
    std::size_t found = 0;
    int removed = 0, freed = 0;
    bool shortening_rejected = false;
    bool validated = false;  // the validator already accepted `plan`
  };
  auto finish = [&](SearchOutcome found_outcome) {
    Finished f;
    f.found = found_outcome.steps.size();
    f.outcome = found_outcome;
    const Deadline post_processing = Deadline::in(std::chrono::seconds(10));
    f.freed = freeRobotsAtEnd(model, f.outcome, post_processing);
    f.removed = shortenPlan(model, f.outcome, post_processing);
    f.plan = buildPlan(model, f.outcome, inputs);
    if (f.removed != 0 || f.freed != 0) f.validated = plan::validatePlan(f.plan).valid;
    if ((f.removed != 0 || f.freed != 0) && !f.validated) {
      f.shortening_rejected = true;
      f.removed = 0;
      f.outcome = std::move(found_outcome);
      f.plan = buildPlan(model, f.outcome, inputs);
    }
    return f;
  };
  Finished best = finish(std::move(outcome));
  const std::size_t first_actions = best.plan.actions.size();
  const double first_duration = best.plan.makespan();
  // Anytime improvement: restarts that may only find shorter plans.
  int improve_rounds = 0, improvements = 0;
  double improve_seconds = 0;
  const double left = deadline.secondsLeft();
  const double improve = request.improve >= 0 ? std::min(request.improve, left) : 0.25 * left;
  if (improve > 0 && best.plan.actions.size() > 1) {
    const auto improve_start = std::chrono::steady_clock::now();
    const Deadline improving = deadline.within(std::chrono::duration<double>(improve));
    for (double w : {3.0, 2.0, 1.0}) {
      if (improving.expired() || best.plan.actions.size() <= 1) break;
      SearchSettings restart = search;
      restart.depth_weight = 1;
      restart.h_weight = w;
      restart.learning = false;  // the roadmaps the first search grew, as they are
      restart.max_depth = static_cast<int>(best.plan.actions.size()) - 1;
      restart.max_expansions = std::max<std::uint64_t>(50, result.stats.expansions);
      ++improve_rounds;
      auto again = hybridSearch(model, restart, improving, {});
      if (!again.status.isOk()) continue;  // no shorter plan within the budget
      again.stats = result.stats;          // the plan's search statistics stay the first search's
      Finished candidate = finish(std::move(again));
      const bool better = candidate.plan.actions.size() < best.plan.actions.size() ||
                          (candidate.plan.actions.size() == best.plan.actions.size() &&
                           candidate.plan.makespan() < best.plan.makespan() - 1e-6);
      if (!better || (!candidate.validated && !plan::validatePlan(candidate.plan).valid)) continue;
      best = std::move(candidate);
      ++improvements;
    }
    improve_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - improve_start).count();
  }
  outcome = std::move(best.outcome);
  plan::PlanFile plan = std::move(best.plan);
  const std::size_t found = best.found;
  const int removed = best.removed;
  const int freed = best.freed;
  const bool shortening_rejected = best.shortening_rejected;
  // Team coordination: robots whose actions do not interfere move at the same time. The concurrent
  // schedule is kept only if the independent validator accepts it (bodies moving together).
  // First with interfering motions offset in time, then (if the validator refuses that) with them
  // waiting for each other, then sequential.
  const double sequential = plan.makespan();
  plan::ValidationReport report;
  std::string schedule_kind = "sequential";
  int overlaps = 0;
  std::string overlap_refused;  // why the validator refused the overlapping schedule (statistics)
  const auto scheduling = Deadline::in(std::chrono::seconds(5));
  const TeamSchedule schedules[] = {scheduleTeam(model, plan, {true, scheduling}),
                                    scheduleTeam(model, plan, {false, scheduling})};
  for (const auto& schedule : schedules) {
    const bool overlap = &schedule == &schedules[0];
    if (overlap && schedule.overlaps == 0) continue;  // the same as without
    plan::PlanFile coordinated = plan;
    applySchedule(schedule, coordinated);
    report = plan::validatePlan(coordinated);
    if (report.valid) {
      plan = std::move(coordinated);
      schedule_kind = overlap ? "overlapping" : "waiting";
      overlaps = schedule.overlaps;
      break;
    }
    (overlap ? overlap_refused : result.schedule_warning) = report.toString();
  }
  // Every plan handed out has passed the independent checker first.
  if (schedule_kind == "sequential") report = plan::validatePlan(plan);
  plan.statistics["heuristic"] = search.heuristic ? search.heuristic->describe() : std::string("in process");
  plan.statistics["threads"] = search.heuristic ? 1 : std::max(1, search.threads);
  plan.statistics["sequential_duration"] = sequential;
  plan.statistics["makespan"] = plan.makespan();
  plan.statistics["schedule"] = schedule_kind;
  plan.statistics["schedule_overlaps"] = overlaps;
  plan.statistics["makespan_without_overlaps"] = schedules[1].makespan;
  if (!overlap_refused.empty()) plan.statistics["overlapping_schedule_refused"] = overlap_refused;
  plan.statistics["validated"] = report.valid;
  plan.statistics["actions_found"] = found;
  plan.statistics["actions_removed_by_shortening"] = removed;
  plan.statistics["shortening_rejected"] = shortening_rejected;
  plan.statistics["robots_freed_at_end"] = shortening_rejected ? 0 : freed;
  plan.statistics["validation_samples"] = report.samples_checked;
  plan.statistics["portfolio"] = searched.how;
  // planning_seconds: the search, the improvement phase included; first_plan_seconds: to the first plan.
  plan.statistics["first_plan_seconds"] = result.stats.seconds;
  plan.statistics["planning_seconds"] = result.stats.seconds + improve_seconds;
  plan.statistics["improvement"] = {{"rounds", improve_rounds},
                                    {"improvements", improvements},
                                    {"seconds", improve_seconds},
                                    {"actions_before", first_actions},
                                    {"sequential_duration_before", first_duration}};
  result.sequential_duration = sequential;
  if (!report.valid) {
    result.exit_code = kExitInternalError;
    result.status =
        internalError("the plan found does not pass the independent validator:\n" + report.toString());
    return result;
  }
  if (request.extra_validation) {
    if (Status extra = request.extra_validation(plan, plan.statistics); !extra.isOk()) {
      result.exit_code = kExitInternalError;
      result.status = internalError("the plan was rejected by the further validation: " + extra.toString());
      return result;
    }
  }
  result.exit_code = kExitSolved;
  result.plan = std::move(plan);
  return result;
}

}  // namespace asymov::hybrid
