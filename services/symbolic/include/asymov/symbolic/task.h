// GroundTask: a PDDL task after parsing, normalisation and grounding — dense fact and action ids,
// packed-bitset states, an applicability index; plus loadTask() that builds one from files.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "asymov/core/deadline.h"
#include "asymov/core/diagnostics.h"
#include "asymov/core/status.h"
#include "asymov/symbolic/numeric_ops.h"
#include "asymov/symbolic/state.h"

namespace asymov::symbolic {

// A ground atom by its original (lower-case) names.
struct FactInfo {
  std::string predicate;
  std::vector<std::string> args;
  // "(on f1 p_init_f1)".
  std::string toString() const;
};

// `when (pre, not neg_pre) then add, del` — evaluated in the state before the action.
struct ConditionalEffect {
  std::vector<FactId> pre, neg_pre, add, del;
};

// Numeric state variable: a ground function term some action changes, e.g. "(fuel plane1)".
using NumVarId = std::int32_t;

// Ground numeric expression over state variables (static functions already replaced by their values).
struct NumericExpr {
  enum class Op : std::uint8_t { kConst, kVar, kAdd, kSub, kMul, kDiv, kNeg };
  Op op = Op::kConst;
  double value = 0;                   // kConst
  NumVarId var = -1;                  // kVar
  std::vector<NumericExpr> children;  // binary ops: 2, kNeg: 1
  // Value over `values`, the variables' doubles as bit patterns (a state's numeric words); NaN when
  // a variable read has no value (undefined in PDDL 2.1) or on division by zero.
  double eval(const std::uint64_t* values) const;
  // "(* (distance a b) 2)" with variable names from `var_names`.
  std::string toString(std::span<const std::string> var_names) const;
  // Adds the variables read to `out`.
  void collectVars(std::vector<NumVarId>& out) const;
};

// `expr cmp 0` (a comparison lhs cmp rhs is stored as (lhs - rhs) cmp 0). False when undefined.
struct NumericCondition {
  NumericExpr expr;
  NumericComparator cmp = NumericComparator::kGe;
  bool holds(const std::uint64_t* values) const;
};

// `var op amount`, the amount evaluated in the state before the action (PDDL 2.1 simultaneity).
struct NumericEffect {
  NumVarId var = -1;
  NumericAssign op = NumericAssign::kAssign;
  NumericExpr amount;
};

struct GroundAction {
  std::string name;                            // schema name, lower-case
  std::vector<std::string> args;               // the schema parameters' objects
  std::vector<FactId> pre, neg_pre, add, del;  // fluent facts only
  std::vector<ConditionalEffect> cond;
  std::vector<std::int32_t> static_pre;  // indices into GroundTask::staticFacts() the action relied on
  std::vector<std::int32_t> num_pre;     // indices into GroundTask::numericConditions()
  std::vector<NumericEffect> num_eff;
  double cost = 1;
  bool internal = false;  // added by normalisation (disjunctive goal); never printed in plans
  // "(goto f1 p1 p2 ti)".
  std::string toString() const;
};

// Everything a GroundTask holds; filled by the grounder (or by hand in tests).
struct GroundTaskData {
  std::vector<FactInfo> facts;
  std::vector<GroundAction> actions;
  std::vector<FactInfo> static_facts;
  std::vector<FactId> init;  // fluent facts true initially
  std::vector<FactId> goal_pre, goal_neg;
  // Numeric fluents (PDDL 2.1 level 2): variables, their initial values (NaN = undefined), every
  // distinct condition (actions and goal refer to them by index), the goal's conditions.
  std::vector<std::string> num_vars;  // "(fuel plane1)"
  std::vector<double> num_init;
  std::vector<NumericCondition> num_conditions;
  std::vector<std::int32_t> goal_num;
  std::vector<std::string> objects;
  std::vector<std::vector<std::string>> object_types;  // per object: declared type(s) and ancestors
  bool uses_action_costs = false;
  std::string domain_name, problem_name;
};

// Immutable after construction; every const method is thread safe.
class GroundTask {
 public:
  explicit GroundTask(GroundTaskData data);

  const std::vector<FactInfo>& facts() const { return data_.facts; }
  const std::vector<GroundAction>& actions() const { return data_.actions; }
  const std::vector<FactInfo>& staticFacts() const { return data_.static_facts; }
  std::size_t numFacts() const { return data_.facts.size(); }
  std::size_t numActions() const { return data_.actions.size(); }
  const State& initialState() const { return initial_; }
  const std::vector<FactId>& goalFacts() const { return data_.goal_pre; }
  const std::vector<FactId>& goalNegatedFacts() const { return data_.goal_neg; }
  bool isGoal(const State& s) const {
    return s.testAll(data_.goal_pre) && s.testNone(data_.goal_neg) && numericHold(s, data_.goal_num);
  }

  // Numeric fluents: variables, conditions, values in a state (stored after the fact bits as the
  // bit patterns of doubles, so that packed states, hashing and equality cover them).
  std::size_t numNumericVars() const { return data_.num_vars.size(); }
  const std::vector<std::string>& numericVarNames() const { return data_.num_vars; }
  const std::vector<NumericCondition>& numericConditions() const { return data_.num_conditions; }
  const std::vector<std::int32_t>& goalNumericConditions() const { return data_.goal_num; }
  bool hasNumeric() const { return !data_.num_vars.empty() || !data_.num_conditions.empty(); }
  double numericValue(const State& s, NumVarId v) const;
  // The state's numeric words (bit patterns of the variables' doubles), for NumericExpr::eval.
  const std::uint64_t* numericWords(const State& s) const { return s.words().data() + fact_words_; }
  // Every variable's value in `s` (into `out`, resized).
  void numericValues(const State& s, std::vector<double>& out) const;
  bool numericHold(const State& s, const std::vector<std::int32_t>& conditions) const;
  // A numeric variable one of the actions changes and the other reads (in a condition or an
  // effect's amount, or by changing it relative to its value) or changes too: they cannot run at
  // the same time, nor swap. -1 when there is none.
  NumVarId numericConflict(const GroundAction& a, const GroundAction& b) const;

  // Preconditions (positive and negative) hold in `s`.
  bool isApplicable(const State& s, ActionId a) const;
  // Clears `out` and fills it with the actions applicable in `s` (deterministic order).
  void applicable(const State& s, std::vector<ActionId>& out) const;
  // The state after `a` (assumed applicable): conditional effects evaluated in `s`; adds win over deletes.
  State successor(const State& s, ActionId a) const;
  void successorInPlace(const State& s, ActionId a, State& out) const;

  // Fluent fact by names (case-insensitive); nullopt for unknown or static atoms.
  std::optional<FactId> findFact(std::string_view predicate, std::span<const std::string> args) const;
  // True if the atom is a static fact (true in every reachable state).
  bool isStaticFact(std::string_view predicate, std::span<const std::string> args) const;
  // Ground action by name and args, e.g. findAction("goto", {"f1","a","b"}); first match.
  std::optional<ActionId> findAction(std::string_view name, std::span<const std::string> args) const;
  // Actions whose preconditions or effects mention a fluent fact of `predicate` (for marking
  // "geometric" actions in the hybrid search).
  std::vector<ActionId> actionsTouching(std::string_view predicate) const;
  // Actions that add `f` (unconditionally or in a conditional effect).
  std::span<const ActionId> achievers(FactId f) const;

  const std::vector<std::string>& objects() const { return data_.objects; }
  // Declared type(s) of object i followed by all their ancestors ("object" last).
  const std::vector<std::string>& objectTypes(std::size_t i) const { return data_.object_types[i]; }
  bool objectIsOfType(std::string_view object, std::string_view type) const;

  bool usesActionCosts() const { return data_.uses_action_costs; }
  const std::string& domainName() const { return data_.domain_name; }
  const std::string& problemName() const { return data_.problem_name; }
  // Words of fact bits at the start of a state (the numeric variables' words follow).
  std::size_t factWords() const { return fact_words_; }
  // Bytes a packed state occupies.
  std::size_t bytesPerState() const { return initial_.numWords() * sizeof(std::uint64_t); }
  // Sum over a plan of the action costs.
  double planCost(std::span<const ActionId> plan) const;

 private:
  GroundTaskData data_;
  State initial_;
  std::size_t fact_words_ = 0;  // words of fact bits in a state; the numeric words follow
  std::unordered_map<std::string, FactId> fact_index_;
  std::unordered_map<std::string, std::int32_t> static_index_;
  std::unordered_map<std::string, std::int32_t> object_index_;
  // Applicability index: each action watches one precondition fact (the one with fewest watchers).
  std::vector<std::int32_t> watch_start_;  // size facts+1, CSR into watch_actions_
  std::vector<ActionId> watch_actions_;
  std::vector<ActionId> no_pre_actions_;  // actions without positive precondition
  std::vector<std::int32_t> achiever_start_;
  std::vector<ActionId> achiever_actions_;
};

// Parse + normalise + ground. Every error of the files goes into `diagnostics`
// (file:line:col: message); the returned status is INVALID_ARGUMENT then. Normalising and grounding
// stop at `deadline` (DEADLINE_EXCEEDED / CANCELLED) and at the grounder's size bounds
// (RESOURCE_EXHAUSTED; services/symbolic/README.md, "Limits").
StatusOr<std::shared_ptr<const GroundTask>> loadTask(const std::string& domain_path,
                                                     const std::string& problem_path,
                                                     Diagnostics& diagnostics,
                                                     const Deadline& deadline = Deadline::never());
// Same from in-memory text (names used in diagnostics).
StatusOr<std::shared_ptr<const GroundTask>> loadTaskFromText(
    const std::string& domain_text, const std::string& domain_name, const std::string& problem_text,
    const std::string& problem_name, Diagnostics& diagnostics, const Deadline& deadline = Deadline::never());

}  // namespace asymov::symbolic
