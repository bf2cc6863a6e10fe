// PDDL abstract syntax (un-normalised, names as strings): what the parser produces and what both the
// grounder and the independent validator read.
#pragma once

#include <map>
#include <set>
#include <string>
#include <vector>

#include "asymov/symbolic/numeric_ops.h"

namespace asymov::symbolic::pddl {

struct Location {
  int line = 0, col = 0;
};

// A variable ("?x") or an object / constant name.
struct Term {
  bool is_var = false;
  std::string name;
  Location loc;
};

// A name with its types ("either" gives several).
struct TypedName {
  std::string name;
  std::vector<std::string> types;  // never empty ("object" by default)
  Location loc;
};

// Numeric expression: a number, a function term (f a b), or + - * / over expressions ("-" with
// one operand is negation). `(total-time)` is the function "total-time" (the plan's length).
struct NumExpr {
  enum class Kind { kNumber, kFunction, kAdd, kSub, kMul, kDiv };
  Kind kind = Kind::kNumber;
  double value = 0;
  std::string function;
  std::vector<Term> args;
  std::vector<NumExpr> children;
  Location loc;
};

// Numeric comparison and effect operators of PDDL 2.1 (the ground task's own).
using Comparator = NumericComparator;
using Assign = NumericAssign;
using symbolic::assignName;
using symbolic::comparatorName;
using symbolic::negate;

struct Formula {
  enum class Kind { kTrue, kAtom, kEquals, kNot, kAnd, kOr, kImply, kExists, kForall, kCompare };
  Kind kind = Kind::kTrue;
  std::string predicate;             // kAtom
  std::vector<Term> args;            // kAtom, kEquals (2)
  std::vector<Formula> children;     // kNot (1), kAnd, kOr, kImply (2), kExists/kForall (1)
  std::vector<TypedName> vars;       // kExists, kForall
  Comparator cmp = Comparator::kEq;  // kCompare: lhs cmp rhs
  std::vector<NumExpr> operands;     // kCompare (2)
  Location loc;
};

struct Effect {
  // kIncreaseCost: (increase (total-cost) e) of :action-costs; kNumeric: any other numeric effect.
  enum class Kind { kAnd, kAdd, kDelete, kWhen, kForall, kIncreaseCost, kNumeric };
  Kind kind = Kind::kAnd;
  std::string predicate;          // kAdd, kDelete; kNumeric: the function assigned
  std::vector<Term> args;         // kAdd, kDelete; kNumeric: the function's arguments
  std::vector<Effect> children;   // kAnd, kWhen (1), kForall (1)
  Formula condition;              // kWhen
  std::vector<TypedName> vars;    // kForall
  Assign op = Assign::kIncrease;  // kNumeric
  NumExpr amount;                 // kIncreaseCost, kNumeric
  Location loc;
};

struct PredicateDecl {
  std::string name;
  std::vector<TypedName> params;
  Location loc;
};

struct ActionSchema {
  std::string name;
  std::vector<TypedName> params;
  Formula precondition;  // kTrue when absent
  Effect effect;
  Location loc;
};

struct Domain {
  std::string file;
  std::string name;
  std::set<std::string> requirements;
  std::map<std::string, std::vector<std::string>> types;  // type -> parent types ("object" is the root)
  std::vector<TypedName> constants;
  std::map<std::string, PredicateDecl> predicates;
  std::map<std::string, PredicateDecl> functions;
  std::vector<ActionSchema> actions;
  bool uses_action_costs = false;
  bool uses_numeric_fluents = false;  // :numeric-fluents or :fluents
};

struct GroundAtom {
  std::string predicate;
  std::vector<std::string> args;
  Location loc;
  bool operator<(const GroundAtom& o) const {
    return predicate != o.predicate ? predicate < o.predicate : args < o.args;
  }
};

struct Problem {
  std::string file;
  std::string name;
  std::string domain_name;
  std::vector<TypedName> objects;
  std::vector<GroundAtom> init;
  std::map<GroundAtom, double> init_numeric;  // (= (f a b) 3)
  Formula goal;
  bool minimize_total_cost = false;  // (:metric minimize (total-cost))
  // Any other (:metric minimize|maximize expr); has_metric false when absent.
  bool has_metric = false;
  bool maximize = false;
  NumExpr metric;
};

}  // namespace asymov::symbolic::pddl
