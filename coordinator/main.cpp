// `asymov`: plan a task-and-motion problem (embedded services, or --distributed through a running
// asymov-coordinator) or validate a plan file.
#include <CLI/CLI.hpp>
#include <csignal>

#include "asymov/core/deadline.h"
#include "asymov/core/exit_codes.h"
#include "asymov/core/version.h"
#include "bench_command.h"
#include "planner_app.h"

int main(int argc, char** argv) {
  // A closed stdout/stderr (`asymov plan ... | head`) must not kill a DDS participant mid-request:
  // its shared-memory port would stay marked inoperative at its peers. Writes fail instead.
  std::signal(SIGPIPE, SIG_IGN);
  using asymov::coordinator::PlanCommandOptions;
  CLI::App app{"asymov — aSyMov task-and-motion planner for teams of robots"};
  app.set_version_flag("--version", std::string("asymov ") + asymov::kVersion);
  app.require_subcommand(1);
  PlanCommandOptions po;
  auto* plan = app.add_subcommand("plan", "plan SCENE DOMAIN PROBLEM (embedded coordinator + services)");
  plan->add_option("scene", po.scene, "scene YAML")->required()->check(CLI::ExistingFile);
  plan->add_option("domain", po.domain, "PDDL domain")->required()->check(CLI::ExistingFile);
  plan->add_option("problem", po.problem, "PDDL problem")->required()->check(CLI::ExistingFile);
  plan->add_option("-o,--output", po.output, "plan file (JSON)");
  plan->add_option("--svg", po.svg, "write a picture of the plan (SVG)");
  plan->add_option("--html", po.html, "write the plan viewer (HTML: animation, schedule, actions)");
  plan->add_option("--seed", po.seed, "random seed");
  plan->add_option("--time-limit", po.time_limit, "seconds (> 0; inf = no limit)")
      ->check(CLI::Validator(asymov::checkTimeLimitText, "SECONDS"));
  plan->add_option(
          "--improve", po.improve,
          "seconds of anytime improvement after the first plan (weighted-A* restarts that only keep "
          "shorter plans, each within the first search's number of expansions; 0 = off; default: at most a "
          "quarter of the time left)")
      ->check(CLI::NonNegativeNumber);
  plan->add_option("--initial-nodes", po.initial_nodes, "nodes grown per roadmap when it is created");
  plan->add_flag("--trace", po.trace, "print every geometric validation on stderr");
  plan->add_flag("--quiet", po.quiet, "no progress lines, no plan on stdout");
  plan->add_flag("--json-stats", po.json_stats, "print statistics as JSON on stdout");
  plan->add_flag("--no-backprop", po.no_backprop, "ablation: back-propagation off");
  plan->add_flag("--no-learning", po.no_learning, "ablation: learning actions off");
  plan->add_flag("--no-lazy", po.no_lazy, "ablation: least-commitment choice off (random element)");
  plan->add_flag("--no-blocker-hint", po.no_blocker_hint, "ablation: blocker-aware priorities off");
  plan->add_flag("--no-distance-tiebreak", po.no_distance_tiebreak,
                 "ablation: roadmap-distance tie-break off");
  plan->add_flag(
      "--no-blocker-subgoals", po.no_blocker_subgoals,
      "ablation: objects in the way of goal motions are not subgoals, and put-downs ignore their corridors");
  plan->add_flag("--no-portfolio", po.no_portfolio,
                 "ablation: the team search only (no turns for each robot alone when it is slow)");
  plan->add_flag("--no-helpful-actions", po.no_helpful_actions,
                 "ablation: every successor is evaluated when generated (no deferral of those not through "
                 "FF's helpful actions)");
  plan->add_option("--threads", po.threads,
                   "threads of the in-process heuristic (default: the machine's cores; the plan is the same "
                   "for any number)")
      ->check(CLI::Range(1, 256));
  plan->add_flag(
      "--no-shared-roadmaps", po.no_shared_roadmaps,
      "ablation: every composed robot grows its own TA roadmap (none shared between identical ones)");
  plan->add_flag("--distributed", po.distributed,
                 "send the request to a running asymov-coordinator over DDS");
  plan->add_option("--wait-coordinator", po.wait_coordinator,
                   "--distributed: seconds to find a coordinator (default 10)")
      ->check(CLI::Range(0.0, 3600.0));
  plan->add_option("--coordinator", po.coordinator_id, "--distributed: the coordinator id (default: any)");
  asymov::transport::addTransportFlags(*plan, po.transport);
  asymov::coordinator::ValidateCommandOptions vo;
  auto* validate = app.add_subcommand("validate", "validate PLAN.json independently");
  validate->add_option("plan", vo.plan_file, "plan file (JSON)")->required();
  validate->add_flag("--quiet", vo.quiet);
  auto* v_scene =
      validate
          ->add_option("--scene", vo.scene,
                       "scene YAML to compare the plan's world with (default: the plan's scene_file)")
          ->check(CLI::ExistingFile);
  validate->add_option("--domain", vo.domain, "PDDL domain (default: the plan's domain_file)")
      ->check(CLI::ExistingFile);
  validate->add_option("--problem", vo.problem, "PDDL problem (default: the plan's problem_file)")
      ->check(CLI::ExistingFile);
  validate
      ->add_flag("--self-contained", vo.self_contained,
                 "check the plan file alone: do not compare its world with the scene and problem")
      ->excludes(v_scene);
  asymov::coordinator::ViewCommandOptions wo;
  auto* view =
      app.add_subcommand("view", "write the plan viewer (one self-contained HTML file) of PLAN.json");
  view->add_option("plan", wo.plan_file, "plan file (JSON)")->required()->check(CLI::ExistingFile);
  view->add_option("-o,--output", wo.output,
                   "HTML file to write (open it in any browser; no network needed)");
  view->add_option("--at", wo.at, "print every body's pose at this plan time (JSON; repeatable)");
  view->add_flag("--quiet", wo.quiet);
  asymov::coordinator::InitCommandOptions io;
  auto* init = app.add_subcommand("init", "write the basic problem and a domain skeleton for SCENE");
  init->add_option("scene", io.scene, "scene YAML")->required()->check(CLI::ExistingFile);
  init->add_option("--goal", io.goals, "OBJECT:REGION — bring the object into the region (repeatable)");
  init->add_option("--area", io.areas, "ROBOT:REGION — a specific position of the robot (repeatable)");
  init->add_option("-d,--domain", io.domain_out, "domain file to write");
  init->add_option("-p,--problem", io.problem_out, "problem file to write");
  auto bench_commands = asymov::coordinator::addBenchCommands(app);  // bench, bench-gen, bench-octomap
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    return rc == 0 ? 0 : asymov::kExitInputError;
  }
  try {
    if (auto rc = bench_commands->dispatch()) return *rc;
    if (*plan) return asymov::coordinator::runPlan(po);
    if (*init) return asymov::coordinator::runInit(io);
    if (*view) return asymov::coordinator::runView(wo);
    return asymov::coordinator::runValidate(vo);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "internal error: %s\n", e.what());
    return asymov::kExitInternalError;
  }
}
