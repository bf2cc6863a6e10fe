// The planning pipeline, from files to a validated plan: load the scene and the PDDL files, bind
// them, run the hybrid search, shorten the plan, extract the trajectories, coordinate the team and
// re-validate with the independent checker. The `asymov plan` command (embedded) and the
// coordinator service (distributed) both run exactly this.
#pragma once

#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "asymov/core/deadline.h"
#include "asymov/core/status.h"
#include "asymov/hybrid/heuristic_service.h"
#include "asymov/hybrid/hybrid_search.h"
#include "asymov/hybrid/robot_portfolio.h"
#include "asymov/hybrid/world_model.h"
#include "asymov/plan/plan_file.h"

namespace asymov::hybrid {

struct PlanningRequest {
  std::string scene_file, domain_file, problem_file;
  WorldSettings world;
  SearchSettings search;
  double time_limit = 60;  // seconds, for grounding and the search (inf = no limit)
  CancelToken cancel;      // cancels the search (the requester went away)
  // The anytime improvement phase after the first plan, at most this many seconds (within the time
  // limit): weighted-A* restarts (priority depth + w h, w = 3, 2, 1) on the roadmaps the first search
  // grew (no learning), each bounded below the best plan's length and by the first search's number
  // of expansions (50 at least); the best validated plan is kept (fewer actions, then a shorter
  // duration). 0 = off; < 0 = a quarter of the time left. The expansion budget, not the clock, is
  // what normally ends it, so the plan does not depend on the machine's speed.
  double improve = -1;
  // The team search and, when it is slow, each robot alone taking turns (hybrid/robot_portfolio.h).
  PortfolioSettings portfolio;
  // Where the roadmaps grow: null = in this process; the coordinator service passes the roadmap
  // workers (roadmap_rpc::DistributedRoadmapBackend). Its initial roadmaps are prefetched.
  std::shared_ptr<RoadmapBackend> roadmaps;
  // Optional further check of the plan once the independent validator accepted it (the workers'
  // validate_path in distributed mode); adds its figures to `statistics`, a non-OK status rejects
  // the plan (internal error).
  std::function<Status(const plan::PlanFile&, nlohmann::json& statistics)> extra_validation;
  // Where the FF values come from: null = in this process; the coordinator service passes a task
  // worker (coordinator/remote_heuristic.h). Called once the PDDL is grounded; a null result means
  // "in process". Its describe() goes into the plan statistics ("heuristic").
  std::function<std::shared_ptr<HeuristicService>(const symbolic::GroundTask&)> heuristic;
};

struct PlanningResult {
  int exit_code = 0;                   // asymov/core/exit_codes.h
  Status status;                       // why there is no plan
  std::string diagnostics;             // "file:line:col: message" lines of an input error
  std::optional<plan::PlanFile> plan;  // present only when it passed the independent validator
  SearchStats stats;
  double sequential_duration = 0;
  std::string schedule_warning;  // the concurrent schedule was rejected and the sequential one kept
};

PlanningResult runPlanningPipeline(const PlanningRequest& request, const ProgressFn& progress = {});

}  // namespace asymov::hybrid
