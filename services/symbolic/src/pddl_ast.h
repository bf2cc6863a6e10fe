// PDDL abstract syntax (un-normalised, names as strings): what the parser produces and what both the
// grounder and the independent validator read.
#pragma once

#include <map>
#include <set>
#include <string>
#include <vector>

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

struct Formula {
  enum class Kind { kTrue, kAtom, kEquals, kNot, kAnd, kOr, kImply, kExists, kForall };
  Kind kind = Kind::kTrue;
  std::string predicate;          // kAtom
  std::vector<Term> args;         // kAtom, kEquals (2)
  std::vector<Formula> children;  // kNot (1), kAnd, kOr, kImply (2), kExists/kForall (1)
  std::vector<TypedName> vars;    // kExists, kForall
  Location loc;
};

// Numeric expression in an `increase (total-cost) ...` effect.
struct NumExpr {
  enum class Kind { kNumber, kFunction, kAdd, kSub, kMul, kDiv };
  Kind kind = Kind::kNumber;
  double value = 0;
  std::string function;
  std::vector<Term> args;
  std::vector<NumExpr> children;
  Location loc;
};

struct Effect {
  enum class Kind { kAnd, kAdd, kDelete, kWhen, kForall, kIncreaseCost };
  Kind kind = Kind::kAnd;
  std::string predicate;         // kAdd, kDelete
  std::vector<Term> args;        // kAdd, kDelete
  std::vector<Effect> children;  // kAnd, kWhen (1), kForall (1)
  Formula condition;             // kWhen
  std::vector<TypedName> vars;   // kForall
  NumExpr amount;                // kIncreaseCost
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
  bool minimize_total_cost = false;
};

}  // namespace asymov::symbolic::pddl
