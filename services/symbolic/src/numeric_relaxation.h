// Interval relaxation of numeric fluents for the relaxed heuristics (Aldinger & Nebel 2017,
// "Interval based relaxation heuristics for numeric planning with action costs", KI; the
// asymptotic form): each variable holds an interval of the values it may take; effects only widen
// it, and an effect that can be repeated (increase, decrease, scale) widens the bounds it moves to
// infinity at once, so the relaxation reaches its fixpoint after finitely many firings. A
// condition is relaxed-true when some values of the intervals satisfy it. Undefined values are
// empty intervals (no condition holds on them until an assign defines them).
#pragma once

#include <cstdint>
#include <vector>

#include "asymov/symbolic/state.h"
#include "asymov/symbolic/task.h"

namespace asymov::symbolic::internal {

struct Interval {
  double lo, hi;  // empty when lo > hi
  bool empty() const { return lo > hi; }
};

class NumericRelaxation {
 public:
  explicit NumericRelaxation(const GroundTask& task);

  // Point intervals of the state's values.
  void reset(const State& s);
  Interval eval(const NumericExpr& e) const;
  bool satisfiable(std::int32_t condition) const;
  // Applies action a's numeric effects to the intervals; appends the variables whose interval
  // widened to `changed`.
  void apply(ActionId a, std::vector<NumVarId>& changed);

  // Conditions reading variable v; actions whose numeric effects read v (or change it relative to
  // its value: increase, decrease, scale).
  const std::vector<std::int32_t>& conditionsReading(NumVarId v) const { return cond_readers_[v]; }
  const std::vector<ActionId>& effectsReading(NumVarId v) const { return eff_readers_[v]; }

 private:
  const GroundTask& task_;
  std::vector<Interval> value_;
  std::vector<std::vector<std::int32_t>> cond_readers_;
  std::vector<std::vector<ActionId>> eff_readers_;
  std::vector<Interval> scratch_;
};

}  // namespace asymov::symbolic::internal
