// The independent plan checker behind `asymov validate PLAN` (docs/benchmarks.md "How results are
// judged"). It builds its own FCL objects from the shapes in the plan file (it does not use the
// planner's CollisionWorld) and re-checks: symbolic validity of the PDDL steps, no teleport, grasp
// transforms, every trajectory re-sampled at <= max_step / max_angle_step against static obstacles,
// every other body at its configuration at the same time (concurrent robots on a common time grid),
// workspace bounds, and the goals. Rules in detail: docs/plan-format.md "Validation".
#pragma once

#include <numbers>
#include <string>
#include <vector>

#include "asymov/core/diagnostics.h"
#include "asymov/core/status.h"
#include "asymov/plan/plan_file.h"

namespace asymov::plan {

struct ValidationOptions {
  double max_step = 0.02;                          // metres between checked samples
  double max_angle_step = std::numbers::pi / 180;  // radians between checked samples
  bool check_symbolic = true;     // run asymov::symbolic::validatePlan on domain_file/problem_file
  double pose_tolerance = 1e-3;   // metres: no teleport, grasp transform, final poses
  double yaw_tolerance = 1e-3;    // radians: same
  double time_tolerance = 1e-6;   // seconds: waypoint times inside action intervals
  std::size_t max_errors = 50;    // stop collecting after this many errors
  double limit_tolerance = 1e-6;  // relative: speed, yaw rate and curvature above a robot's limits
  // The plan's world (bounds, obstacles, bodies, grasps, places, goals) is compared with its scene and
  // problem when those files exist; self_contained skips that (only the plan file is used).
  bool self_contained = false;
  // Non-empty: used instead of the plan's scene_file / domain_file / problem_file (asymov validate
  // --scene/--domain/--problem).
  std::string scene_file, domain_file, problem_file;
};

struct ValidationReport {
  bool valid = false;
  // One line each, e.g. "action 7 (goto f2 p1 p2 ti): f2-fb (forks) collides with bb at t=12.30 ...".
  std::vector<std::string> errors;
  // Figures: samples checked, collision pairs tested, trajectory length.
  std::size_t samples_checked = 0;
  std::size_t pair_checks = 0;
  double path_length = 0.0;
  std::string toString() const;  // "valid" or the errors, one per line
};

ValidationReport validatePlan(const PlanFile& plan, const ValidationOptions& options = {});

// `asymov validate PLAN` in one call: reads the plan file (schema errors go to `diagnostics` and give
// an error status, exit code kExitInputError) and validates it (report.valid false: kExitPlanInvalid).
StatusOr<ValidationReport> validatePlanFile(const std::string& path, const ValidationOptions& options,
                                            Diagnostics& diagnostics);

// Was the library built with asymov::geometry's scene loader (comparison with the scene available)?
bool sceneChecksAvailable();

// Was the library built with asymov::symbolic (symbolic checks and conditional obstacles available)?
bool symbolicChecksAvailable();

}  // namespace asymov::plan
