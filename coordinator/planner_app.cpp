// PlannerApp: loads scene + PDDL, binds them, runs the hybrid search, extracts, validates and writes
// the plan.
#include "planner_app.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <thread>

#include "asymov/core/exit_codes.h"
#include "asymov/geometry/scene_loader.h"
#include "asymov/hybrid/basic_problem.h"
#include "asymov/hybrid/planning_pipeline.h"
#include "asymov/plan/plan.h"
#include "asymov/symbolic/task.h"

namespace asymov::coordinator {

namespace {

int inputError(const Diagnostics& diagnostics, const Status& status) {
  std::cerr << diagnostics.toString();
  if (diagnostics.empty()) std::cerr << "error: " << status.toString() << "\n";
  return kExitInputError;
}

}  // namespace

int defaultThreads() { return static_cast<int>(std::max(1U, std::thread::hardware_concurrency())); }

int runPlan(const PlanCommandOptions& o) {
  if (o.distributed) return runPlanDistributed(o);
  hybrid::PlanningRequest request;
  request.scene_file = o.scene;
  request.domain_file = o.domain;
  request.problem_file = o.problem;
  request.time_limit = o.time_limit;
  request.improve = o.improve;
  request.portfolio.enabled = !o.no_portfolio;
  request.world.seed = o.seed;
  request.world.initial_nodes = o.initial_nodes;
  request.search.back_propagation = !o.no_backprop;
  request.search.learning = !o.no_learning;
  request.search.least_commitment = !o.no_lazy;
  request.search.blocker_hint = !o.no_blocker_hint;
  request.search.trace = o.trace;
  request.search.distance_tiebreak = !o.no_distance_tiebreak;
  request.search.blocker_subgoals = !o.no_blocker_subgoals;
  request.search.helpful_actions = !o.no_helpful_actions;
  request.world.share_roadmaps = !o.no_shared_roadmaps;
  request.search.threads = o.threads > 0 ? o.threads : defaultThreads();
  auto progress = [&](const hybrid::SearchStats& s, std::size_t frontier) {
    if (o.quiet) return;
    std::fprintf(
        stderr,
        "[%6.2fs] expanded %llu  frontier %zu  roadmap nodes %zu  best h %.1f  back-propagations %llu  "
        "learning %llu\n",
        s.seconds, static_cast<unsigned long long>(s.expansions), frontier, s.roadmap_nodes, s.best_h,
        static_cast<unsigned long long>(s.back_propagations),
        static_cast<unsigned long long>(s.learning_actions));
  };
  auto result = hybrid::runPlanningPipeline(request, progress);
  return reportPlanningResult(o, result);
}

int reportPlanningResult(const PlanCommandOptions& o, const hybrid::PlanningResult& result) {
  if (!result.diagnostics.empty()) std::cerr << result.diagnostics;
  if (!result.plan) {
    if (result.exit_code != kExitInputError) {
      std::cerr << (result.exit_code == kExitInternalError ? "internal error: " : "no plan: ")
                << result.status.toString() << "\n";
    }
    return result.exit_code;
  }
  if (!result.schedule_warning.empty()) {
    std::cerr << "warning: the concurrent schedule did not validate, keeping the sequential one:\n"
              << result.schedule_warning << "\n";
  }
  const plan::PlanFile& plan = *result.plan;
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
  if (!o.html.empty()) {
    if (auto st = plan::writePlanHtml(plan, o.html); !st.isOk()) {
      std::cerr << "error: " << st.toString() << "\n";
      return kExitInputError;
    }
  }
  if (!o.quiet) {
    std::cout << plan.ipc_plan << "; actions = " << plan.actions.size()
              << "\n; makespan = " << plan.makespan() << " s (sequential " << result.sequential_duration
              << " s)\n";
    std::cout << "; plan written to " << o.output << (o.svg.empty() ? "" : ", picture to " + o.svg)
              << (o.html.empty() ? "" : ", viewer to " + o.html) << "\n";
  }
  if (o.json_stats) std::cout << plan.statistics.dump() << "\n";
  return kExitSolved;
}

int runValidate(const ValidateCommandOptions& o) {
  Diagnostics diagnostics;
  auto plan = plan::readPlanJson(o.plan_file, diagnostics);
  if (!plan.isOk()) return inputError(diagnostics, plan.status());
  plan::ValidationOptions options;
  options.scene_file = o.scene;
  options.domain_file = o.domain;
  options.problem_file = o.problem;
  options.self_contained = o.self_contained;
  auto report = plan::validatePlan(*plan, options);
  if (!o.quiet) std::cout << report.toString() << "\n";
  return report.valid ? kExitSolved : kExitPlanInvalid;
}

int runView(const ViewCommandOptions& o) {
  Diagnostics diagnostics;
  auto plan = plan::readPlanJson(o.plan_file, diagnostics);
  if (!plan.isOk()) return inputError(diagnostics, plan.status());
  if (!o.output.empty()) {
    if (auto st = plan::writePlanHtml(*plan, o.output); !st.isOk()) {
      std::cerr << "error: " << st.toString() << "\n";
      return kExitInputError;
    }
    if (!o.quiet) std::cout << "; viewer written to " << o.output << "\n";
  }
  for (double t : o.at) {
    nlohmann::json bodies = nlohmann::json::object();
    for (const auto& [name, p] : plan::bodyPosesAt(*plan, t)) bodies[name] = {p.x, p.y, p.yaw};
    std::cout << nlohmann::json{{"t", t}, {"bodies", bodies}}.dump() << "\n";
  }
  return kExitSolved;
}

int runInit(const InitCommandOptions& o) {
  Diagnostics diagnostics;
  auto scene = geometry::loadScene(o.scene, diagnostics);
  if (!scene.isOk()) return inputError(diagnostics, scene.status());
  hybrid::BasicProblemRequest request;
  auto split = [](const std::string& text, const char* option,
                  std::vector<std::pair<std::string, std::string>>& out) {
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
  for (const auto& [path, text] :
       {std::pair{o.domain_out, basic->domain}, std::pair{o.problem_out, basic->problem}}) {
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
