// Forward state-space search over a GroundTask: enforced hill-climbing with helpful actions falling
// back to greedy best-first search (Hoffmann & Nebel 2001, FF, section 5), greedy best-first,
// weighted A*, and LAMA's landmark-guided greedy search (Richter & Westphal 2010). All with duplicate
// detection; all stop at the deadline or on cancellation.
#pragma once

#include <cstdint>
#include <limits>
#include <memory>
#include <vector>

#include "asymov/core/deadline.h"
#include "asymov/core/status.h"
#include "asymov/symbolic/heuristic.h"
#include "asymov/symbolic/task.h"

namespace asymov::symbolic {

struct SearchOptions {
  // kLama: LAMA's first search (h_FF + landmark count, preferred operators, boosting; landmarks.h).
  enum class Algorithm { kEhc, kGbfs, kWAstar, kLama } algorithm = Algorithm::kEhc;
  double weight = 2.0;          // weighted A*: f = g + weight * h
  bool helpful_actions = true;  // EHC: only helpful successors; GBFS: helpful-first queue
  bool ehc_fallback = true;     // EHC failed -> GBFS from the initial state
  // EHC gives up (and falls back) when one breadth-first plateau search exceeds this many expansions.
  std::uint64_t ehc_plateau_limit = 5000;
  std::vector<double> cost_override;  // empty, or one cost per action (+inf = unusable)
  // The search stops with RESOURCE_EXHAUSTED when the process's resident memory exceeds this many
  // MiB (looked at on the first expansion and every 4,096 after); 0: no limit.
  std::size_t memory_limit_mb = 0;
  // Anytime improvement (LAMA's second phase, Richter & Westphal 2010, section 3.4): after the
  // first plan, lazy weighted A* (h_FF, preferred operators) restarts with w = 5, 3, 2, 1, each
  // pruning states whose g reaches the
  // best plan's cost, for at most this many seconds (and within the deadline); every better plan
  // replaces the incumbent. 0: off.
  double improve_seconds = 0;
  // Weighted A* prunes successors whose g is >= this (the incumbent's cost while improving).
  double cost_bound = std::numeric_limits<double>::infinity();
};

struct SearchResult {
  Status status;  // ok | NOT_FOUND (unsolvable) | DEADLINE_EXCEEDED | CANCELLED | RESOURCE_EXHAUSTED
  std::vector<ActionId> plan;
  double cost = 0;
  std::uint64_t expansions = 0, evaluations = 0, generated = 0;
  double seconds = 0;
  std::size_t states_stored = 0;
  bool used_fallback = false;  // EHC failed and GBFS found the plan
  // Anytime improvement: the cost of the first plan and of each better one, in order (empty when off).
  std::vector<double> improvements;
  int improve_iterations = 0;     // weighted A* runs started
  bool improve_complete = false;  // the phase ended because w = 1 found nothing better (not the budget)
};

SearchResult search(std::shared_ptr<const GroundTask> task, const SearchOptions& options,
                    const Deadline& deadline);

// Parses "ehc" | "gbfs" | "wastar" | "lama".
StatusOr<SearchOptions::Algorithm> parseAlgorithm(std::string_view name);

}  // namespace asymov::symbolic
