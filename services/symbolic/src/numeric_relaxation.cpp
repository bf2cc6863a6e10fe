// Interval relaxation of numeric fluents (numeric_relaxation.h).
#include "numeric_relaxation.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace asymov::symbolic::internal {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr Interval kEmpty{kInf, -kInf};
constexpr Interval kAll{-kInf, kInf};

// 0 * inf = 0 here: a bound that is exactly zero stays zero whatever it multiplies.
double mul(double a, double b) { return a == 0 || b == 0 ? 0 : a * b; }

Interval product(Interval a, Interval b) {
  if (a.empty() || b.empty()) return kEmpty;
  const double p[4] = {mul(a.lo, b.lo), mul(a.lo, b.hi), mul(a.hi, b.lo), mul(a.hi, b.hi)};
  return {*std::min_element(p, p + 4), *std::max_element(p, p + 4)};
}

Interval quotient(Interval a, Interval b) {
  if (a.empty() || b.empty()) return kEmpty;
  if (b.lo <= 0 && b.hi >= 0) {
    if (b.lo == 0 && b.hi == 0) return kEmpty;  // division by zero is undefined
    return kAll;
  }
  return product(a, {1 / b.hi, 1 / b.lo});
}

Interval hull(Interval a, Interval b) {
  if (a.empty()) return b;
  if (b.empty()) return a;
  return {std::min(a.lo, b.lo), std::max(a.hi, b.hi)};
}

}  // namespace

NumericRelaxation::NumericRelaxation(const GroundTask& task) : task_(task) {
  const std::size_t nv = task.numNumericVars();
  value_.assign(nv, kEmpty);
  cond_readers_.assign(nv, {});
  eff_readers_.assign(nv, {});
  std::vector<NumVarId> vars;
  const auto& conditions = task.numericConditions();
  for (std::size_t c = 0; c < conditions.size(); ++c) {
    vars.clear();
    conditions[c].expr.collectVars(vars);
    std::sort(vars.begin(), vars.end());
    vars.erase(std::unique(vars.begin(), vars.end()), vars.end());
    for (NumVarId v : vars)
      cond_readers_[static_cast<std::size_t>(v)].push_back(static_cast<std::int32_t>(c));
  }
  const auto& actions = task.actions();
  for (std::size_t a = 0; a < actions.size(); ++a) {
    vars.clear();
    for (const auto& e : actions[a].num_eff) {
      e.amount.collectVars(vars);
      if (e.op != NumericAssign::kAssign) vars.push_back(e.var);
    }
    std::sort(vars.begin(), vars.end());
    vars.erase(std::unique(vars.begin(), vars.end()), vars.end());
    for (NumVarId v : vars) eff_readers_[static_cast<std::size_t>(v)].push_back(static_cast<ActionId>(a));
  }
}

void NumericRelaxation::reset(const State& s) {
  for (std::size_t v = 0; v < value_.size(); ++v) {
    const double x = task_.numericValue(s, static_cast<NumVarId>(v));
    value_[v] = std::isnan(x) ? kEmpty : Interval{x, x};
  }
}

Interval NumericRelaxation::eval(const NumericExpr& e) const {
  using Op = NumericExpr::Op;
  switch (e.op) {
    case Op::kConst:
      return std::isnan(e.value) ? kEmpty : Interval{e.value, e.value};
    case Op::kVar:
      return value_[static_cast<std::size_t>(e.var)];
    case Op::kNeg: {
      Interval a = eval(e.children[0]);
      return a.empty() ? kEmpty : Interval{-a.hi, -a.lo};
    }
    case Op::kAdd:
    case Op::kSub: {
      Interval a = eval(e.children[0]), b = eval(e.children[1]);
      if (a.empty() || b.empty()) return kEmpty;
      if (e.op == Op::kSub) b = {-b.hi, -b.lo};
      Interval r{a.lo + b.lo, a.hi + b.hi};
      if (std::isnan(r.lo)) r.lo = -kInf;  // -inf + inf: anything
      if (std::isnan(r.hi)) r.hi = kInf;
      return r;
    }
    case Op::kMul:
      return product(eval(e.children[0]), eval(e.children[1]));
    case Op::kDiv:
      return quotient(eval(e.children[0]), eval(e.children[1]));
  }
  return kEmpty;
}

bool NumericRelaxation::satisfiable(std::int32_t condition) const {
  const auto& c = task_.numericConditions()[static_cast<std::size_t>(condition)];
  const Interval i = eval(c.expr);
  if (i.empty()) return false;
  switch (c.cmp) {
    case NumericComparator::kLt:
      return i.lo < 0;
    case NumericComparator::kLe:
      return i.lo <= 0;
    case NumericComparator::kEq:
      return i.lo <= 0 && i.hi >= 0;
    case NumericComparator::kGe:
      return i.hi >= 0;
    case NumericComparator::kGt:
      return i.hi > 0;
    case NumericComparator::kNe:
      return !(i.lo == 0 && i.hi == 0);
  }
  return false;
}

void NumericRelaxation::apply(ActionId a, std::vector<NumVarId>& changed) {
  const auto& effects = task_.actions()[static_cast<std::size_t>(a)].num_eff;
  // Amounts in the intervals before the action (its effects are simultaneous).
  scratch_.clear();
  for (const auto& e : effects) scratch_.push_back(eval(e.amount));
  for (std::size_t k = 0; k < effects.size(); ++k) {
    const auto& e = effects[k];
    const Interval amount = scratch_[k];
    Interval& cur = value_[static_cast<std::size_t>(e.var)];
    const Interval before = cur;
    if (amount.empty()) continue;
    Interval next = cur;
    switch (e.op) {
      case NumericAssign::kAssign:
        next = hull(cur, amount);
        break;
      case NumericAssign::kIncrease:
        if (!cur.empty()) next = hull(cur, {cur.lo + amount.lo, cur.hi + amount.hi});
        break;
      case NumericAssign::kDecrease:
        if (!cur.empty()) next = hull(cur, {cur.lo - amount.hi, cur.hi - amount.lo});
        break;
      case NumericAssign::kScaleUp:
        next = hull(cur, product(cur, amount));
        break;
      case NumericAssign::kScaleDown:
        next = hull(cur, quotient(cur, amount));
        break;
    }
    if (std::isnan(next.lo)) next.lo = -kInf;
    if (std::isnan(next.hi)) next.hi = kInf;
    if (e.op != NumericAssign::kAssign && !before.empty()) {
      // Repeatable: a bound it moves once, it moves without limit.
      if (next.lo < before.lo) next.lo = -kInf;
      if (next.hi > before.hi) next.hi = kInf;
    }
    if (next.lo != before.lo || next.hi != before.hi) {
      cur = next;
      changed.push_back(e.var);
    }
  }
}

}  // namespace asymov::symbolic::internal
