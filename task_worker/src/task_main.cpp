// asymov-task: plan / validate / bench over PDDL files with the asymov symbolic engine.
#include <CLI/CLI.hpp>

#include "asymov/core/data_paths.h"
#include "asymov/core/deadline.h"
#include "asymov/core/exit_codes.h"
#include "asymov/core/version.h"
#include "bench_command.h"
#include "plan_command.h"

int main(int argc, char** argv) {
  CLI::App app{"asymov-task: PDDL planning with the asymov symbolic engine"};
  app.set_version_flag("--version", std::string("asymov-task ") + asymov::kVersion);
  app.require_subcommand(1);

  asymov::task::PlanOptions plan;
  auto* plan_cmd = app.add_subcommand("plan", "find, validate and print a plan (IPC format)");
  plan_cmd->add_option("domain", plan.domain, "domain file")->required();
  plan_cmd->add_option("problem", plan.problem, "problem file")->required();
  plan_cmd->add_option("--search", plan.search, "ehc | gbfs | wastar | lama")->default_val("ehc");
  plan_cmd->add_option("--time-limit", plan.time_limit, "seconds (> 0; inf = no limit)")
      ->default_val(1800)
      ->check(CLI::Validator(asymov::checkTimeLimitText, "SECONDS"));
  plan_cmd->add_option("-o,--output", plan.plan_file, "also write the plan to this file");
  plan_cmd
      ->add_option("--improve", plan.improve_seconds,
                   "after the first plan, lower its cost for up to SECONDS (LAMA's restarting weighted A*)")
      ->check(CLI::NonNegativeNumber);
  plan_cmd
      ->add_option("--memory-limit", plan.memory_limit_mb,
                   "MiB of resident memory at which the search stops (exit 21); default 3/4 of RAM")
      ->check(CLI::PositiveNumber);

  std::string v_domain, v_problem, v_plan;
  auto* val_cmd = app.add_subcommand("validate", "validate a plan file");
  val_cmd->add_option("domain", v_domain, "domain file")->required();
  val_cmd->add_option("problem", v_problem, "problem file")->required();
  val_cmd->add_option("plan", v_plan, "plan file")->required();
  double v_time_limit = 600;
  val_cmd->add_option("--time-limit", v_time_limit, "seconds (> 0; inf = no limit)")
      ->default_val(600)
      ->check(CLI::Validator(asymov::checkTimeLimitText, "SECONDS"));

  asymov::task::BenchOptions bench;
  bench.directory = asymov::installedDataDirectory("problems/ipc", ASYMOV_PROBLEMS_DIR "/ipc");
  auto* bench_cmd = app.add_subcommand("bench", "run every problem of an IPC benchmark tree, print a table");
  bench_cmd->add_option("directory", bench.directory, "benchmark root (one folder per domain)");
  bench_cmd->add_option("--search", bench.search, "ehc | gbfs | wastar | lama")->default_val("ehc");
  bench_cmd->add_option("--time-limit", bench.time_limit, "seconds per problem")
      ->default_val(60)
      ->check(CLI::Validator(asymov::checkTimeLimitText, "SECONDS"));
  bench_cmd->add_option("--filter", bench.filter, "only problems whose domain/file contains this");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    int rc = app.exit(e);
    return rc == 0 ? 0 : asymov::kExitInputError;
  }
  if (*plan_cmd) return asymov::task::runPlan(plan);
  if (*val_cmd) return asymov::task::runValidate(v_domain, v_problem, v_plan, v_time_limit);
  if (*bench_cmd) return asymov::task::runBench(bench);
  return asymov::kExitInputError;
}
