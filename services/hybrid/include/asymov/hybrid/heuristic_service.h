// HeuristicService: where the hybrid search gets its FF relaxed-plan values. In process (the
// embedded default) or from a task worker over DDS (coordinator/remote_heuristic.h) — the same
// numbers either way, since both ground the same PDDL with the same code.
#pragma once

#include <memory>
#include <span>
#include <string>
#include <vector>

#include "asymov/symbolic/heuristic.h"
#include "asymov/symbolic/task.h"

namespace asymov::hybrid {

class HeuristicService {
 public:
  virtual ~HeuristicService() = default;
  // h_FF(s) with one cost per action (`costs`, the dynamic heuristic's penalised costs); fills
  // `fact_costs` with the relaxed cost of each of `facts` in s (kInfinity: unreachable) and, when
  // asked, `helpful` with FF's helpful actions in s (applicable, adding a first-layer subgoal).
  virtual double evaluate(const symbolic::State& s, std::span<const double> costs,
                          std::span<const symbolic::FactId> facts, std::vector<double>& fact_costs,
                          std::vector<symbolic::ActionId>* helpful = nullptr) = 0;
  // h_FF of each of `states` with the same `costs`: h[i], and in fact_costs[i] the relaxed cost of
  // each of `facts` in states[i]. The same numbers as one evaluate() per state; a task worker answers
  // the whole batch in one round trip. This default calls evaluate() per state.
  virtual void evaluateBatch(std::span<const symbolic::State> states, std::span<const double> costs,
                             std::span<const symbolic::FactId> facts, std::vector<double>& h,
                             std::vector<std::vector<double>>& fact_costs);
  // "in process", "task worker task-12 (2 fallbacks)" — for statistics and logs.
  virtual std::string describe() const = 0;
};

// h_FF in this process, on `task` (which must outlive the service); evaluateBatch spreads its states
// over `threads` threads (the caller's included), with the same values for any number.
std::unique_ptr<HeuristicService> makeLocalHeuristic(const symbolic::GroundTask& task,
                                                     std::size_t threads = 1);

}  // namespace asymov::hybrid
