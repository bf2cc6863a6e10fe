// Umbrella header for the symbolic engine.
#pragma once

#include "asymov/symbolic/heuristic.h"
#include "asymov/symbolic/search.h"
#include "asymov/symbolic/state.h"
#include "asymov/symbolic/task.h"
#include "asymov/symbolic/validator.h"
