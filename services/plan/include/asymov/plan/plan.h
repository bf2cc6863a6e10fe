// Umbrella header of asymov::plan: plan model, JSON reader/writer, SVG renderer, HTML viewer, validator.
#pragma once

#include "asymov/plan/plan_file.h"
#include "asymov/plan/plan_json.h"
#include "asymov/plan/plan_svg.h"
#include "asymov/plan/plan_validator.h"
#include "asymov/plan/plan_viewer.h"
#include "asymov/plan/trajectory.h"
