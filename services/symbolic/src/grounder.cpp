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
struct CFormula {
  Formula::Kind kind = Formula::Kind::kTrue;
  int pred = -1;
  std::vector<int> args;
  std::vector<CFormula> children;
  std::vector<int> slots;                        // quantified variable slots
  std::vector<const std::vector<int>*> domains;  // their objects
};

struct CNum {
  NumExpr::Kind kind = NumExpr::Kind::kNumber;
  double value = 0;
  int function = -1;
  std::vector<int> args;
  std::vector<CNum> children;
};

struct CEffect {
  Effect::Kind kind = Effect::Kind::kAnd;
  int pred = -1;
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
  double cost = 0;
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
    if (e.kind == NumExpr::Kind::kFunction) c.function = function_ids_.at(e.function);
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
    for (const auto& a : e.args) c.args.push_back(termArg(a, vars));
    int saved = next_slot;
    for (const auto& v : e.vars) {
      c.slots.push_back(next_slot);
      c.domains.push_back(domainOf(v.types));
      vars[v.name] = next_slot++;
    }
    max_slot = std::max(max_slot, next_slot);
    if (e.kind == Effect::Kind::kWhen) c.condition = compileFormula(e.condition, vars, next_slot, max_slot);
    if (e.kind == Effect::Kind::kIncreaseCost) c.amount = compileNum(e.amount, vars);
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
      case Effect::Kind::kIncreaseCost: {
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
  std::vector<char> fluent_pred_;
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
  fluent_pred_.assign(pred_names_.size(), 0);
  for (const auto& [atom, value] : problem_.init_numeric) {
    if (atom.predicate == "total-cost") continue;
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
  triggers_.assign(pred_names_.size(), {});
  reached_by_pred_.assign(pred_names_.size(), {});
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
                       std::vector<std::int32_t>* statics) {
    for (int lit : c) {
      std::size_t atom = static_cast<std::size_t>(lit >> 1);
      bool negated = lit & 1;
      if (atom >= num_atoms) {  // first seen after reachability (e.g. in the goal): never true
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
    if (!translate(a.pre, ga.pre, ga.neg_pre, &ga.static_pre)) continue;
    fluentList(a.add, ga.add);
    fluentList(a.del, ga.del);
    for (const auto& c : a.cond) {
      if (!c.fired) continue;
      ConditionalEffect ce;
      if (!translate(c.cond, ce.pre, ce.neg_pre, nullptr)) continue;
      fluentList(c.add, ce.add);
      fluentList(c.del, ce.del);
      if (ce.add.empty() && ce.del.empty()) continue;
      ga.cond.push_back(std::move(ce));
    }
    if (ga.add.empty() && ga.del.empty() && ga.cond.empty()) continue;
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
    std::vector<std::pair<std::vector<FactId>, std::vector<FactId>>> usable;
    for (const auto& c : clauses) {
      std::vector<FactId> pos, neg;
      if (translate(c, pos, neg, nullptr)) usable.push_back({std::move(pos), std::move(neg)});
    }
    if (usable.size() == 1) {
      out.goal_pre = std::move(usable[0].first);
      out.goal_neg = std::move(usable[0].second);
    } else {
      // No satisfiable disjunct: an unreachable goal fact. Several: one zero-cost action per disjunct.
      FactId g = static_cast<FactId>(out.facts.size());
      out.facts.push_back({"goal-reached", {}});
      out.goal_pre = {g};
      for (std::size_t i = 0; i < usable.size(); ++i) {
        GroundAction ga;
        ga.name = "reach-goal";
        ga.args = {std::to_string(i)};
        ga.pre = usable[i].first;
        ga.neg_pre = usable[i].second;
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
  out.domain_name = domain_.name;
  out.problem_name = problem_.name;
  return true;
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
