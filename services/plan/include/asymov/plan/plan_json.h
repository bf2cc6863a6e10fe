// Reading and writing the plan file (JSON, versioned; schema in docs/plan-format.md).
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "asymov/core/diagnostics.h"
#include "asymov/core/status.h"
#include "asymov/plan/plan_file.h"

namespace asymov::plan {

// The plan file's limits (docs/plan-format.md, "Limits"), checked before the document is built:
// arrays and objects nest at most kMaxJsonDepth deep; every number is finite, within double range,
// and (once read by the schema) within ±kMaxPlanMagnitude.
constexpr int kMaxJsonDepth = 256;
constexpr double kMaxPlanMagnitude = 1e9;

// The JSON document of a plan (what writePlanJson writes).
nlohmann::json planToJson(const PlanFile& plan);

// Checks `doc` against the schema; every problem is reported in `diagnostics` as
// "<file>: <JSON pointer>: <what is wrong>", e.g. "plan.json: /actions/3/kind: expected one of goto,
// grasp, ungrasp, symbolic". Returns INVALID_ARGUMENT when anything was reported.
StatusOr<PlanFile> planFromJson(const nlohmann::json& doc, const std::string& file_label,
                                Diagnostics& diagnostics);

// Writes the plan (pretty-printed JSON) to `path`.
Status writePlanJson(const PlanFile& plan, const std::string& path);

// Reads and checks a plan file. Syntax errors and the limits above carry line and column; schema
// errors the JSON path.
// Relative scene/domain/problem/shape file paths are resolved against the plan file's folder.
StatusOr<PlanFile> readPlanJson(const std::string& path, Diagnostics& diagnostics);

}  // namespace asymov::plan
