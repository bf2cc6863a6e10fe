// Independent plan validator: simulates a plan over the parsed (un-normalised) PDDL directly, with
// states as sets of ground-atom strings. Shares nothing with the grounder or search but the parser.
#include "asymov/symbolic/validator.h"

#include <cstdint>
#include <functional>
#include <map>
#include <set>
#include <sstream>

#include "pddl_parser.h"
#include "sexpr.h"

namespace asymov::symbolic {
namespace {

using pddl::Effect;
using pddl::Formula;
using pddl::NumExpr;
using Binding = std::map<std::string, std::string>;

class Simulator {
 public:
  Simulator(const pddl::Domain& d, const pddl::Problem& p, const Deadline& deadline)
      : domain_(d), problem_(p), types_(d), deadline_(deadline) {
    for (const auto& c : d.constants) objects_[c.name] = c.types;
    for (const auto& o : p.objects) objects_[o.name] = o.types;
    for (const auto& a : p.init) state_.insert(key(a.predicate, a.args));
    for (const auto& [atom, v] : p.init_numeric) numeric_[key(atom.predicate, atom.args)] = v;
  }

  static std::string key(const std::string& pred, const std::vector<std::string>& args) {
    std::string k = "(" + pred;
    for (const auto& a : args) k += " " + a;
    return k + ")";
  }

  std::string value(const pddl::Term& t, const Binding& b) const { return t.is_var ? b.at(t.name) : t.name; }

  std::vector<std::string> values(const std::vector<pddl::Term>& ts, const Binding& b) const {
    std::vector<std::string> out;
    for (const auto& t : ts) out.push_back(value(t, b));
    return out;
  }

  std::vector<std::string> objectsOf(const std::vector<std::string>& types) const {
    std::vector<std::string> out;
    for (const auto& [name, t] : objects_)
      if (types_.satisfies(t, types)) out.push_back(name);
    return out;
  }

  // Calls fn for every assignment of `vars` (extending b).
  void forAll(const std::vector<pddl::TypedName>& vars, std::size_t i, Binding& b,
              const std::function<bool(Binding&)>& fn, bool& stop) const {
    if (stop) return;
    if (i == vars.size()) {
      // Quantifiers over many objects nest exponentially: the deadline is checked as they unfold.
      if ((++assignments_ & 1023) == 0 && deadline_.expired()) timed_out_ = true;
      if (timed_out_ || !fn(b)) stop = true;
      return;
    }
    for (const auto& o : objectsOf(vars[i].types)) {
      b[vars[i].name] = o;
      forAll(vars, i + 1, b, fn, stop);
      if (stop) break;
    }
    b.erase(vars[i].name);
  }

  bool holds(const Formula& f, Binding& b) const {
    switch (f.kind) {
      case Formula::Kind::kTrue:
        return true;
      case Formula::Kind::kAtom:
        return state_.count(key(f.predicate, values(f.args, b))) > 0;
      case Formula::Kind::kEquals:
        return value(f.args[0], b) == value(f.args[1], b);
      case Formula::Kind::kNot:
        return !holds(f.children[0], b);
      case Formula::Kind::kAnd:
        for (const auto& c : f.children)
          if (!holds(c, b)) return false;
        return true;
      case Formula::Kind::kOr:
        for (const auto& c : f.children)
          if (holds(c, b)) return true;
        return false;
      case Formula::Kind::kImply:
        return !holds(f.children[0], b) || holds(f.children[1], b);
      case Formula::Kind::kCompare: {
        std::string error;  // an undefined value satisfies no comparison
        const double l = eval(f.operands[0], b, error), r = eval(f.operands[1], b, error);
        if (!error.empty()) return false;
        switch (f.cmp) {
          case pddl::Comparator::kLt:
            return l < r;
          case pddl::Comparator::kLe:
            return l <= r;
          case pddl::Comparator::kEq:
            return l == r;
          case pddl::Comparator::kGe:
            return l >= r;
          case pddl::Comparator::kGt:
            return l > r;
          case pddl::Comparator::kNe:
            return l != r;
        }
        return false;
      }
      case Formula::Kind::kForall: {
        bool stop = false;
        Binding copy = b;
        forAll(
            f.vars, 0, copy, [&](Binding& bb) { return holds(f.children[0], bb); }, stop);
        return !stop;
      }
      case Formula::Kind::kExists: {
        bool stop = false;
        Binding copy = b;
        forAll(
            f.vars, 0, copy, [&](Binding& bb) { return !holds(f.children[0], bb); }, stop);
        return stop;
      }
    }
    return false;
  }

  std::string show(const Formula& f, const Binding& b) const {
    switch (f.kind) {
      case Formula::Kind::kAtom:
        return key(f.predicate, values(f.args, b));
      case Formula::Kind::kEquals:
        return "(= " + value(f.args[0], b) + " " + value(f.args[1], b) + ")";
      case Formula::Kind::kNot:
        return "(not " + show(f.children[0], b) + ")";
      case Formula::Kind::kTrue:
        return "()";
      case Formula::Kind::kAnd:
        return "(and ...)";
      case Formula::Kind::kOr:
        return "(or ...)";
      case Formula::Kind::kImply:
        return "(imply ...)";
      case Formula::Kind::kCompare: {
        std::string error;
        std::ostringstream o;
        o << "(" << pddl::comparatorName(f.cmp) << " " << showNum(f.operands[0], b) << " "
          << showNum(f.operands[1], b) << ")";
        const double l = eval(f.operands[0], b, error), r = eval(f.operands[1], b, error);
        if (!error.empty())
          o << " [" << error << "]";
        else
          o << " [" << l << " " << pddl::comparatorName(f.cmp) << " " << r << " is false]";
        return o.str();
      }
      case Formula::Kind::kForall:
        return "(forall ...)";
      case Formula::Kind::kExists:
        return "(exists ...)";
    }
    return "?";
  }

  std::string showNum(const NumExpr& e, const Binding& b) const {
    switch (e.kind) {
      case NumExpr::Kind::kNumber: {
        std::ostringstream o;
        o << e.value;
        return o.str();
      }
      case NumExpr::Kind::kFunction:
        return key(e.function, values(e.args, b));
      default: {
        const char* op = e.kind == NumExpr::Kind::kAdd   ? "+"
                         : e.kind == NumExpr::Kind::kSub ? "-"
                         : e.kind == NumExpr::Kind::kMul ? "*"
                                                         : "/";
        std::string s = std::string("(") + op;
        for (const auto& c : e.children) s += " " + showNum(c, b);
        return s + ")";
      }
    }
  }

  // The first failing conjunct of a failing formula.
  std::string whyFails(const Formula& f, Binding& b) const {
    if (f.kind == Formula::Kind::kAnd)
      for (const auto& c : f.children)
        if (!holds(c, b)) return whyFails(c, b);
    return show(f, b) + " does not hold";
  }

  double eval(const NumExpr& e, const Binding& b, std::string& error) const {
    switch (e.kind) {
      case NumExpr::Kind::kNumber:
        return e.value;
      case NumExpr::Kind::kFunction: {
        if (e.function == "total-time" && e.args.empty() && !domain_.functions.count("total-time"))
          return static_cast<double>(steps_done_);
        if (e.function == "total-cost" && e.args.empty() && domain_.uses_action_costs) return cost_so_far_;
        auto it = numeric_.find(key(e.function, values(e.args, b)));
        if (it == numeric_.end()) {
          error = key(e.function, values(e.args, b)) + " has no value";
          return 0;
        }
        return it->second;
      }
      case NumExpr::Kind::kAdd: {
        double s = 0;
        for (const auto& c : e.children) s += eval(c, b, error);
        return s;
      }
      case NumExpr::Kind::kSub: {
        if (e.children.size() == 1) return -eval(e.children[0], b, error);
        double s = eval(e.children[0], b, error);
        for (std::size_t i = 1; i < e.children.size(); ++i) s -= eval(e.children[i], b, error);
        return s;
      }
      case NumExpr::Kind::kMul: {
        double s = 1;
        for (const auto& c : e.children) s *= eval(c, b, error);
        return s;
      }
      case NumExpr::Kind::kDiv: {
        double s = eval(e.children[0], b, error);
        for (std::size_t i = 1; i < e.children.size(); ++i) {
          const double d = eval(e.children[i], b, error);
          if (d == 0 && error.empty()) error = "division by zero in " + showNum(e, b);
          s /= d;
        }
        return s;
      }
    }
    return 0;
  }

  struct NumericUpdate {
    std::string target;
    pddl::Assign op;
    double amount;
  };

  void collect(const Effect& e, Binding& b, std::set<std::string>& add, std::set<std::string>& del,
               double& cost, std::vector<NumericUpdate>& updates, std::string& error) const {
    switch (e.kind) {
      case Effect::Kind::kAnd:
        for (const auto& c : e.children) collect(c, b, add, del, cost, updates, error);
        return;
      case Effect::Kind::kNumeric: {
        const std::string target = key(e.predicate, values(e.args, b));
        const double amount = eval(e.amount, b, error);  // in the state before the action
        if (e.op != pddl::Assign::kAssign && !numeric_.count(target) && error.empty())
          error = target + " has no value (" + pddl::assignName(e.op) + " of an undefined value)";
        if (e.op == pddl::Assign::kScaleDown && amount == 0 && error.empty())
          error = "scale-down of " + target + " by zero";
        updates.push_back({target, e.op, amount});
        return;
      }
      case Effect::Kind::kAdd:
        add.insert(key(e.predicate, values(e.args, b)));
        return;
      case Effect::Kind::kDelete:
        del.insert(key(e.predicate, values(e.args, b)));
        return;
      case Effect::Kind::kWhen:
        if (holds(e.condition, b)) collect(e.children[0], b, add, del, cost, updates, error);
        return;
      case Effect::Kind::kForall: {
        bool stop = false;
        Binding copy = b;
        forAll(
            e.vars, 0, copy,
            [&](Binding& bb) {
              collect(e.children[0], bb, add, del, cost, updates, error);
              return true;
            },
            stop);
        return;
      }
      case Effect::Kind::kIncreaseCost:
        cost += eval(e.amount, b, error);
        return;
    }
  }

  ValidationResult run(std::span<const std::string> steps) {
    ValidationResult r;
    double cost = 0;
    auto timedOut = [&](std::size_t step) {
      if (!timed_out_ && !deadline_.expired()) return false;
      r.timed_out = true;
      r.message = "time limit reached while checking step " + std::to_string(step + 1) + " of " +
                  std::to_string(steps.size()) + (step == steps.size() ? " (the goal)" : "");
      return true;
    };
    for (std::size_t i = 0; i < steps.size(); ++i) {
      if (timedOut(i)) return r;
      std::string where = "step " + std::to_string(i + 1) + " " + steps[i] + ": ";
      r.failed_step = static_cast<int>(i);
      std::vector<std::string> tokens;
      std::string text = pddl::toLower(steps[i]);
      for (char& c : text)
        if (c == '(' || c == ')') c = ' ';
      std::istringstream tin(text);
      for (std::string t; tin >> t;) tokens.push_back(t);
      if (tokens.empty()) {
        r.message = where + "empty step";
        return r;
      }
      const pddl::ActionSchema* act = nullptr;
      for (const auto& a : domain_.actions)
        if (a.name == tokens[0]) act = &a;
      if (!act) {
        r.message = where + "unknown action '" + tokens[0] + "'";
        return r;
      }
      if (tokens.size() - 1 != act->params.size()) {
        r.message = where + "action '" + act->name + "' takes " + std::to_string(act->params.size()) +
                    " arguments, got " + std::to_string(tokens.size() - 1);
        return r;
      }
      Binding b;
      for (std::size_t k = 0; k < act->params.size(); ++k) {
        const std::string& o = tokens[k + 1];
        auto it = objects_.find(o);
        if (it == objects_.end()) {
          r.message = where + "unknown object '" + o + "'";
          return r;
        }
        if (!types_.satisfies(it->second, act->params[k].types)) {
          r.message = where + "object '" + o + "' does not have the type of parameter " + act->params[k].name;
          return r;
        }
        b[act->params[k].name] = o;
      }
      const bool applicable = holds(act->precondition, b);
      if (timedOut(i)) return r;
      if (!applicable) {
        r.message = where + "precondition not satisfied: " + whyFails(act->precondition, b);
        return r;
      }
      std::set<std::string> add, del;
      double step_cost = 0;
      std::string error;
      std::vector<NumericUpdate> updates;
      collect(act->effect, b, add, del, step_cost, updates, error);
      if (timedOut(i)) return r;
      if (!error.empty()) {
        r.message = where +
                    (updates.empty() ? "cannot compute the action cost: " : "cannot apply the effects: ") +
                    error;
        return r;
      }
      for (const auto& d : del) state_.erase(d);
      for (const auto& a : add) state_.insert(a);
      for (const auto& u : updates) {
        double& v = numeric_[u.target];
        switch (u.op) {
          case pddl::Assign::kAssign:
            v = u.amount;
            break;
          case pddl::Assign::kIncrease:
            v += u.amount;
            break;
          case pddl::Assign::kDecrease:
            v -= u.amount;
            break;
          case pddl::Assign::kScaleUp:
            v *= u.amount;
            break;
          case pddl::Assign::kScaleDown:
            v /= u.amount;
            break;
        }
      }
      cost += domain_.uses_action_costs ? step_cost : 1.0;
      cost_so_far_ = cost;
      steps_done_ = i + 1;
    }
    r.cost = cost;
    if (problem_.has_metric) {
      r.has_metric = true;
      r.metric = std::string(problem_.maximize ? "maximize " : "minimize ") + showNum(problem_.metric, {});
      std::string error;
      r.metric_value = eval(problem_.metric, {}, error);
      if (!error.empty()) {
        r.failed_step = static_cast<int>(steps.size());
        r.message = "the metric cannot be computed after the plan: " + error;
        return r;
      }
    }
    Binding empty;
    const bool reached = holds(problem_.goal, empty);
    if (timedOut(steps.size())) return r;
    if (!reached) {
      r.failed_step = static_cast<int>(steps.size());
      r.message = "goal not satisfied after the plan: " + whyFails(problem_.goal, empty);
      return r;
    }
    r.failed_step = -1;
    r.valid = true;
    r.message = "plan valid";
    return r;
  }

 private:
  const pddl::Domain& domain_;
  const pddl::Problem& problem_;
  pddl::TypeTable types_;
  std::map<std::string, std::vector<std::string>> objects_;
  std::set<std::string> state_;
  std::map<std::string, double> numeric_;
  double cost_so_far_ = 0;
  std::size_t steps_done_ = 0;
  Deadline deadline_;
  mutable std::uint64_t assignments_ = 0;
  mutable bool timed_out_ = false;
};

}  // namespace

ValidationResult validatePlanText(const std::string& domain_text, const std::string& domain_name,
                                  const std::string& problem_text, const std::string& problem_name,
                                  std::span<const std::string> plan_steps, Diagnostics& diagnostics,
                                  const Deadline& deadline) {
  ValidationResult r;
  pddl::Domain domain;
  if (!pddl::parseDomain(domain_text, domain_name, domain, diagnostics)) {
    r.message = "errors in domain file " + domain_name;
    return r;
  }
  pddl::Problem problem;
  if (!pddl::parseProblem(problem_text, problem_name, domain, problem, diagnostics)) {
    r.message = "errors in problem file " + problem_name;
    return r;
  }
  Simulator sim(domain, problem, deadline);
  return sim.run(plan_steps);
}

ValidationResult validatePlan(const std::string& domain_path, const std::string& problem_path,
                              std::span<const std::string> plan_steps, Diagnostics& diagnostics,
                              const Deadline& deadline) {
  std::string d, p;
  bool ok_d = pddl::readFile(domain_path, d, diagnostics);
  bool ok_p = pddl::readFile(problem_path, p, diagnostics);
  if (!ok_d || !ok_p) {
    ValidationResult r;
    r.message = "cannot read input files";
    return r;
  }
  return validatePlanText(d, domain_path, p, problem_path, plan_steps, diagnostics, deadline);
}

}  // namespace asymov::symbolic
