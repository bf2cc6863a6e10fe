// Delete-relaxation heuristics h_add, h_max (Bonet & Geffner 2001) and h_FF with helpful actions
// (Hoffmann & Nebel 2001, "The FF planning system", JAIR 14, sections 4.2-4.3), computed by a
// generalised Dijkstra over unary operators with unsatisfied-precondition counters (Fast Downward).
// Negative preconditions are ignored by the relaxation. Numeric conditions are pseudo-facts reached
// when the interval relaxation of the numeric fluents (src/numeric_relaxation.h) makes them
// satisfiable: their cost is that of the action whose effects first did so (Metric-FF's idea of
// numeric conditions as facts of the relaxed planning graph, without its repetition counts).
#pragma once

#include <limits>
#include <memory>
#include <span>
#include <vector>

#include "asymov/symbolic/task.h"

namespace asymov::symbolic {

namespace internal {
class NumericRelaxation;
}

inline constexpr double kInfinity = std::numeric_limits<double>::infinity();

struct HeuristicResult {
  double h = 0;
  bool dead_end = false;
  std::vector<ActionId> relaxed_plan;     // h_FF only: distinct actions, in a valid relaxed order
  std::vector<ActionId> helpful_actions;  // h_FF only: applicable actions adding a first-layer goal
};

// How the relaxation prices actions.
enum class CostType {
  kActionCost,  // the task's action costs (1 each without :action-costs)
  kUnit,        // every action costs 1
  kPlusOne,     // cost + 1 (Fast Downward's "plusone": 0-cost actions still count)
};

// One instance per thread (scratch inside); the task is shared and read only.
class RelaxedHeuristic {
 public:
  enum class Kind { kAdd, kMax, kFF };
  RelaxedHeuristic(std::shared_ptr<const GroundTask> task, Kind kind,
                   CostType cost_type = CostType::kActionCost);
  virtual ~RelaxedHeuristic();
  RelaxedHeuristic(RelaxedHeuristic&&) noexcept;

  // `cost_override` (size = number of actions, or empty) replaces each action's cost for this
  // evaluation (before cost_type is applied); +inf makes an action unusable.
  HeuristicResult evaluate(const State& s, std::span<const double> cost_override = {});
  // Many states at once (same override for all).
  std::vector<HeuristicResult> evaluateBatch(std::span<const State> states,
                                             std::span<const double> cost_override = {});
  // h value only (no relaxed plan vector copies); kInfinity on dead end.
  double value(const State& s, std::span<const double> cost_override = {});
  // h_add / h_max cost of fact f in the last evaluated state (same cost override); kInfinity if
  // unreachable. The exploration stops at the goals, so this resumes it as far as f needs.
  double factCost(FactId f);
  const GroundTask& task() const { return *task_; }

 private:
  struct UnaryOp {
    std::int32_t pre_begin, pre_end;  // into op_pre_
    std::int32_t eff_begin, eff_end;  // into op_eff_
    ActionId action;
  };
  struct HeapGreater {
    bool operator()(const std::pair<double, FactId>& a, const std::pair<double, FactId>& b) const {
      return a.first > b.first;
    }
  };
  double explore(const State& s, std::span<const double> cost_override);
  void push(double c, FactId f);
  bool pop(double& c, FactId& f);
  double queueMin() const;
  void clearQueue();
  void fire(std::int32_t op);
  void process(double c, FactId f);
  void extractRelaxedPlan(const State& s, HeuristicResult& out, bool helpful);
  // Numeric effects of op o (fired at cost `total`): widens the intervals, reaches the conditions
  // they make satisfiable, re-applies fired effects that read a widened variable.
  void applyNumeric(std::int32_t o, double total);
  // Fact or numeric pseudo-fact (>= numFacts) true in the evaluated state.
  bool trueIn(const State& s, FactId f) const {
    return static_cast<std::size_t>(f) < nf_ ? s.test(f)
                                             : condition_initial_[static_cast<std::size_t>(f) - nf_];
  }
  double opCost(const UnaryOp& op, std::span<const double> cost_override) const;

  std::shared_ptr<const GroundTask> task_;
  std::size_t nf_ = 0;  // the task's facts; numeric condition c is pseudo-fact nf_ + c
  std::unique_ptr<internal::NumericRelaxation> numeric_;  // null without numeric conditions
  std::vector<std::int32_t> action_op_;                   // action -> its main op (numeric effects), or -1
  std::vector<std::uint8_t> op_fired_, condition_initial_;
  std::vector<std::int32_t> numeric_work_;
  std::vector<NumVarId> changed_;
  Kind kind_;
  CostType cost_type_;
  std::vector<UnaryOp> ops_;
  std::vector<FactId> op_pre_, op_eff_;
  std::vector<std::int32_t> pre_of_start_;  // CSR fact -> ops with it as precondition
  std::vector<std::int32_t> pre_of_ops_;
  std::vector<std::int32_t> no_pre_ops_;
  std::vector<FactId> goal_;
  // Scratch.
  std::vector<double> fact_cost_;
  std::vector<std::int32_t> supporter_;  // best achieving op per fact, -1 for initial facts
  std::vector<std::int32_t> unsatisfied_;
  std::vector<double> op_cost_acc_;  // accumulated precondition cost per op
  std::vector<std::pair<double, FactId>> heap_;
  std::vector<std::vector<FactId>> buckets_;
  std::vector<std::int32_t> op_pre_count_;
  std::vector<double> op_base_cost_, op_cost_scratch_;
  bool base_costs_integral_ = true;
  // Exploration state (kept between explore() and factCost()).
  const double* op_cost_ = nullptr;
  bool integral_ = true;
  std::size_t bucket_index_ = 0, queued_ = 0, goals_left_ = 0;
  std::vector<std::uint8_t> marked_, action_marked_;
  std::vector<FactId> stack_;
  std::span<const double> override_;
  HeuristicResult scratch_result_;
};

class HAddHeuristic : public RelaxedHeuristic {
 public:
  explicit HAddHeuristic(std::shared_ptr<const GroundTask> t, CostType c = CostType::kActionCost)
      : RelaxedHeuristic(std::move(t), Kind::kAdd, c) {}
};
class HMaxHeuristic : public RelaxedHeuristic {
 public:
  explicit HMaxHeuristic(std::shared_ptr<const GroundTask> t, CostType c = CostType::kActionCost)
      : RelaxedHeuristic(std::move(t), Kind::kMax, c) {}
};
// h_FF: relaxed plan extracted from h_add best supporters; h = summed cost of its distinct actions.
class FFHeuristic : public RelaxedHeuristic {
 public:
  explicit FFHeuristic(std::shared_ptr<const GroundTask> t, CostType c = CostType::kActionCost)
      : RelaxedHeuristic(std::move(t), Kind::kFF, c) {}
};

}  // namespace asymov::symbolic
