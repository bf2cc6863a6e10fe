// PlannerApp: loads scene + PDDL, binds them, runs the hybrid search, extracts, validates and writes
// the plan.
#include "planner_app.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>

#include <nlohmann/json.hpp>

#include "asymov/core/exit_codes.h"
#include "asymov/geometry/scene_loader.h"
#include "asymov/hybrid/basic_problem.h"
#include "asymov/hybrid/hybrid_search.h"
#include "asymov/hybrid/plan_builder.h"
#include "asymov/hybrid/plan_shortening.h"
#include "asymov/hybrid/team_schedule.h"
#include "asymov/plan/plan.h"
#include "asymov/symbolic/task.h"

namespace asymov::coordinator {

namespace {

int inputError(const Diagnostics& diagnostics, const Status& status) {
  std::cerr << diagnostics.toString();
  if (diagnostics.empty()) std::cerr << "error: " << status.toString() << "\n";
  return kExitInputError;
}

std::string absolute(const std::string& path) { return std::filesystem::absolute(path).lexically_normal().string(); }

}  // namespace

int runPlan(const PlanCommandOptions& o) {
  Diagnostics diagnostics;
  auto scene = geometry::loadScene(o.scene, diagnostics);
  if (!scene.isOk()) return inputError(diagnostics, scene.status());
  auto task = symbolic::loadTask(o.domain, o.problem, diagnostics);
  if (!task.isOk()) return inputError(diagnostics, task.status());
  auto world = geometry::CollisionWorld::create(*scene);
  if (!world.isOk()) return inputError(diagnostics, world.status());
  auto binding = hybrid::DomainBinding::create(**task, *scene, **world, o.problem, diagnostics);
  if (!binding.isOk()) return inputError(diagnostics, binding.status());

  hybrid::WorldSettings ws;
  ws.seed = o.seed;
  ws.initial_nodes = o.initial_nodes;
  hybrid::WorldModel model(*scene, *world, *task, *binding, ws);
  hybrid::SearchSettings ss;
  ss.back_propagation = !o.no_backprop;
  ss.learning = !o.no_learning;
  ss.least_commitment = !o.no_lazy;
  ss.blocker_hint = !o.no_blocker_hint;
  ss.trace = o.trace;
  ss.distance_tiebreak = !o.no_distance_tiebreak;
  auto progress = [&](const hybrid::SearchStats& s, std::size_t frontier) {
    if (o.quiet) return;
    std::fprintf(stderr,
                 "[%6.2fs] expanded %llu  frontier %zu  roadmap nodes %zu  best h %.1f  back-propagations %llu  "
                 "learning %llu\n",
                 s.seconds, static_cast<unsigned long long>(s.expansions), frontier, s.roadmap_nodes, s.best_h,
                 static_cast<unsigned long long>(s.back_propagations),
                 static_cast<unsigned long long>(s.learning_actions));
  };
  auto outcome = hybrid::hybridSearch(model, ss, Deadline::in(std::chrono::duration<double>(o.time_limit)), progress);
  if (!outcome.status.isOk()) {
    std::cerr << "no plan: " << outcome.status.toString() << "\n";
    switch (outcome.status.code()) {
      case StatusCode::kNotFound: return kExitUnsolvable;
      case StatusCode::kFailedPrecondition: return kExitGeometricFailure;
      case StatusCode::kDeadlineExceeded:
      case StatusCode::kCancelled: return kExitTimeLimit;
      default: return kExitInternalError;
    }
  }
  const std::size_t found = outcome.steps.size();
  const int removed = hybrid::shortenPlan(model, outcome, Deadline::in(std::chrono::seconds(10)));
  hybrid::PlanInputs inputs{absolute(o.scene), absolute(o.domain), absolute(o.problem), o.seed};
  plan::PlanFile plan = hybrid::buildPlan(model, outcome, inputs);
  // Team coordination: robots whose actions do not interfere move at the same time. The concurrent
  // schedule is kept only if the independent validator accepts it (bodies moving together).
  const double sequential = plan.makespan();
  const auto schedule = hybrid::scheduleTeam(model, plan);
  plan::PlanFile coordinated = plan;
  hybrid::applySchedule(schedule, coordinated);
  auto report = plan::validatePlan(coordinated);
  if (report.valid) {
    plan = std::move(coordinated);
  } else {
    std::cerr << "warning: the concurrent schedule did not validate, keeping the sequential one:\n"
              << report.toString() << "\n";
    // Every plan written has passed the independent checker first.
    report = plan::validatePlan(plan);
  }
  plan.statistics["sequential_duration"] = sequential;
  plan.statistics["makespan"] = plan.makespan();
  plan.statistics["validated"] = report.valid;
  plan.statistics["actions_found"] = found;
  plan.statistics["actions_removed_by_shortening"] = removed;
  plan.statistics["validation_samples"] = report.samples_checked;
  if (!report.valid) {
    std::cerr << "internal error: the plan found does not pass the independent validator:\n" << report.toString() << "\n";
    return kExitInternalError;
  }
  if (auto st = plan::writePlanJson(plan, o.output); !st.isOk()) {
    std::cerr << "error: " << st.toString() << "\n";
    return kExitInputError;
  }
  if (!o.svg.empty()) {
    if (auto st = plan::writePlanSvg(plan, o.svg); !st.isOk()) {
      std::cerr << "error: " << st.toString() << "\n";
      return kExitInputError;
    }
  }
  if (!o.quiet) {
    std::cout << plan.ipc_plan << "; actions = " << plan.actions.size() << "\n; makespan = " << plan.makespan()
              << " s (sequential " << sequential << " s)\n";
    std::cout << "; plan written to " << o.output << (o.svg.empty() ? "" : ", picture to " + o.svg) << "\n";
  }
  if (o.json_stats) std::cout << plan.statistics.dump() << "\n";
  return kExitSolved;
}

int runValidate(const std::string& plan_file, bool quiet) {
  Diagnostics diagnostics;
  auto plan = plan::readPlanJson(plan_file, diagnostics);
  if (!plan.isOk()) return inputError(diagnostics, plan.status());
  auto report = plan::validatePlan(*plan);
  if (!quiet) std::cout << report.toString() << "\n";
  return report.valid ? kExitSolved : kExitPlanInvalid;
}

int runInit(const InitCommandOptions& o) {
  Diagnostics diagnostics;
  auto scene = geometry::loadScene(o.scene, diagnostics);
  if (!scene.isOk()) return inputError(diagnostics, scene.status());
  hybrid::BasicProblemRequest request;
  auto split = [](const std::string& text, const char* option, std::vector<std::pair<std::string, std::string>>& out) {
    const auto colon = text.find(':');
    if (colon == std::string::npos || colon == 0 || colon + 1 == text.size()) {
      std::cerr << "error: " << option << " expects NAME:REGION, got '" << text << "'\n";
      return false;
    }
    out.emplace_back(text.substr(0, colon), text.substr(colon + 1));
    return true;
  };
  for (const auto& g : o.goals) {
    if (!split(g, "--goal", request.goals)) return kExitInputError;
  }
  for (const auto& a : o.areas) {
    if (!split(a, "--area", request.areas)) return kExitInputError;
  }
  auto basic = hybrid::makeBasicProblem(*scene, request);
  if (!basic.isOk()) return inputError(diagnostics, basic.status());
  for (const auto& [path, text] : {std::pair{o.domain_out, basic->domain}, std::pair{o.problem_out, basic->problem}}) {
    std::ofstream out(path);
    out << text;
    if (!out) {
      std::cerr << "error: cannot write " << path << "\n";
      return kExitInputError;
    }
  }
  std::cout << "wrote " << o.domain_out << " and " << o.problem_out << "\n";
  return kExitSolved;
}

}  // namespace asymov::coordinator
