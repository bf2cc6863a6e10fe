// Independent plan validator: re-parses the PDDL files and simulates a plan over the un-normalised
// semantics (quantifiers, disjunctions, conditional effects evaluated directly on sets of atoms).
// It shares only the parser with the grounder, never the grounding or search code.
#pragma once

#include <span>
#include <string>
#include <vector>

#include "asymov/core/deadline.h"
#include "asymov/core/diagnostics.h"
#include "asymov/core/status.h"

namespace asymov::symbolic {

struct ValidationResult {
  bool valid = false;
  std::string message;      // first failing step and why, or "plan valid"
  double cost = 0;          // total-cost metric (number of steps without :action-costs)
  bool has_metric = false;  // the problem has a (:metric ...) other than (total-cost)
  std::string metric;       // "minimize (fuel-used)"
  double metric_value = 0;  // its value after the plan ((total-time) = number of steps)
  int failed_step = -1;     // 0-based, -1 when none
  bool timed_out = false;   // the deadline passed before the plan was checked (valid = false)
};

// `plan_steps` like "(goto f1 a b ti)". Input errors go into `diagnostics` (valid = false). Past
// `deadline` (checked per step and as quantifiers unfold) the result is timed_out.
ValidationResult validatePlan(const std::string& domain_path, const std::string& problem_path,
                              std::span<const std::string> plan_steps, Diagnostics& diagnostics,
                              const Deadline& deadline = Deadline::never());
ValidationResult validatePlanText(const std::string& domain_text, const std::string& domain_name,
                                  const std::string& problem_text, const std::string& problem_name,
                                  std::span<const std::string> plan_steps, Diagnostics& diagnostics,
                                  const Deadline& deadline = Deadline::never());

// IPC plan file: one "(act a b)" per line, ";" comments, blank lines ignored. Errors name the line.
StatusOr<std::vector<std::string>> parsePlanFile(const std::string& path, Diagnostics& diagnostics);
StatusOr<std::vector<std::string>> parsePlanText(const std::string& text, const std::string& name,
                                                 Diagnostics& diagnostics);

}  // namespace asymov::symbolic
