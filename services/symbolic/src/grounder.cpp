// Grounder: compiles schemas to integer form, runs the relaxed-reachability fixpoint and emits the
// GroundTaskData with fluent facts only.
#include "grounder.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <map>
#include <set>
#include <unordered_map>
#include <unordered_set>

#include "pddl_parser.h"

namespace asymov::symbolic {
namespace {

using pddl::Effect;
using pddl::Formula;
using pddl::NumExpr;

struct VecHash {
  std::size_t operator()(const std::vector<int>& v) const {
    std::uint64_t h = 0x84222325cbf29ce4ULL;
    for (int x : v) h = (h ^ static_cast<std::uint32_t>(x)) * 0x100000001b3ULL;
    return static_cast<std::size_t>(h ^ (h >> 32));
  }
};

using Clause = std::vector<int>;  // literal = atom * 2 + negated
using Dnf = std::vector<Clause>;  // {} = false, {{}} = true
constexpr std::size_t kMaxClauses = 20000;

// Argument: >= 0 object id, < 0 variable slot -(slot + 1).
// function id of (total-time) in the metric: the plan's length; its variable id in ground expressions.
constexpr int kTotalTime = -2;
constexpr NumVarId kTotalTimeVar = -3;

struct CNum {
  NumExpr::Kind kind = NumExpr::Kind::kNumber;
  double value = 0;
  int function = -1;
  std::vector<int> args;
  std::vector<CNum> children;
};

struct CFormula {
  Formula::Kind kind = Formula::Kind::kTrue;
  int pred = -1;
  std::vector<int> args;
  std::vector<CFormula> children;
  std::vector<int> slots;                        // quantified variable slots
  std::vector<const std::vector<int>*> domains;  // their objects
  pddl::Comparator cmp = pddl::Comparator::kEq;  // kCompare
  std::vector<CNum> operands;                    // kCompare (2)
};

struct CEffect {
  Effect::Kind kind = Effect::Kind::kAnd;
  int pred = -1;  // kNumeric: the function assigned
  pddl::Assign op = pddl::Assign::kIncrease;
  std::vector<int> args;
  std::vector<CEffect> children;
  CFormula condition;
  std::vector<int> slots;
  std::vector<const std::vector<int>*> domains;
  CNum amount;
};

struct JoinLiteral {
  int pred;
  std::vector<int> args;
};

struct CSchema {
  std::string name;
  pddl::Location loc;
  int num_params = 0;
  int num_slots = 0;
  std::vector<const std::vector<int>*> param_domains;
  std::vector<std::vector<char>> param_allowed;  // per param: object -> allowed
  CFormula pre;
  CEffect eff;
  std::vector<JoinLiteral> join;
  std::unordered_set<std::vector<int>, VecHash> done;
};

struct RawCond {
  Clause cond;
  std::vector<int> add, del;
  bool fired = false;
};

struct RawAction {
  int schema;
  std::vector<int> args;
  Clause pre;
  std::vector<int> add, del;
  std::vector<RawCond> cond;
  std::vector<NumericEffect> num_eff;
  double cost = 0;
  bool undefined = false;  // an effect reads a function with no value: never applicable
};

struct PendingClause {
  int schema;
  std::vector<int> args;
  Clause clause;
};

class Grounder {
 public:
  Grounder(const pddl::Domain& d, const pddl::Problem& p, Diagnostics& diag, const Deadline& deadline,
           const GroundingLimits& limits)
      : domain_(d), problem_(p), diag_(diag), types_(d), deadline_(deadline), limits_(limits) {}

  bool run(GroundTaskData& out);
  // Why run() stopped, when it was not an input error.
  const Status& stop() const { return stop_; }

 private:
  // --- limits ------------------------------------------------------------------------------------
  // True once the deadline passed (looked at every 1024 calls) or a size bound was hit; every loop
  // of the normaliser and the grounder asks, and unwinds with false.
  bool stopped() {
    if (!stop_.isOk()) return true;
    if ((++ticks_ & 0x3ff) != 0) return false;
    if (deadline_.expired())
      stop_ = deadline_.cancelled() ? cancelled("grounding cancelled")
                                    : deadlineExceeded("time limit reached while grounding");
    return !stop_.isOk();
  }
  bool overBound(std::size_t size, std::size_t bound, const char* what) {
    if (size <= bound) return false;
    stop_ = resourceExhausted("grounding stopped: more than " + std::to_string(bound) + " " + what +
                              " (the grounder's size bound)");
    return true;
  }

  // --- compilation ---------------------------------------------------------------------------
  const std::vector<int>* domainOf(const std::vector<std::string>& types) {
    std::string key;
    for (const auto& t : types) key += t + " ";
    auto it = type_domains_.find(key);
    if (it != type_domains_.end()) return it->second.get();
    auto v = std::make_unique<std::vector<int>>();
    for (int o = 0; o < static_cast<int>(object_names_.size()); ++o)
      if (types_.satisfies(object_types_[o], types)) v->push_back(o);
    auto* raw = v.get();
    type_domains_[key] = std::move(v);
    return raw;
  }

  int termArg(const pddl::Term& t, const std::map<std::string, int>& vars) {
    if (t.is_var) return -(vars.at(t.name) + 1);
    return object_ids_.at(t.name);
  }

  CFormula compileFormula(const Formula& f, std::map<std::string, int> vars, int& next_slot, int& max_slot) {
    CFormula c;
    c.kind = f.kind;
    if (f.kind == Formula::Kind::kAtom) c.pred = pred_ids_.at(f.predicate);
    for (const auto& a : f.args) c.args.push_back(termArg(a, vars));
    c.cmp = f.cmp;
    for (const auto& o : f.operands) c.operands.push_back(compileNum(o, vars));
    int saved = next_slot;
    for (const auto& v : f.vars) {
      c.slots.push_back(next_slot);
      c.domains.push_back(domainOf(v.types));
      vars[v.name] = next_slot++;
    }
    max_slot = std::max(max_slot, next_slot);
    for (const auto& ch : f.children) c.children.push_back(compileFormula(ch, vars, next_slot, max_slot));
    next_slot = saved;
    return c;
  }

  CNum compileNum(const NumExpr& e, const std::map<std::string, int>& vars) {
    CNum c;
    c.kind = e.kind;
    c.value = e.value;
    if (e.kind == NumExpr::Kind::kFunction)
      c.function = e.function == "total-time" && !function_ids_.count(e.function)
                       ? kTotalTime
                       : function_ids_.at(e.function);
    for (const auto& a : e.args) c.args.push_back(termArg(a, vars));
    for (const auto& ch : e.children) c.children.push_back(compileNum(ch, vars));
    return c;
  }

  CEffect compileEffect(const Effect& e, std::map<std::string, int> vars, int& next_slot, int& max_slot) {
    CEffect c;
    c.kind = e.kind;
    if (e.kind == Effect::Kind::kAdd || e.kind == Effect::Kind::kDelete) {
      c.pred = pred_ids_.at(e.predicate);
      fluent_pred_[static_cast<std::size_t>(c.pred)] = 1;
    }
    if (e.kind == Effect::Kind::kNumeric) {
      c.pred = function_ids_.at(e.predicate);
      c.op = e.op;
      fluent_function_[static_cast<std::size_t>(c.pred)] = 1;
    }
    for (const auto& a : e.args) c.args.push_back(termArg(a, vars));
    int saved = next_slot;
    for (const auto& v : e.vars) {
      c.slots.push_back(next_slot);
      c.domains.push_back(domainOf(v.types));
      vars[v.name] = next_slot++;
    }
    max_slot = std::max(max_slot, next_slot);
    if (e.kind == Effect::Kind::kWhen) c.condition = compileFormula(e.condition, vars, next_slot, max_slot);
    if (e.kind == Effect::Kind::kIncreaseCost || e.kind == Effect::Kind::kNumeric)
      c.amount = compileNum(e.amount, vars);
    for (const auto& ch : e.children) c.children.push_back(compileEffect(ch, vars, next_slot, max_slot));
    next_slot = saved;
    return c;
  }

  // The join only proposes bindings (every precondition is checked on each), so a few literals do;
  // more would only deepen join()'s recursion.
  static constexpr std::size_t kMaxJoinLiterals = 32;
  static void collectJoin(const CFormula& f, int num_params, std::vector<JoinLiteral>& out) {
    if (out.size() >= kMaxJoinLiterals) return;
    if (f.kind == Formula::Kind::kAnd) {
      for (const auto& c : f.children) collectJoin(c, num_params, out);
    } else if (f.kind == Formula::Kind::kAtom) {
      for (int a : f.args)
        if (a < 0 && -(a + 1) >= num_params) return;
      out.push_back({f.pred, f.args});
    }
  }

  // --- atoms -----------------------------------------------------------------------------------
  int atomId(int pred, const std::vector<int>& args) {
    key_.assign(1, pred);
    key_.insert(key_.end(), args.begin(), args.end());
    auto it = atom_index_.find(key_);
    if (it != atom_index_.end()) return it->second;
    int id = static_cast<int>(atom_key_.size());
    atom_index_.emplace(key_, id);
    atom_key_.push_back(key_);
    discovered_.push_back(0);
    in_init_.push_back(0);
    pending_.emplace_back();
    return id;
  }
  int findAtom(int pred, const std::vector<int>& args) {
    key_.assign(1, pred);
    key_.insert(key_.end(), args.begin(), args.end());
    auto it = atom_index_.find(key_);
    return it == atom_index_.end() ? -1 : it->second;
  }
  void resolve(const std::vector<int>& args, const std::vector<int>& binding, std::vector<int>& out) {
    out.clear();
    for (int a : args) out.push_back(a >= 0 ? a : binding[static_cast<std::size_t>(-(a + 1))]);
  }

  void discover(int atom) {
    if (discovered_[static_cast<std::size_t>(atom)]) return;
    discovered_[static_cast<std::size_t>(atom)] = 1;
    queue_.push_back(atom);
  }

  // --- DNF ---------------------------------------------------------------------------------------
  bool product(const Dnf& a, const Dnf& b, Dnf& out) {
    out.clear();
    for (const auto& x : a)
      for (const auto& y : b) {
        if (stopped()) return false;
        Clause c = x;
        c.insert(c.end(), y.begin(), y.end());
        std::sort(c.begin(), c.end());
        c.erase(std::unique(c.begin(), c.end()), c.end());
        bool contradiction = false;
        for (std::size_t i = 1; i < c.size(); ++i)
          if ((c[i] ^ 1) == c[i - 1]) contradiction = true;
        if (contradiction) continue;
        out.push_back(std::move(c));
        if (out.size() > kMaxClauses) return false;
      }
    return true;
  }

  bool dnf(const CFormula& f, bool neg, std::vector<int>& binding, Dnf& out) {
    using K = Formula::Kind;
    out.clear();
    if (stopped()) return false;
    switch (f.kind) {
      case K::kTrue:
        if (!neg) out.emplace_back();
        return true;
      case K::kEquals: {
        int a = f.args[0] >= 0 ? f.args[0] : binding[static_cast<std::size_t>(-(f.args[0] + 1))];
        int b = f.args[1] >= 0 ? f.args[1] : binding[static_cast<std::size_t>(-(f.args[1] + 1))];
        if ((a == b) != neg) out.emplace_back();
        return true;
      }
      case K::kAtom: {
        resolve(f.args, binding, args_scratch_);
        if (!fluent_pred_[static_cast<std::size_t>(f.pred)]) {
          int id = findAtom(f.pred, args_scratch_);
          bool truth = id >= 0 && in_init_[static_cast<std::size_t>(id)];
          if (truth != neg) {
            out.emplace_back();
            if (truth) out.back().push_back(id * 2);  // static atom relied on (filtered later)
          }
          return true;
        }
        int id = atomId(f.pred, args_scratch_);
        out.push_back({id * 2 + (neg ? 1 : 0)});
        return true;
      }
      case K::kCompare: {
        NumericExpr lhs = groundNum(f.operands[0], binding);
        NumericExpr rhs = groundNum(f.operands[1], binding);
        NumericCondition c;
        c.expr = fold(NumericExpr::Op::kSub, std::move(lhs), std::move(rhs));
        c.cmp = neg ? negate(f.cmp) : f.cmp;
        if (c.expr.op == NumericExpr::Op::kConst) {
          // Static: decided now (an undefined value satisfies neither the comparison nor its negation).
          if (c.holds(nullptr)) out.emplace_back();
          return true;
        }
        out.push_back({conditionAtom(std::move(c)) * 2});
        return true;
      }
      case K::kNot:
        return dnf(f.children[0], !neg, binding, out);
      case K::kImply: {
        // a -> b  ==  (not a) or b
        CFormula tmp;
        tmp.kind = K::kOr;
        CFormula na;
        na.kind = K::kNot;
        na.children.push_back(f.children[0]);
        tmp.children.push_back(std::move(na));
        tmp.children.push_back(f.children[1]);
        return dnf(tmp, neg, binding, out);
      }
      case K::kAnd:
      case K::kOr: {
        bool conj = (f.kind == K::kAnd) != neg;
        if (conj) out.emplace_back();
        Dnf child, next;
        for (const auto& c : f.children) {
          if (!dnf(c, neg, binding, child)) return false;
          if (conj) {
            if (!product(out, child, next)) return false;
            out.swap(next);
            if (out.empty()) return true;
          } else {
            for (auto& cl : child) out.push_back(std::move(cl));
            if (out.size() > kMaxClauses) return false;
          }
        }
        return true;
      }
      case K::kExists:
      case K::kForall: {
        bool conj = (f.kind == K::kForall) != neg;
        if (conj) out.emplace_back();
        Dnf child, next;
        bool ok = true;
        forEachAssignment(f.slots, f.domains, binding, [&]() {
          if (!ok || (conj && out.empty())) return;
          if (!dnf(f.children[0], neg, binding, child)) {
            ok = false;
            return;
          }
          if (conj) {
            if (!product(out, child, next)) ok = false;
            out.swap(next);
          } else {
            for (auto& cl : child) out.push_back(std::move(cl));
            if (out.size() > kMaxClauses) ok = false;
          }
        });
        return ok && stop_.isOk();  // a stop mid-enumeration leaves `out` incomplete
      }
    }
    return true;
  }

  // Calls fn() with every assignment of `domains` to `slots` (the last slot varies fastest);
  // iterative, so that a quantifier's many variables cost no stack.
  template <typename Fn>
  void forEachAssignment(const std::vector<int>& slots, const std::vector<const std::vector<int>*>& domains,
                         std::vector<int>& binding, Fn&& fn) {
    const std::size_t n = slots.size();
    for (std::size_t i = 0; i < n; ++i) {
      if (domains[i]->empty()) return;
      binding[static_cast<std::size_t>(slots[i])] = domains[i]->front();
    }
    std::vector<std::size_t> index(n, 0);
    while (true) {
      if (stopped()) return;
      fn();
      std::size_t i = n;
      while (true) {
        if (i == 0) return;  // every assignment done (or there were no slots)
        --i;
        const auto& domain = *domains[i];
        auto& slot = binding[static_cast<std::size_t>(slots[i])];
        if (++index[i] < domain.size()) {
          slot = domain[index[i]];
          break;
        }
        index[i] = 0;
        slot = domain.front();
      }
    }
  }

  // --- numeric fluents -------------------------------------------------------------------------
  static NumericExpr constant(double v) {
    NumericExpr e;
    e.value = v;
    return e;
  }

  // a op b, folded to a constant when both are.
  static NumericExpr fold(NumericExpr::Op op, NumericExpr a, NumericExpr b) {
    NumericExpr e;
    e.op = op;
    e.children.push_back(std::move(a));
    e.children.push_back(std::move(b));
    if (e.children[0].op == NumericExpr::Op::kConst && e.children[1].op == NumericExpr::Op::kConst)
      return constant(e.eval(nullptr));
    return e;
  }

  // The state variable of a fluent function term, created on first use.
  NumVarId numVar(const std::vector<int>& key) {
    auto it = num_var_index_.find(key);
    if (it != num_var_index_.end()) return it->second;
    auto id = static_cast<NumVarId>(num_var_keys_.size());
    num_var_index_.emplace(key, id);
    num_var_keys_.push_back(key);
    return id;
  }

  // Ground expression: fluent function terms become variables, static ones their :init values
  // (NaN when they have none), constants folded. (total-time) becomes kTotalTimeVar.
  NumericExpr groundNum(const CNum& n, const std::vector<int>& binding) {
    switch (n.kind) {
      case NumExpr::Kind::kNumber:
        return constant(n.value);
      case NumExpr::Kind::kFunction: {
        if (n.function == kTotalTime) {
          NumericExpr e;
          e.op = NumericExpr::Op::kVar;
          e.var = kTotalTimeVar;
          return e;
        }
        std::vector<int> key{n.function};
        for (int a : n.args) key.push_back(a >= 0 ? a : binding[static_cast<std::size_t>(-(a + 1))]);
        if (fluent_function_[static_cast<std::size_t>(n.function)]) {
          NumericExpr e;
          e.op = NumericExpr::Op::kVar;
          e.var = numVar(key);
          return e;
        }
        auto it = function_values_.find(key);
        return constant(it == function_values_.end() ? std::nan("") : it->second);
      }
      case NumExpr::Kind::kSub:
        if (n.children.size() == 1) {
          NumericExpr c = groundNum(n.children[0], binding);
          if (c.op == NumericExpr::Op::kConst) return constant(-c.value);
          NumericExpr e;
          e.op = NumericExpr::Op::kNeg;
          e.children.push_back(std::move(c));
          return e;
        }
        [[fallthrough]];
      case NumExpr::Kind::kAdd:
      case NumExpr::Kind::kMul:
      case NumExpr::Kind::kDiv: {
        const NumericExpr::Op op = n.kind == NumExpr::Kind::kAdd   ? NumericExpr::Op::kAdd
                                   : n.kind == NumExpr::Kind::kSub ? NumericExpr::Op::kSub
                                   : n.kind == NumExpr::Kind::kMul ? NumericExpr::Op::kMul
                                                                   : NumericExpr::Op::kDiv;
        NumericExpr acc = groundNum(n.children[0], binding);
        for (std::size_t i = 1; i < n.children.size(); ++i)
          acc = fold(op, std::move(acc), groundNum(n.children[i], binding));
        return acc;
      }
    }
    return constant(std::nan(""));
  }

  bool readsFluent(const CNum& n) const {
    if (n.kind == NumExpr::Kind::kFunction && n.function >= 0 &&
        fluent_function_[static_cast<std::size_t>(n.function)])
      return true;
    for (const auto& c : n.children)
      if (readsFluent(c)) return true;
    return false;
  }

  // The pseudo-atom standing for a numeric condition in clauses (always "reached" while grounding:
  // the relaxed reachability of the grounder ignores numbers).
  int conditionAtom(NumericCondition c) {
    std::string k = std::to_string(static_cast<int>(c.cmp)) + " " + c.expr.toString({});
    auto it = condition_index_.find(k);
    int index;
    if (it != condition_index_.end()) {
      index = it->second;
    } else {
      index = static_cast<int>(conditions_.size());
      condition_index_.emplace(std::move(k), index);
      conditions_.push_back(std::move(c));
    }
    int atom = atomId(condition_pred_, {index});
    if (static_cast<std::size_t>(atom) >= condition_of_atom_.size()) condition_of_atom_.resize(atom + 1, -1);
    condition_of_atom_[static_cast<std::size_t>(atom)] = index;
    discover(atom);
    return atom;
  }
  int conditionOf(std::size_t atom) const {
    return atom < condition_of_atom_.size() ? condition_of_atom_[atom] : -1;
  }

  // `e` as sum(coef[v] * v) + constant, each term scaled by `scale`; false when not linear.
  static bool linear(const NumericExpr& e, double scale, std::map<NumVarId, double>& coef,
                     double& constant_part) {
    using Op = NumericExpr::Op;
    switch (e.op) {
      case Op::kConst:
        constant_part += scale * e.value;
        return true;
      case Op::kVar:
        coef[e.var] += scale;
        return true;
      case Op::kNeg:
        return linear(e.children[0], -scale, coef, constant_part);
      case Op::kAdd:
      case Op::kSub:
        return linear(e.children[0], scale, coef, constant_part) &&
               linear(e.children[1], e.op == Op::kSub ? -scale : scale, coef, constant_part);
      case Op::kMul:
        if (e.children[0].op == Op::kConst)
          return linear(e.children[1], scale * e.children[0].value, coef, constant_part);
        if (e.children[1].op == Op::kConst)
          return linear(e.children[0], scale * e.children[1].value, coef, constant_part);
        return false;
      case Op::kDiv:
        if (e.children[1].op == Op::kConst && e.children[1].value != 0)
          return linear(e.children[0], scale / e.children[1].value, coef, constant_part);
        return false;
    }
    return false;
  }

  static void remapVars(NumericExpr& e, const std::vector<NumVarId>& to) {
    if (e.op == NumericExpr::Op::kVar) e.var = to[static_cast<std::size_t>(e.var)];
    for (auto& c : e.children) remapVars(c, to);
  }

  std::string functionTermName(const std::vector<int>& key) const {
    std::string s = "(" + function_names_[static_cast<std::size_t>(key[0])];
    for (std::size_t i = 1; i < key.size(); ++i) s += " " + object_names_[static_cast<std::size_t>(key[i])];
    return s + ")";
  }

  // Numeric part of the output: action costs from a linear metric, variables that no condition
  // reads (directly or through another variable's effects) removed from the state (a counter such as
  // (fuel-used) only feeds the metric: keeping it would make every path a new state), variables and
  // conditions renumbered densely.
  void finishNumeric(GroundTaskData& out);

  // --- effects -------------------------------------------------------------------------------------
  struct EffectGroup {
    Dnf cond;
    std::vector<int> add, del;
  };

  double evalNum(const CNum& n, const std::vector<int>& binding, bool& ok) {
    switch (n.kind) {
      case NumExpr::Kind::kNumber:
        return n.value;
      case NumExpr::Kind::kFunction: {
        std::vector<int> key{n.function};
        for (int a : n.args) key.push_back(a >= 0 ? a : binding[static_cast<std::size_t>(-(a + 1))]);
        auto it = function_values_.find(key);
        if (it == function_values_.end()) {
          ok = false;
          missing_function_ = key;
          return 0;
        }
        return it->second;
      }
      case NumExpr::Kind::kAdd: {
        double s = 0;
        for (const auto& c : n.children) s += evalNum(c, binding, ok);
        return s;
      }
      case NumExpr::Kind::kSub: {
        if (n.children.size() == 1) return -evalNum(n.children[0], binding, ok);
        double s = evalNum(n.children[0], binding, ok);
        for (std::size_t i = 1; i < n.children.size(); ++i) s -= evalNum(n.children[i], binding, ok);
        return s;
      }
      case NumExpr::Kind::kMul: {
        double s = 1;
        for (const auto& c : n.children) s *= evalNum(c, binding, ok);
        return s;
      }
      case NumExpr::Kind::kDiv: {
        double s = evalNum(n.children[0], binding, ok);
        for (std::size_t i = 1; i < n.children.size(); ++i) s /= evalNum(n.children[i], binding, ok);
        return s;
      }
    }
    return 0;
  }

  bool flattenEffect(const CEffect& e, std::vector<int>& binding, int group, std::vector<EffectGroup>& groups,
                     RawAction& act) {
    switch (e.kind) {
      case Effect::Kind::kAnd:
        for (const auto& c : e.children)
          if (!flattenEffect(c, binding, group, groups, act)) return false;
        return true;
      case Effect::Kind::kAdd:
      case Effect::Kind::kDelete: {
        resolve(e.args, binding, args_scratch_);
        int id = atomId(e.pred, args_scratch_);
        auto& list = group < 0 ? (e.kind == Effect::Kind::kAdd ? act.add : act.del)
                               : (e.kind == Effect::Kind::kAdd ? groups[static_cast<std::size_t>(group)].add
                                                               : groups[static_cast<std::size_t>(group)].del);
        list.push_back(id);
        return true;
      }
      case Effect::Kind::kForall: {
        bool ok = true;
        forEachAssignment(e.slots, e.domains, binding, [&]() {
          if (ok) ok = flattenEffect(e.children[0], binding, group, groups, act);
        });
        return ok && stop_.isOk();
      }
      case Effect::Kind::kWhen: {
        Dnf cond, merged;
        if (!dnf(e.condition, false, binding, cond)) return false;
        if (group >= 0) {
          Dnf outer = groups[static_cast<std::size_t>(group)].cond;
          if (!product(outer, cond, merged)) return false;
          cond.swap(merged);
        }
        if (cond.empty()) return true;  // never fires
        groups.push_back({std::move(cond), {}, {}});
        return flattenEffect(e.children[0], binding, static_cast<int>(groups.size()) - 1, groups, act);
      }
      case Effect::Kind::kNumeric: {
        if (group >= 0) {
          diag_.error(domain_.file, current_->loc.line, current_->loc.col,
                      "conditional numeric effects are not supported (action '" + current_->name + "')");
          return false;
        }
        resolve(e.args, binding, args_scratch_);
        std::vector<int> key{e.pred};
        key.insert(key.end(), args_scratch_.begin(), args_scratch_.end());
        NumericEffect ne;
        ne.var = numVar(key);
        ne.op = e.op;
        ne.amount = groundNum(e.amount, binding);
        if (ne.amount.op == NumericExpr::Op::kConst && std::isnan(ne.amount.value)) act.undefined = true;
        act.num_eff.push_back(std::move(ne));
        return true;
      }
      case Effect::Kind::kIncreaseCost: {
        if (readsFluent(e.amount)) {
          diag_.error(domain_.file, current_->loc.line, current_->loc.col,
                      "action '" + current_->name +
                          "' increases (total-cost) by an amount that changes from state to state "
                          "(state-dependent action costs are not supported)");
          return false;
        }
        bool ok = true;
        double v = evalNum(e.amount, binding, ok);
        if (!ok) {
          std::string s = "(" + function_names_[static_cast<std::size_t>(missing_function_[0])];
          for (std::size_t i = 1; i < missing_function_.size(); ++i)
            s += " " + object_names_[static_cast<std::size_t>(missing_function_[i])];
          diag_.error(problem_.file, 0, 0,
                      "action '" + current_->name + "' (" + domain_.file + ":" +
                          std::to_string(current_->loc.line) + ") has cost " + s +
                          ") which has no value in :init");
          return false;
        }
        if (group >= 0) {
          diag_.error(domain_.file, current_->loc.line, current_->loc.col,
                      "conditional action costs are not supported (action '" + current_->name + "')");
          return false;
        }
        if (v < 0) {
          diag_.error(domain_.file, current_->loc.line, current_->loc.col,
                      "negative action cost " + std::to_string(v) + " in action '" + current_->name + "'");
          return false;
        }
        act.cost += v;
        return true;
      }
    }
    return true;
  }

  // --- reachability ----------------------------------------------------------------------------
  int firstMissing(const Clause& c) const {
    for (int lit : c)
      if (!(lit & 1) && !discovered_[static_cast<std::size_t>(lit >> 1)]) return lit >> 1;
    return -1;
  }

  bool processBinding(int s, std::vector<int>& binding) {
    CSchema& sc = schemas_[static_cast<std::size_t>(s)];
    if (stopped()) return false;
    std::vector<int> params(binding.begin(), binding.begin() + sc.num_params);
    if (!sc.done.insert(params).second) return true;
    if (overBound(++bindings_, limits_.max_bindings, "action parameter bindings")) return false;
    Dnf pre;
    if (!dnf(sc.pre, false, binding, pre)) {
      if (stop_.isOk())
        diag_.error(domain_.file, sc.loc.line, sc.loc.col,
                    "precondition of action '" + sc.name + "' is too large to normalise");
      return false;
    }
    for (auto& clause : pre) {
      int miss = firstMissing(clause);
      if (miss < 0) {
        if (!instantiate(s, params, clause)) return false;
      } else {
        pending_clauses_.push_back({s, params, std::move(clause)});
        pending_[static_cast<std::size_t>(miss)].push_back(static_cast<int>(pending_clauses_.size() - 1) * 2);
      }
    }
    return true;
  }

  bool instantiate(int s, const std::vector<int>& params, const Clause& clause) {
    CSchema& sc = schemas_[static_cast<std::size_t>(s)];
    current_ = &sc;
    RawAction act;
    act.schema = s;
    act.args = params;
    act.pre = clause;
    std::vector<int> binding(static_cast<std::size_t>(sc.num_slots), -1);
    std::copy(params.begin(), params.end(), binding.begin());
    std::vector<EffectGroup> groups;
    if (!flattenEffect(sc.eff, binding, -1, groups, act)) return false;
    for (auto& g : groups) {
      if (g.add.empty() && g.del.empty()) continue;
      if (g.cond.size() == 1 && g.cond[0].empty()) {  // condition always true
        act.add.insert(act.add.end(), g.add.begin(), g.add.end());
        act.del.insert(act.del.end(), g.del.begin(), g.del.end());
        continue;
      }
      for (auto& c : g.cond) act.cond.push_back({std::move(c), g.add, g.del, false});
    }
    if (!domain_.uses_action_costs) act.cost = 1;
    if (overBound(actions_.size() + 1, limits_.max_actions, "ground actions")) return false;
    int idx = static_cast<int>(actions_.size());
    actions_.push_back(std::move(act));
    RawAction& a = actions_.back();
    for (int f : a.add) discover(f);
    for (std::size_t k = 0; k < a.cond.size(); ++k) checkCond(idx, static_cast<int>(k));
    return true;
  }

  void checkCond(int action, int k) {
    RawCond& c = actions_[static_cast<std::size_t>(action)].cond[static_cast<std::size_t>(k)];
    int miss = firstMissing(c.cond);
    if (miss < 0) {
      c.fired = true;
      for (int f : c.add) discover(f);
    } else {
      pending_conds_.push_back({action, k});
      pending_[static_cast<std::size_t>(miss)].push_back(static_cast<int>(pending_conds_.size() - 1) * 2 + 1);
    }
  }

  bool join(int s, std::size_t lit_index, std::size_t skip, std::vector<int>& binding) {
    CSchema& sc = schemas_[static_cast<std::size_t>(s)];
    if (lit_index == skip) return join(s, lit_index + 1, skip, binding);
    if (lit_index >= sc.join.size()) return enumerateFree(s, 0, binding);
    const JoinLiteral& lit = sc.join[lit_index];
    // Candidates: reached atoms of the predicate, narrowed by the first bound argument if any.
    const std::vector<int>* candidates = &reached_by_pred_[static_cast<std::size_t>(lit.pred)];
    for (std::size_t i = 0; i < lit.args.size(); ++i) {
      int a = lit.args[i];
      int o = a >= 0 ? a : binding[static_cast<std::size_t>(-(a + 1))];
      if (o < 0) continue;
      auto it = reached_by_arg_.find(argKey(lit.pred, i, o));
      if (it == reached_by_arg_.end()) return true;
      candidates = &it->second;
      break;
    }
    const auto& atoms = *candidates;
    std::size_t n = atoms.size();
    std::vector<int> assigned;
    for (std::size_t k = 0; k < n; ++k) {
      if (stopped()) return false;
      int atom = atoms[k];
      assigned.clear();
      if (unify(sc, lit, atom, binding, assigned)) {
        if (!join(s, lit_index + 1, skip, binding)) return false;
      }
      for (int slot : assigned) binding[static_cast<std::size_t>(slot)] = -1;
    }
    return true;
  }

  bool unify(const CSchema& sc, const JoinLiteral& lit, int atom, std::vector<int>& binding,
             std::vector<int>& assigned) {
    const auto& key = atom_key_[static_cast<std::size_t>(atom)];
    for (std::size_t i = 0; i < lit.args.size(); ++i) {
      int a = lit.args[i];
      int o = key[i + 1];
      if (a >= 0) {
        if (a != o) return false;
        continue;
      }
      std::size_t slot = static_cast<std::size_t>(-(a + 1));
      if (binding[slot] >= 0) {
        if (binding[slot] != o) return false;
        continue;
      }
      if (!sc.param_allowed[slot][static_cast<std::size_t>(o)]) return false;
      binding[slot] = o;
      assigned.push_back(static_cast<int>(slot));
    }
    return true;
  }

  bool enumerateFree(int s, int param, std::vector<int>& binding) {
    CSchema& sc = schemas_[static_cast<std::size_t>(s)];
    while (param < sc.num_params && binding[static_cast<std::size_t>(param)] >= 0) ++param;
    if (param >= sc.num_params) return processBinding(s, binding);
    for (int o : *sc.param_domains[static_cast<std::size_t>(param)]) {
      if (stopped()) return false;
      binding[static_cast<std::size_t>(param)] = o;
      if (!enumerateFree(s, param + 1, binding)) return false;
    }
    binding[static_cast<std::size_t>(param)] = -1;
    return true;
  }

  bool popAtom(int atom) {
    int pred = atom_key_[static_cast<std::size_t>(atom)][0];
    reached_by_pred_[static_cast<std::size_t>(pred)].push_back(atom);
    {
      const auto& key = atom_key_[static_cast<std::size_t>(atom)];
      for (std::size_t i = 1; i < key.size(); ++i)
        reached_by_arg_[argKey(pred, i - 1, key[i])].push_back(atom);
    }
    // Pending clauses / conditional effects waiting for this atom.
    std::vector<int> waiting;
    waiting.swap(pending_[static_cast<std::size_t>(atom)]);
    for (int item : waiting) {
      if (item & 1) {
        auto [action, k] = pending_conds_[static_cast<std::size_t>(item >> 1)];
        checkCond(action, k);
      } else {
        PendingClause& pc = pending_clauses_[static_cast<std::size_t>(item >> 1)];
        int miss = firstMissing(pc.clause);
        if (miss < 0) {
          if (!instantiate(pc.schema, pc.args, pc.clause)) return false;
        } else {
          pending_[static_cast<std::size_t>(miss)].push_back(item);
        }
      }
    }
    // Joins triggered by this atom.
    for (auto [s, li] : triggers_[static_cast<std::size_t>(pred)]) {
      CSchema& sc = schemas_[static_cast<std::size_t>(s)];
      std::vector<int> binding(static_cast<std::size_t>(sc.num_slots), -1);
      std::vector<int> assigned;
      if (!unify(sc, sc.join[li], atom, binding, assigned)) continue;
      if (!join(s, 0, li, binding)) return false;
    }
    return true;
  }

  const pddl::Domain& domain_;
  const pddl::Problem& problem_;
  Diagnostics& diag_;
  pddl::TypeTable types_;

  std::vector<std::string> object_names_;
  std::vector<std::vector<std::string>> object_types_;
  std::map<std::string, int> object_ids_;
  std::map<std::string, std::unique_ptr<std::vector<int>>> type_domains_;
  std::vector<std::string> pred_names_, function_names_;
  std::map<std::string, int> pred_ids_, function_ids_;
  std::vector<char> fluent_pred_, fluent_function_;
  // Numeric fluents: variables by key (function, args...), conditions (deduplicated by text) and
  // the pseudo-atoms (predicate condition_pred_, one argument: the condition's index) they use.
  std::unordered_map<std::vector<int>, NumVarId, VecHash> num_var_index_;
  std::vector<std::vector<int>> num_var_keys_;
  std::unordered_map<std::string, int> condition_index_;
  std::vector<NumericCondition> conditions_;
  std::vector<int> condition_of_atom_;
  int condition_pred_ = -1;
  std::unordered_map<std::vector<int>, double, VecHash> function_values_;
  std::vector<int> missing_function_;

  std::vector<CSchema> schemas_;
  const CSchema* current_ = nullptr;
  std::vector<std::vector<std::pair<int, std::size_t>>> triggers_;  // pred -> (schema, join literal)

  std::unordered_map<std::vector<int>, int, VecHash> atom_index_;
  std::vector<std::vector<int>> atom_key_;
  std::vector<char> discovered_, in_init_;
  std::vector<std::vector<int>> pending_;
  std::vector<std::vector<int>> reached_by_pred_;
  static std::uint64_t argKey(int pred, std::size_t pos, int obj) {
    return (static_cast<std::uint64_t>(pred) << 40) | (static_cast<std::uint64_t>(pos) << 32) |
           static_cast<std::uint32_t>(obj);
  }
  std::unordered_map<std::uint64_t, std::vector<int>> reached_by_arg_;  // (pred, position, object) -> atoms
  std::deque<int> queue_;
  std::vector<PendingClause> pending_clauses_;
  std::vector<std::pair<int, int>> pending_conds_;
  std::vector<RawAction> actions_;
  std::vector<int> key_, args_scratch_;

  Deadline deadline_;
  GroundingLimits limits_;
  Status stop_;
  std::uint64_t ticks_ = 0;
  std::size_t bindings_ = 0;
};

bool Grounder::run(GroundTaskData& out) {
  std::size_t errors_before = diag_.size();
  // Objects: domain constants, then problem objects.
  auto addObject = [&](const pddl::TypedName& o) {
    if (object_ids_.count(o.name)) return;
    object_ids_[o.name] = static_cast<int>(object_names_.size());
    object_names_.push_back(o.name);
    object_types_.push_back(o.types);
  };
  for (const auto& c : domain_.constants) addObject(c);
  for (const auto& o : problem_.objects) addObject(o);
  for (const auto& [name, decl] : domain_.predicates) {
    pred_ids_[name] = static_cast<int>(pred_names_.size());
    pred_names_.push_back(name);
  }
  for (const auto& [name, decl] : domain_.functions) {
    function_ids_[name] = static_cast<int>(function_names_.size());
    function_names_.push_back(name);
  }
  condition_pred_ = static_cast<int>(pred_names_.size());
  fluent_pred_.assign(pred_names_.size() + 1, 0);
  fluent_function_.assign(function_names_.size(), 0);
  for (const auto& [atom, value] : problem_.init_numeric) {
    if (atom.predicate == "total-cost" && domain_.uses_action_costs) continue;
    std::vector<int> key{function_ids_.at(atom.predicate)};
    for (const auto& a : atom.args) key.push_back(object_ids_.at(a));
    function_values_[key] = value;
  }

  // Compile schemas (effects first: they decide which predicates are fluent).
  for (const auto& a : domain_.actions) {
    CSchema sc;
    sc.name = a.name;
    sc.loc = a.loc;
    sc.num_params = static_cast<int>(a.params.size());
    std::map<std::string, int> vars;
    for (int i = 0; i < sc.num_params; ++i) {
      vars[a.params[static_cast<std::size_t>(i)].name] = i;
      sc.param_domains.push_back(domainOf(a.params[static_cast<std::size_t>(i)].types));
      std::vector<char> allowed(object_names_.size(), 0);
      for (int o : *sc.param_domains.back()) allowed[static_cast<std::size_t>(o)] = 1;
      sc.param_allowed.push_back(std::move(allowed));
    }
    int next = sc.num_params, max_slot = sc.num_params;
    sc.eff = compileEffect(a.effect, vars, next, max_slot);
    next = sc.num_params;
    sc.pre = compileFormula(a.precondition, vars, next, max_slot);
    sc.num_slots = max_slot;
    collectJoin(sc.pre, sc.num_params, sc.join);
    schemas_.push_back(std::move(sc));
  }
  triggers_.assign(pred_names_.size() + 1, {});
  reached_by_pred_.assign(pred_names_.size() + 1, {});
  for (int s = 0; s < static_cast<int>(schemas_.size()); ++s)
    for (std::size_t li = 0; li < schemas_[static_cast<std::size_t>(s)].join.size(); ++li)
      triggers_[static_cast<std::size_t>(schemas_[static_cast<std::size_t>(s)].join[li].pred)].push_back(
          {s, li});

  // Initial atoms.
  for (const auto& g : problem_.init) {
    std::vector<int> args;
    for (const auto& a : g.args) args.push_back(object_ids_.at(a));
    int id = atomId(pred_ids_.at(g.predicate), args);
    in_init_[static_cast<std::size_t>(id)] = 1;
    discover(id);
  }
  // Schemas without join literals: all typed instantiations once.
  for (int s = 0; s < static_cast<int>(schemas_.size()); ++s) {
    if (!schemas_[static_cast<std::size_t>(s)].join.empty()) continue;
    std::vector<int> binding(static_cast<std::size_t>(schemas_[static_cast<std::size_t>(s)].num_slots), -1);
    if (!enumerateFree(s, 0, binding)) return false;
  }
  while (!queue_.empty()) {
    if (stopped() || overBound(atom_key_.size(), limits_.max_atoms, "atoms")) return false;
    int atom = queue_.front();
    queue_.pop_front();
    if (!popAtom(atom)) return false;
  }
  if (diag_.size() != errors_before) return false;

  // Fluent facts: reachable and changeable.
  std::size_t num_atoms = atom_key_.size();
  std::vector<char> added(num_atoms, 0), deleted(num_atoms, 0);
  for (const auto& a : actions_) {
    for (int f : a.add) added[static_cast<std::size_t>(f)] = 1;
    for (int f : a.del) deleted[static_cast<std::size_t>(f)] = 1;
    for (const auto& c : a.cond) {
      if (!c.fired) continue;
      for (int f : c.add) added[static_cast<std::size_t>(f)] = 1;
      for (int f : c.del) deleted[static_cast<std::size_t>(f)] = 1;
    }
  }
  // 0 = never true, 1 = always true (static), 2 = fluent.
  std::vector<char> status(num_atoms, 0);
  std::vector<int> fact_of(num_atoms, -1), static_of(num_atoms, -1);
  auto atomInfo = [&](int atom) {
    const auto& key = atom_key_[static_cast<std::size_t>(atom)];
    FactInfo fi;
    fi.predicate = pred_names_[static_cast<std::size_t>(key[0])];
    for (std::size_t i = 1; i < key.size(); ++i)
      fi.args.push_back(object_names_[static_cast<std::size_t>(key[i])]);
    return fi;
  };
  for (std::size_t a = 0; a < num_atoms; ++a) {
    bool init = in_init_[a];
    if (!discovered_[a]) continue;
    if ((added[a] && !init) || (deleted[a] && init)) {
      status[a] = 2;
      fact_of[a] = static_cast<int>(out.facts.size());
      out.facts.push_back(atomInfo(static_cast<int>(a)));
    } else if (init) {
      status[a] = 1;
      static_of[a] = static_cast<int>(out.static_facts.size());
      out.static_facts.push_back(atomInfo(static_cast<int>(a)));
    }
  }
  // Translates a clause; false if it can never hold.
  auto translate = [&](const Clause& c, std::vector<FactId>& pos, std::vector<FactId>& neg,
                       std::vector<std::int32_t>* statics, std::vector<std::int32_t>& numeric) {
    for (int lit : c) {
      std::size_t atom = static_cast<std::size_t>(lit >> 1);
      bool negated = lit & 1;
      if (int cond = conditionOf(atom); cond >= 0) {
        numeric.push_back(cond);       // always positive: negations were folded into the comparator
      } else if (atom >= num_atoms) {  // first seen after reachability (e.g. in the goal): never true
        if (!negated) return false;
      } else if (status[atom] == 2) {
        (negated ? neg : pos).push_back(fact_of[atom]);
      } else if (status[atom] == 1) {
        if (negated) return false;
        if (statics) statics->push_back(static_of[atom]);
      } else if (!negated) {
        return false;
      }
    }
    return true;
  };
  auto fluentList = [&](const std::vector<int>& atoms, std::vector<FactId>& outl) {
    for (int f : atoms)
      if (status[static_cast<std::size_t>(f)] == 2) outl.push_back(fact_of[static_cast<std::size_t>(f)]);
    std::sort(outl.begin(), outl.end());
    outl.erase(std::unique(outl.begin(), outl.end()), outl.end());
  };
  for (const auto& a : actions_) {
    GroundAction ga;
    ga.name = schemas_[static_cast<std::size_t>(a.schema)].name;
    for (int o : a.args) ga.args.push_back(object_names_[static_cast<std::size_t>(o)]);
    if (a.undefined || !translate(a.pre, ga.pre, ga.neg_pre, &ga.static_pre, ga.num_pre)) continue;
    ga.num_eff = a.num_eff;
    fluentList(a.add, ga.add);
    fluentList(a.del, ga.del);
    for (const auto& c : a.cond) {
      if (!c.fired) continue;
      ConditionalEffect ce;
      std::vector<std::int32_t> numeric;
      if (!translate(c.cond, ce.pre, ce.neg_pre, nullptr, numeric)) continue;
      if (!numeric.empty()) {
        diag_.error(domain_.file, schemas_[static_cast<std::size_t>(a.schema)].loc.line,
                    schemas_[static_cast<std::size_t>(a.schema)].loc.col,
                    "numeric conditions in conditional effects are not supported (action '" + ga.name + "')");
        return false;
      }
      fluentList(c.add, ce.add);
      fluentList(c.del, ce.del);
      if (ce.add.empty() && ce.del.empty()) continue;
      ga.cond.push_back(std::move(ce));
    }
    if (ga.add.empty() && ga.del.empty() && ga.cond.empty() && ga.num_eff.empty()) continue;
    ga.cost = a.cost;
    out.actions.push_back(std::move(ga));
  }
  for (std::size_t a = 0; a < num_atoms; ++a)
    if (status[a] == 2 && in_init_[a]) out.init.push_back(fact_of[a]);

  // Goal.
  CFormula goal;
  {
    int next = 0, max_slot = 0;
    goal = compileFormula(problem_.goal, {}, next, max_slot);
    std::vector<int> binding(static_cast<std::size_t>(max_slot), -1);
    Dnf clauses;
    if (!dnf(goal, false, binding, clauses)) {
      if (stop_.isOk())
        diag_.error(problem_.file, problem_.goal.loc.line, problem_.goal.loc.col,
                    "goal is too large to normalise");
      return false;
    }
    struct GoalClause {
      std::vector<FactId> pos, neg;
      std::vector<std::int32_t> numeric;
    };
    std::vector<GoalClause> usable;
    for (const auto& c : clauses) {
      GoalClause g;
      if (translate(c, g.pos, g.neg, nullptr, g.numeric)) usable.push_back(std::move(g));
    }
    if (usable.size() == 1) {
      out.goal_pre = std::move(usable[0].pos);
      out.goal_neg = std::move(usable[0].neg);
      out.goal_num = std::move(usable[0].numeric);
    } else {
      // No satisfiable disjunct: an unreachable goal fact. Several: one zero-cost action per disjunct.
      FactId g = static_cast<FactId>(out.facts.size());
      out.facts.push_back({"goal-reached", {}});
      out.goal_pre = {g};
      for (std::size_t i = 0; i < usable.size(); ++i) {
        GroundAction ga;
        ga.name = "reach-goal";
        ga.args = {std::to_string(i)};
        ga.pre = usable[i].pos;
        ga.neg_pre = usable[i].neg;
        ga.num_pre = usable[i].numeric;
        ga.add = {g};
        ga.cost = 0;
        ga.internal = true;
        out.actions.push_back(std::move(ga));
      }
    }
  }
  for (auto& a : out.actions) {
    std::sort(a.pre.begin(), a.pre.end());
    a.pre.erase(std::unique(a.pre.begin(), a.pre.end()), a.pre.end());
    std::sort(a.neg_pre.begin(), a.neg_pre.end());
    a.neg_pre.erase(std::unique(a.neg_pre.begin(), a.neg_pre.end()), a.neg_pre.end());
  }
  out.objects = object_names_;
  for (const auto& t : object_types_) out.object_types.push_back(types_.closure(t));
  out.uses_action_costs = domain_.uses_action_costs;
  finishNumeric(out);
  out.domain_name = domain_.name;
  out.problem_name = problem_.name;
  return true;
}

void Grounder::finishNumeric(GroundTaskData& out) {
  // Action costs from the metric: linear in variables each action changes by a constant.
  if (problem_.has_metric && !domain_.uses_action_costs) {
    NumericExpr m = groundNum(compileNum(problem_.metric, {}), {});
    std::map<NumVarId, double> coef;
    double constant_part = 0;
    bool derivable = linear(m, problem_.maximize ? -1.0 : 1.0, coef, constant_part);
    std::vector<double> costs;
    for (const auto& a : out.actions) {
      if (!derivable) break;
      double c = 0;
      for (const auto& [v, k] : coef) {
        if (v == kTotalTimeVar) {
          if (!a.internal) c += k;
          continue;
        }
        for (const auto& e : a.num_eff) {
          if (e.var != v) continue;
          if (e.amount.op != NumericExpr::Op::kConst ||
              (e.op != NumericAssign::kIncrease && e.op != NumericAssign::kDecrease)) {
            derivable = false;
            break;
          }
          c += k * (e.op == NumericAssign::kIncrease ? e.amount.value : -e.amount.value);
        }
      }
      if (c < 0) derivable = false;
      costs.push_back(c);
    }
    if (derivable) {
      for (std::size_t i = 0; i < out.actions.size(); ++i) out.actions[i].cost = costs[i];
      out.uses_action_costs = true;
    }
  }
  // Relevant variables: read by a used condition, or by an effect on a relevant variable.
  const std::size_t nv = num_var_keys_.size();
  std::vector<char> relevant(nv, 0), condition_used(conditions_.size(), 0);
  for (const auto& a : out.actions)
    for (auto c : a.num_pre) condition_used[static_cast<std::size_t>(c)] = 1;
  for (auto c : out.goal_num) condition_used[static_cast<std::size_t>(c)] = 1;
  std::vector<NumVarId> vars;
  for (std::size_t c = 0; c < conditions_.size(); ++c)
    if (condition_used[c]) conditions_[c].expr.collectVars(vars);
  for (NumVarId v : vars) relevant[static_cast<std::size_t>(v)] = 1;
  for (bool changed = true; changed;) {
    changed = false;
    for (const auto& a : out.actions)
      for (const auto& e : a.num_eff) {
        if (!relevant[static_cast<std::size_t>(e.var)]) continue;
        vars.clear();
        e.amount.collectVars(vars);
        for (NumVarId v : vars)
          if (!relevant[static_cast<std::size_t>(v)])
            relevant[static_cast<std::size_t>(v)] = 1, changed = true;
      }
  }
  std::vector<NumVarId> new_var(nv, -1);
  for (std::size_t v = 0; v < nv; ++v) {
    if (!relevant[v]) continue;
    new_var[v] = static_cast<NumVarId>(out.num_vars.size());
    out.num_vars.push_back(functionTermName(num_var_keys_[v]));
    auto it = function_values_.find(num_var_keys_[v]);
    out.num_init.push_back(it == function_values_.end() ? std::nan("") : it->second);
  }
  std::vector<std::int32_t> new_cond(conditions_.size(), -1);
  for (std::size_t c = 0; c < conditions_.size(); ++c) {
    if (!condition_used[c]) continue;
    new_cond[c] = static_cast<std::int32_t>(out.num_conditions.size());
    out.num_conditions.push_back(conditions_[c]);
    remapVars(out.num_conditions.back().expr, new_var);
  }
  std::vector<GroundAction> kept;
  kept.reserve(out.actions.size());
  for (auto& a : out.actions) {
    for (auto& c : a.num_pre) c = new_cond[static_cast<std::size_t>(c)];
    std::vector<NumericEffect> effects;
    for (auto& e : a.num_eff) {
      if (!relevant[static_cast<std::size_t>(e.var)]) continue;
      e.var = new_var[static_cast<std::size_t>(e.var)];
      remapVars(e.amount, new_var);
      effects.push_back(std::move(e));
    }
    a.num_eff = std::move(effects);
    if (a.add.empty() && a.del.empty() && a.cond.empty() && a.num_eff.empty() && !a.internal) continue;
    kept.push_back(std::move(a));
  }
  out.actions = std::move(kept);
  for (auto& c : out.goal_num) c = new_cond[static_cast<std::size_t>(c)];
}

}  // namespace

Status groundTask(const pddl::Domain& domain, const pddl::Problem& problem, GroundTaskData& out,
                  Diagnostics& diagnostics, const Deadline& deadline, const GroundingLimits& limits) {
  Grounder g(domain, problem, diagnostics, deadline, limits);
  const bool done = g.run(out);
  if (!g.stop().isOk()) return g.stop();  // never a task built from a partial enumeration
  if (done) return Status::ok();
  return invalidArgument("grounding failed");
}

}  // namespace asymov::symbolic
