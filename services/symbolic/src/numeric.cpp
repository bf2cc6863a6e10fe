// Ground numeric expressions, conditions and effects (PDDL 2.1 level 2) over a state's numeric words.
#include <bit>
#include <cmath>
#include <limits>
#include <sstream>

#include "asymov/symbolic/task.h"

namespace asymov::symbolic {

const char* comparatorName(NumericComparator c) {
  switch (c) {
    case NumericComparator::kLt:
      return "<";
    case NumericComparator::kLe:
      return "<=";
    case NumericComparator::kEq:
      return "=";
    case NumericComparator::kGe:
      return ">=";
    case NumericComparator::kGt:
      return ">";
    case NumericComparator::kNe:
      return "!=";
  }
  return "?";
}

NumericComparator negate(NumericComparator c) {
  switch (c) {
    case NumericComparator::kLt:
      return NumericComparator::kGe;
    case NumericComparator::kLe:
      return NumericComparator::kGt;
    case NumericComparator::kEq:
      return NumericComparator::kNe;
    case NumericComparator::kGe:
      return NumericComparator::kLt;
    case NumericComparator::kGt:
      return NumericComparator::kLe;
    case NumericComparator::kNe:
      return NumericComparator::kEq;
  }
  return c;
}

const char* assignName(NumericAssign a) {
  switch (a) {
    case NumericAssign::kAssign:
      return "assign";
    case NumericAssign::kIncrease:
      return "increase";
    case NumericAssign::kDecrease:
      return "decrease";
    case NumericAssign::kScaleUp:
      return "scale-up";
    case NumericAssign::kScaleDown:
      return "scale-down";
  }
  return "?";
}

double NumericExpr::eval(const std::uint64_t* values) const {
  switch (op) {
    case Op::kConst:
      return value;
    case Op::kVar:
      return std::bit_cast<double>(values[static_cast<std::size_t>(var)]);
    case Op::kNeg:
      return -children[0].eval(values);
    case Op::kAdd:
      return children[0].eval(values) + children[1].eval(values);
    case Op::kSub:
      return children[0].eval(values) - children[1].eval(values);
    case Op::kMul:
      return children[0].eval(values) * children[1].eval(values);
    case Op::kDiv: {
      const double d = children[1].eval(values);
      if (d == 0) return std::numeric_limits<double>::quiet_NaN();  // undefined, as VAL has it
      return children[0].eval(values) / d;
    }
  }
  return std::numeric_limits<double>::quiet_NaN();
}

std::string NumericExpr::toString(std::span<const std::string> var_names) const {
  switch (op) {
    case Op::kConst: {
      std::ostringstream o;
      o << value;
      return o.str();
    }
    case Op::kVar:
      return static_cast<std::size_t>(var) < var_names.size() ? var_names[static_cast<std::size_t>(var)]
                                                              : "(v" + std::to_string(var) + ")";
    case Op::kNeg:
      return "(- " + children[0].toString(var_names) + ")";
    case Op::kAdd:
    case Op::kSub:
    case Op::kMul:
    case Op::kDiv: {
      const char* name = op == Op::kAdd ? "+" : op == Op::kSub ? "-" : op == Op::kMul ? "*" : "/";
      return std::string("(") + name + " " + children[0].toString(var_names) + " " +
             children[1].toString(var_names) + ")";
    }
  }
  return "?";
}

void NumericExpr::collectVars(std::vector<NumVarId>& out) const {
  if (op == Op::kVar) out.push_back(var);
  for (const auto& c : children) c.collectVars(out);
}

bool NumericCondition::holds(const std::uint64_t* values) const {
  const double v = expr.eval(values);
  switch (cmp) {  // NaN compares false: an undefined value never satisfies a condition
    case NumericComparator::kLt:
      return v < 0;
    case NumericComparator::kLe:
      return v <= 0;
    case NumericComparator::kEq:
      return v == 0;
    case NumericComparator::kGe:
      return v >= 0;
    case NumericComparator::kGt:
      return v > 0;
    case NumericComparator::kNe:
      return v != 0 && !std::isnan(v);
  }
  return false;
}

namespace {

void readsAndWrites(const GroundTask& task, const GroundAction& a, std::vector<NumVarId>& reads,
                    std::vector<NumVarId>& writes) {
  for (auto c : a.num_pre) task.numericConditions()[static_cast<std::size_t>(c)].expr.collectVars(reads);
  for (const auto& e : a.num_eff) {
    e.amount.collectVars(reads);
    if (e.op != NumericAssign::kAssign) reads.push_back(e.var);
    writes.push_back(e.var);
  }
}

}  // namespace

NumVarId GroundTask::numericConflict(const GroundAction& a, const GroundAction& b) const {
  if (a.num_eff.empty() && b.num_eff.empty()) return -1;
  std::vector<NumVarId> ra, wa, rb, wb;
  readsAndWrites(*this, a, ra, wa);
  readsAndWrites(*this, b, rb, wb);
  auto meet = [](const std::vector<NumVarId>& x, const std::vector<NumVarId>& y) -> NumVarId {
    for (NumVarId v : x)
      for (NumVarId u : y)
        if (u == v) return v;
    return -1;
  };
  for (const auto* pair : {&rb, &wb})
    if (NumVarId v = meet(wa, *pair); v >= 0) return v;
  for (const auto* pair : {&ra, &wa})
    if (NumVarId v = meet(wb, *pair); v >= 0) return v;
  return -1;
}

}  // namespace asymov::symbolic
