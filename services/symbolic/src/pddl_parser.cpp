// PDDL parser: s-expressions -> Domain / Problem with semantic checks.
#include "pddl_parser.h"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <functional>

#include "sexpr.h"

namespace asymov::symbolic::pddl {
namespace {

const std::set<std::string> kSupportedRequirements = {":strips",
                                                      ":typing",
                                                      ":negative-preconditions",
                                                      ":equality",
                                                      ":disjunctive-preconditions",
                                                      ":existential-preconditions",
                                                      ":universal-preconditions",
                                                      ":quantified-preconditions",
                                                      ":conditional-effects",
                                                      ":adl",
                                                      ":action-costs",
                                                      ":numeric-fluents",
                                                      ":fluents"};
const std::set<std::string> kUnsupportedRequirements = {":durative-actions",
                                                        ":derived-predicates",
                                                        ":timed-initial-literals",
                                                        ":preferences",
                                                        ":constraints",
                                                        ":object-fluents",
                                                        ":duration-inequalities",
                                                        ":continuous-effects",
                                                        ":domain-axioms",
                                                        ":safety-constraints",
                                                        ":open-world",
                                                        ":true-negation",
                                                        ":ucpop",
                                                        ":expression-evaluation"};

// Shared parsing machinery for domain and problem files.
class Parser {
 public:
  Parser(const std::string& file, Diagnostics& diagnostics) : file_(file), diag_(diagnostics) {}

  void error(const Sexp& at, const std::string& message) { diag_.error(file_, at.line, at.col, message); }
  void error(const Location& at, const std::string& message) { diag_.error(file_, at.line, at.col, message); }

  bool isName(const Sexp& e) const {
    return e.isAtom() && !e.atom.empty() && e.atom[0] != '?' && e.atom[0] != ':';
  }
  bool isVar(const Sexp& e) const { return e.isAtom() && e.atom.size() > 1 && e.atom[0] == '?'; }

  // "a b - t c - (either u v) d" ; `vars` = expect ?variables.
  std::vector<TypedName> typedList(const std::vector<Sexp>& items, std::size_t begin, bool vars,
                                   const char* what) {
    std::vector<TypedName> out;
    std::size_t pending_from = 0;
    for (std::size_t i = begin; i < items.size(); ++i) {
      const Sexp& e = items[i];
      if (e.isAtom("-")) {
        if (i + 1 >= items.size()) {
          error(e, std::string("missing type after '-' in ") + what);
          break;
        }
        const Sexp& t = items[++i];
        std::vector<std::string> types;
        if (t.isListWith("either")) {
          for (std::size_t k = 1; k < t.items.size(); ++k) {
            if (isName(t.items[k]))
              types.push_back(t.items[k].atom);
            else
              error(t.items[k], "expected a type name in (either ...)");
          }
        } else if (isName(t)) {
          types.push_back(t.atom);
        } else {
          error(t, std::string("expected a type name after '-' in ") + what);
        }
        if (types.empty()) types.push_back("object");
        if (pending_from == out.size()) error(e, std::string("type given for no names in ") + what);
        for (std::size_t k = pending_from; k < out.size(); ++k) out[k].types = types;
        pending_from = out.size();
        continue;
      }
      if (vars && out.size() >= kMaxVariables) {
        error(e, std::string("more than ") + std::to_string(kMaxVariables) + " variables in " + what +
                     " (the PDDL reader's limit)");
        break;
      }
      if (vars ? !isVar(e) : !isName(e)) {
        error(e, std::string("expected ") + (vars ? "a ?variable" : "a name") + " in " + what + ", got '" +
                     toString(e) + "'");
        continue;
      }
      out.push_back({e.atom, {"object"}, {e.line, e.col}});
    }
    return out;
  }

  void checkDuplicates(const std::vector<TypedName>& names, const char* what) {
    std::set<std::string> seen;
    for (const auto& n : names)
      if (!seen.insert(n.name).second) error(n.loc, std::string("duplicate ") + what + " '" + n.name + "'");
  }

  void checkRequirements(const Sexp& section, std::set<std::string>& out) {
    for (std::size_t i = 1; i < section.items.size(); ++i) {
      const Sexp& r = section.items[i];
      if (!r.isAtom()) {
        error(r, "expected a requirement like :strips");
        continue;
      }
      if (kUnsupportedRequirements.count(r.atom)) {
        error(r, "unsupported requirement " + r.atom);
      } else if (!kSupportedRequirements.count(r.atom)) {
        error(r, "unknown requirement " + r.atom);
      }
      out.insert(r.atom);
    }
  }

 protected:
  std::string file_;
  Diagnostics& diag_;
};

// Checks names in formulas and effects against a domain (and problem objects when given).
class BodyParser : public Parser {
 public:
  BodyParser(const std::string& file, Diagnostics& d, const Domain& domain,
             const std::map<std::string, std::vector<std::string>>& objects)
      : Parser(file, d), domain_(domain), objects_(objects), types_(domain) {}

  std::vector<std::vector<TypedName>> scope;

  // Pushes a quantifier's variables; false (and an error) past kMaxVariables in scope at once, which
  // bounds the grounder's and the validator's enumeration over nested quantifiers.
  bool enterScope(const Sexp& at, const std::vector<TypedName>& vars) {
    std::size_t n = vars.size();
    for (const auto& s : scope) n += s.size();
    if (n > kMaxVariables) {
      error(at,
            "more than " + std::to_string(kMaxVariables) + " variables in scope (the PDDL reader's limit)");
      return false;
    }
    scope.push_back(vars);
    return true;
  }

  const TypedName* lookupVar(const std::string& name) const {
    for (auto it = scope.rbegin(); it != scope.rend(); ++it)
      for (const auto& v : *it)
        if (v.name == name) return &v;
    return nullptr;
  }

  // Term with declared-ness check; `types` receives its types.
  bool term(const Sexp& e, Term& out, std::vector<std::string>& types) {
    out.loc = {e.line, e.col};
    if (isVar(e)) {
      out.is_var = true;
      out.name = e.atom;
      const TypedName* v = lookupVar(e.atom);
      if (!v) {
        error(e, "undefined variable " + e.atom);
        return false;
      }
      types = v->types;
      return true;
    }
    if (isName(e)) {
      out.is_var = false;
      out.name = e.atom;
      auto it = objects_.find(e.atom);
      if (it == objects_.end()) {
        error(e, "undefined object or constant '" + e.atom + "'");
        return false;
      }
      types = it->second;
      return true;
    }
    error(e, "expected a ?variable or an object name, got '" + toString(e) + "'");
    return false;
  }

  // (pred t1 t2 ...) checked against a declaration table.
  bool atom(const Sexp& e, const std::map<std::string, PredicateDecl>& table, const char* kind,
            std::string& pred, std::vector<Term>& args) {
    if (!e.is_list || e.items.empty() || !isName(e.items[0])) {
      error(e, std::string("expected a ") + kind + " like (name args...), got '" + toString(e) + "'");
      return false;
    }
    pred = e.items[0].atom;
    auto it = table.find(pred);
    if (it == table.end()) {
      error(e.items[0], std::string("undefined ") + kind + " '" + pred + "'");
      return false;
    }
    const auto& decl = it->second;
    if (e.items.size() - 1 != decl.params.size()) {
      error(e, "wrong arity for " + std::string(kind) + " '" + pred + "': expected " +
                   std::to_string(decl.params.size()) + " arguments, got " +
                   std::to_string(e.items.size() - 1));
      return false;
    }
    bool ok = true;
    args.clear();
    for (std::size_t i = 1; i < e.items.size(); ++i) {
      Term t;
      std::vector<std::string> types;
      if (!term(e.items[i], t, types)) {
        ok = false;
        continue;
      }
      const auto& want = decl.params[i - 1].types;
      bool fits = t.is_var ? types_.compatible(types, want) : types_.satisfies(types, want);
      if (!fits) {
        error(e.items[i], "type mismatch: argument " + std::to_string(i) + " of '" + pred +
                              "' must be of type " + joinTypes(want) + ", but '" + t.name + "' is of type " +
                              joinTypes(types));
        ok = false;
      }
      args.push_back(std::move(t));
    }
    return ok;
  }

  static std::string joinTypes(const std::vector<std::string>& t) {
    if (t.size() == 1) return t[0];
    std::string s = "(either";
    for (const auto& x : t) s += " " + x;
    return s + ")";
  }

  bool quantVars(const Sexp& e, std::vector<TypedName>& vars) {
    if (e.items.size() != 3 || !e.items[1].is_list) {
      error(e, "expected (" + e.items[0].atom + " (?vars - type) body)");
      return false;
    }
    vars = typedList(e.items[1].items, 0, true, "quantifier variables");
    checkTypes(vars);
    return true;
  }

  void checkTypes(const std::vector<TypedName>& names) {
    for (const auto& n : names)
      for (const auto& t : n.types)
        if (t != "object" && !domain_.types.count(t)) error(n.loc, "undefined type '" + t + "'");
  }

  bool formula(const Sexp& e, Formula& out) {
    out.loc = {e.line, e.col};
    if (!e.is_list) {
      error(e, "expected a formula, got '" + e.atom + "'");
      return false;
    }
    if (e.items.empty()) {
      out.kind = Formula::Kind::kTrue;
      return true;
    }
    const Sexp& head = e.items[0];
    if (head.isAtom("and") || head.isAtom("or")) {
      out.kind = head.atom == "and" ? Formula::Kind::kAnd : Formula::Kind::kOr;
      bool ok = true;
      for (std::size_t i = 1; i < e.items.size(); ++i) {
        out.children.emplace_back();
        ok &= formula(e.items[i], out.children.back());
      }
      return ok;
    }
    if (head.isAtom("not")) {
      if (e.items.size() != 2) {
        error(e, "'not' takes exactly one formula");
        return false;
      }
      out.kind = Formula::Kind::kNot;
      out.children.emplace_back();
      return formula(e.items[1], out.children.back());
    }
    if (head.isAtom("imply")) {
      if (e.items.size() != 3) {
        error(e, "'imply' takes exactly two formulas");
        return false;
      }
      out.kind = Formula::Kind::kImply;
      out.children.resize(2);
      bool a = formula(e.items[1], out.children[0]);
      bool b = formula(e.items[2], out.children[1]);
      return a && b;
    }
    if (head.isAtom("exists") || head.isAtom("forall")) {
      out.kind = head.atom == "exists" ? Formula::Kind::kExists : Formula::Kind::kForall;
      if (!quantVars(e, out.vars) || !enterScope(e, out.vars)) return false;
      out.children.emplace_back();
      bool ok = formula(e.items[2], out.children.back());
      scope.pop_back();
      return ok;
    }
    const bool numeric_eq = head.isAtom("=") && e.items.size() == 3 &&
                            (isNumericOperand(e.items[1]) || isNumericOperand(e.items[2]));
    if (head.isAtom("=") && !numeric_eq) {
      if (e.items.size() != 3) {
        error(e, "'=' takes exactly two terms");
        return false;
      }
      out.kind = Formula::Kind::kEquals;
      out.args.resize(2);
      std::vector<std::string> t1, t2;
      bool a = term(e.items[1], out.args[0], t1);
      bool b = term(e.items[2], out.args[1], t2);
      return a && b;
    }
    if (head.isAtom() &&
        (numeric_eq || head.atom == "<" || head.atom == ">" || head.atom == "<=" || head.atom == ">=")) {
      if (!domain_.uses_numeric_fluents) {
        error(e, "numeric comparison '" + head.atom + "' needs the requirement :numeric-fluents");
        return false;
      }
      if (e.items.size() != 3) {
        error(e, "'" + head.atom + "' takes exactly two numeric expressions");
        return false;
      }
      out.kind = Formula::Kind::kCompare;
      out.cmp = head.atom == "<"    ? Comparator::kLt
                : head.atom == "<=" ? Comparator::kLe
                : head.atom == "="  ? Comparator::kEq
                : head.atom == ">=" ? Comparator::kGe
                                    : Comparator::kGt;
      out.operands.resize(2);
      bool a = numExpr(e.items[1], out.operands[0]);
      bool b = numExpr(e.items[2], out.operands[1]);
      return a && b;
    }
    out.kind = Formula::Kind::kAtom;
    return atom(e, domain_.predicates, "predicate", out.predicate, out.args);
  }

  // A number or a parenthesised expression: the operand of a numeric "=" (a term is an atom).
  bool isNumericOperand(const Sexp& e) const {
    if (e.is_list) return true;
    char* end = nullptr;
    std::strtod(e.atom.c_str(), &end);
    return !e.atom.empty() && end != e.atom.c_str() && *end == '\0';
  }

  // The metric may also name (total-time) and (total-cost).
  bool allow_metric_functions = false;

  bool numExpr(const Sexp& e, NumExpr& out) {
    out.loc = {e.line, e.col};
    if (e.isAtom()) {
      char* end = nullptr;
      out.value = std::strtod(e.atom.c_str(), &end);
      if (end == e.atom.c_str() || *end != '\0') {
        error(e, "expected a number or a function term, got '" + e.atom + "'");
        return false;
      }
      out.kind = NumExpr::Kind::kNumber;
      return true;
    }
    if (e.items.empty()) {
      error(e, "empty numeric expression");
      return false;
    }
    const Sexp& head = e.items[0];
    if (head.isAtom() && (head.atom == "+" || head.atom == "-" || head.atom == "*" || head.atom == "/")) {
      out.kind = head.atom == "+"   ? NumExpr::Kind::kAdd
                 : head.atom == "-" ? NumExpr::Kind::kSub
                 : head.atom == "*" ? NumExpr::Kind::kMul
                                    : NumExpr::Kind::kDiv;
      if (e.items.size() < 2 || (out.kind != NumExpr::Kind::kSub && e.items.size() < 3)) {
        error(e, "too few operands for '" + head.atom + "'");
        return false;
      }
      bool ok = true;
      for (std::size_t i = 1; i < e.items.size(); ++i) {
        out.children.emplace_back();
        ok &= numExpr(e.items[i], out.children.back());
      }
      return ok;
    }
    out.kind = NumExpr::Kind::kFunction;
    if (isName(head) && e.items.size() == 1 &&
        ((head.atom == "total-cost" && (allow_metric_functions || !domain_.uses_action_costs)) ||
         (head.atom == "total-time" && allow_metric_functions))) {
      if (head.atom == "total-cost" && !domain_.functions.count("total-cost")) {
        error(e, "undefined function 'total-cost'");
        return false;
      }
      out.function = head.atom;
      return true;
    }
    if (isName(head) && head.atom == "total-cost" && domain_.uses_action_costs) {
      error(e, "(total-cost) of :action-costs can only be increased, not read in an expression");
      return false;
    }
    if (!domain_.uses_numeric_fluents && !domain_.uses_action_costs) {
      error(e, "numeric expression over function '" + (head.isAtom() ? head.atom : toString(head)) +
                   "' needs the requirement :numeric-fluents");
      return false;
    }
    return atom(e, domain_.functions, "function", out.function, out.args);
  }

  bool effect(const Sexp& e, Effect& out) {
    out.loc = {e.line, e.col};
    if (!e.is_list) {
      error(e, "expected an effect, got '" + e.atom + "'");
      return false;
    }
    if (e.items.empty()) {
      out.kind = Effect::Kind::kAnd;
      return true;
    }
    const Sexp& head = e.items[0];
    if (head.isAtom("and")) {
      out.kind = Effect::Kind::kAnd;
      bool ok = true;
      for (std::size_t i = 1; i < e.items.size(); ++i) {
        out.children.emplace_back();
        ok &= effect(e.items[i], out.children.back());
      }
      return ok;
    }
    if (head.isAtom("not")) {
      if (e.items.size() != 2) {
        error(e, "'not' in an effect takes exactly one atom");
        return false;
      }
      out.kind = Effect::Kind::kDelete;
      return atom(e.items[1], domain_.predicates, "predicate", out.predicate, out.args);
    }
    if (head.isAtom("when")) {
      if (e.items.size() != 3) {
        error(e, "expected (when condition effect)");
        return false;
      }
      out.kind = Effect::Kind::kWhen;
      bool a = formula(e.items[1], out.condition);
      out.children.emplace_back();
      bool b = effect(e.items[2], out.children.back());
      return a && b;
    }
    if (head.isAtom("forall")) {
      out.kind = Effect::Kind::kForall;
      if (!quantVars(e, out.vars) || !enterScope(e, out.vars)) return false;
      out.children.emplace_back();
      bool ok = effect(e.items[2], out.children.back());
      scope.pop_back();
      return ok;
    }
    if (head.isAtom() && (head.atom == "increase" || head.atom == "decrease" || head.atom == "assign" ||
                          head.atom == "scale-up" || head.atom == "scale-down")) {
      const bool total_cost = e.items.size() == 3 && e.items[1].isListWith("total-cost") &&
                              e.items[1].items.size() == 1 && domain_.uses_action_costs;
      if (total_cost && head.atom != "increase") {
        error(e, "(total-cost) of :action-costs can only be increased ('" + head.atom + "' effect)");
        return false;
      }
      if (!total_cost && !domain_.uses_numeric_fluents) {
        error(e, "'" + head.atom + "' effect needs the requirement :numeric-fluents" +
                     (head.atom == "increase" ? " (or :action-costs for (increase (total-cost) expr))" : ""));
        return false;
      }
      if (e.items.size() != 3) {
        error(e, "expected (" + head.atom + " (function args...) expression)");
        return false;
      }
      if (total_cost) {
        out.kind = Effect::Kind::kIncreaseCost;
        return numExpr(e.items[2], out.amount);
      }
      out.kind = Effect::Kind::kNumeric;
      out.op = head.atom == "assign"     ? Assign::kAssign
               : head.atom == "increase" ? Assign::kIncrease
               : head.atom == "decrease" ? Assign::kDecrease
               : head.atom == "scale-up" ? Assign::kScaleUp
                                         : Assign::kScaleDown;
      bool a = atom(e.items[1], domain_.functions, "function", out.predicate, out.args);
      bool b = numExpr(e.items[2], out.amount);
      return a && b;
    }
    out.kind = Effect::Kind::kAdd;
    return atom(e, domain_.predicates, "predicate", out.predicate, out.args);
  }

 private:
  const Domain& domain_;
  const std::map<std::string, std::vector<std::string>>& objects_;
  TypeTable types_;
};

// (define (domain|problem NAME) sections...) -> sections, or errors.
const Sexp* defineBody(Parser& p, std::vector<Sexp>& top, const std::string& text, const char* kind,
                       const std::string& file, Diagnostics& d) {
  (void)text;
  if (top.empty()) {
    d.error(file, 1, 1, std::string("empty file: expected (define (") + kind + " ...) ...)");
    return nullptr;
  }
  for (std::size_t i = 1; i < top.size(); ++i)
    p.error(top[i], "unexpected text after the (define ...) expression");
  const Sexp& def = top[0];
  if (!def.isListWith("define") || def.items.size() < 2 || !def.items[1].isListWith(kind) ||
      def.items[1].items.size() != 2) {
    p.error(def, std::string("expected (define (") + kind + " NAME) ...)");
    return nullptr;
  }
  return &def;
}

}  // namespace

bool TypeTable::isSubtype(const std::string& type, const std::string& ancestor) const {
  if (type == ancestor || ancestor == "object") return true;
  std::vector<std::string> todo{type};
  std::set<std::string> seen;
  while (!todo.empty()) {
    std::string t = todo.back();
    todo.pop_back();
    if (t == ancestor) return true;
    if (!seen.insert(t).second) continue;
    auto it = domain_->types.find(t);
    if (it != domain_->types.end())
      for (const auto& p : it->second) todo.push_back(p);
  }
  return false;
}

bool TypeTable::satisfies(const std::vector<std::string>& have, const std::vector<std::string>& want) const {
  for (const auto& h : have)
    for (const auto& w : want)
      if (isSubtype(h, w)) return true;
  return false;
}

bool TypeTable::compatible(const std::vector<std::string>& a, const std::vector<std::string>& b) const {
  return satisfies(a, b) || satisfies(b, a);
}

std::vector<std::string> TypeTable::closure(const std::vector<std::string>& types) const {
  std::vector<std::string> out;
  std::vector<std::string> todo(types.rbegin(), types.rend());
  while (!todo.empty()) {
    std::string t = todo.back();
    todo.pop_back();
    if (std::find(out.begin(), out.end(), t) != out.end()) continue;
    out.push_back(t);
    auto it = domain_->types.find(t);
    if (it != domain_->types.end())
      for (auto p = it->second.rbegin(); p != it->second.rend(); ++p) todo.push_back(*p);
  }
  if (std::find(out.begin(), out.end(), "object") == out.end()) out.push_back("object");
  return out;
}

bool parseDomain(const std::string& text, const std::string& file, Domain& out, Diagnostics& diagnostics) {
  std::size_t before = diagnostics.size();
  std::vector<Sexp> top;
  if (!readSexps(text, file, diagnostics, top) && top.empty()) return false;  // nothing left to check
  Parser p(file, diagnostics);
  out.file = file;
  const Sexp* def = defineBody(p, top, text, "domain", file, diagnostics);
  if (!def) return false;
  out.name = def->items[1].items[1].atom;

  // Pass 1: declarations (requirements, types, constants, predicates, functions).
  std::vector<const Sexp*> actions;
  std::set<std::string> seen_sections;
  for (std::size_t i = 2; i < def->items.size(); ++i) {
    const Sexp& s = def->items[i];
    if (!s.is_list || s.items.empty() || !s.items[0].isAtom()) {
      p.error(s, "expected a domain section like (:predicates ...), got '" + toString(s) + "'");
      continue;
    }
    const std::string& h = s.items[0].atom;
    if (h != ":action" && !seen_sections.insert(h).second) p.error(s, "duplicate section " + h);
    if (h == ":requirements") {
      p.checkRequirements(s, out.requirements);
    } else if (h == ":types") {
      auto list = p.typedList(s.items, 1, false, ":types");
      p.checkDuplicates(list, "type");
      for (const auto& t : list) {
        if (t.name == "object") continue;
        out.types[t.name] = t.types;
      }
    } else if (h == ":constants") {
      out.constants = p.typedList(s.items, 1, false, ":constants");
      p.checkDuplicates(out.constants, "constant");
    } else if (h == ":predicates" || h == ":functions") {
      bool preds = h == ":predicates";
      auto& table = preds ? out.predicates : out.functions;
      for (std::size_t k = 1; k < s.items.size(); ++k) {
        const Sexp& decl = s.items[k];
        if (decl.isAtom("-")) {  // function type "- number"
          if (!preds && k + 1 < s.items.size()) {
            ++k;
            if (!s.items[k].isAtom("number"))
              p.error(s.items[k], "unsupported requirement :object-fluents (function type '" +
                                      toString(s.items[k]) + "')");
          } else {
            p.error(decl, "unexpected '-' in " + h);
          }
          continue;
        }
        if (!decl.is_list || decl.items.empty() || !p.isName(decl.items[0])) {
          p.error(decl, std::string("expected a ") + (preds ? "predicate" : "function") +
                            " declaration like (name ?x - type), got '" + toString(decl) + "'");
          continue;
        }
        PredicateDecl pd;
        pd.name = decl.items[0].atom;
        pd.loc = {decl.line, decl.col};
        // Repeated parameter names are harmless in declarations (IPC logistics has (in ?obj ?obj)).
        pd.params = p.typedList(decl.items, 1, true, preds ? "predicate parameters" : "function parameters");
        if (table.count(pd.name))
          p.error(decl,
                  std::string("duplicate ") + (preds ? "predicate" : "function") + " '" + pd.name + "'");
        else
          table[pd.name] = std::move(pd);
      }
    } else if (h == ":action") {
      actions.push_back(&s);
    } else if (h == ":derived") {
      p.error(s, "unsupported requirement :derived-predicates (section :derived)");
    } else if (h == ":durative-action") {
      p.error(s, "unsupported requirement :durative-actions (section :durative-action)");
    } else if (h == ":constraints") {
      p.error(s, "unsupported requirement :constraints (section :constraints)");
    } else {
      p.error(s, "unknown domain section " + h);
    }
  }
  out.uses_action_costs = out.requirements.count(":action-costs") > 0;
  out.uses_numeric_fluents =
      out.requirements.count(":numeric-fluents") + out.requirements.count(":fluents") > 0;
  for (const auto& [name, f] : out.functions) {
    if (out.uses_numeric_fluents) continue;
    if (name == "total-cost") {
      if (!out.uses_action_costs) p.error(f.loc, "function total-cost needs the requirement :action-costs");
    } else if (!out.uses_action_costs) {
      p.error(f.loc, "function '" + name + "' needs the requirement :numeric-fluents");
    }
  }

  // Types: parents must exist; no cycles.
  TypeTable types(out);
  for (const auto& [name, parents] : out.types)
    for (const auto& par : parents)
      if (par != "object" && !out.types.count(par))
        diagnostics.error(file, 0, 0, "undefined type '" + par + "' (parent of type '" + name + "')");
  auto checkDeclTypes = [&](const std::vector<TypedName>& names) {
    for (const auto& n : names)
      for (const auto& t : n.types)
        if (t != "object" && !out.types.count(t)) p.error(n.loc, "undefined type '" + t + "'");
  };
  checkDeclTypes(out.constants);
  for (const auto& [n, pd] : out.predicates) checkDeclTypes(pd.params);
  for (const auto& [n, pd] : out.functions) checkDeclTypes(pd.params);

  // Pass 2: actions.
  std::map<std::string, std::vector<std::string>> constants;
  for (const auto& c : out.constants) constants[c.name] = c.types;
  std::set<std::string> action_names;
  for (const Sexp* a : actions) {
    const Sexp& s = *a;
    ActionSchema act;
    act.loc = {s.line, s.col};
    if (s.items.size() < 2 || !p.isName(s.items[1])) {
      p.error(s, "expected (:action NAME :parameters (...) :precondition ... :effect ...)");
      continue;
    }
    act.name = s.items[1].atom;
    if (!action_names.insert(act.name).second) p.error(s.items[1], "duplicate action '" + act.name + "'");
    BodyParser body(file, diagnostics, out, constants);
    bool have_effect = false;
    for (std::size_t k = 2; k < s.items.size(); ++k) {
      const Sexp& key = s.items[k];
      if (!key.isAtom() || key.atom.empty() || key.atom[0] != ':' || k + 1 >= s.items.size()) {
        p.error(key, "expected :parameters, :precondition or :effect followed by a value in action '" +
                         act.name + "'");
        continue;
      }
      const Sexp& val = s.items[++k];
      if (key.atom == ":parameters") {
        if (!val.is_list) {
          p.error(val, "expected a parameter list (?x - type ...)");
          continue;
        }
        act.params = p.typedList(val.items, 0, true, "action parameters");
        p.checkDuplicates(act.params, "parameter");
        checkDeclTypes(act.params);
        body.scope.assign(1, act.params);
      } else if (key.atom == ":precondition") {
        body.formula(val, act.precondition);
      } else if (key.atom == ":effect") {
        have_effect = true;
        body.effect(val, act.effect);
      } else {
        p.error(key, "unknown action key " + key.atom + " in action '" + act.name + "'");
      }
    }
    if (!have_effect) p.error(s, "action '" + act.name + "' has no :effect");
    out.actions.push_back(std::move(act));
  }
  return diagnostics.size() == before;
}

bool parseProblem(const std::string& text, const std::string& file, const Domain& domain, Problem& out,
                  Diagnostics& diagnostics) {
  std::size_t before = diagnostics.size();
  std::vector<Sexp> top;
  if (!readSexps(text, file, diagnostics, top) && top.empty()) return false;  // nothing left to check
  Parser p(file, diagnostics);
  out.file = file;
  const Sexp* def = defineBody(p, top, text, "problem", file, diagnostics);
  if (!def) return false;
  out.name = def->items[1].items[1].atom;

  std::map<std::string, std::vector<std::string>> objects;
  for (const auto& c : domain.constants) objects[c.name] = c.types;
  const Sexp* init = nullptr;
  const Sexp* goal = nullptr;
  const Sexp* metric = nullptr;
  std::set<std::string> seen_sections;
  for (std::size_t i = 2; i < def->items.size(); ++i) {
    const Sexp& s = def->items[i];
    if (!s.is_list || s.items.empty() || !s.items[0].isAtom()) {
      p.error(s, "expected a problem section like (:init ...), got '" + toString(s) + "'");
      continue;
    }
    const std::string& h = s.items[0].atom;
    if (!seen_sections.insert(h).second) p.error(s, "duplicate section " + h);
    if (h == ":domain") {
      if (s.items.size() != 2 || !p.isName(s.items[1])) {
        p.error(s, "expected (:domain NAME)");
        continue;
      }
      out.domain_name = s.items[1].atom;
      if (out.domain_name != domain.name)
        p.error(s.items[1], "problem is for domain '" + out.domain_name + "' but the domain file defines '" +
                                domain.name + "'");
    } else if (h == ":requirements") {
      std::set<std::string> reqs;
      p.checkRequirements(s, reqs);
    } else if (h == ":objects") {
      out.objects = p.typedList(s.items, 1, false, ":objects");
      p.checkDuplicates(out.objects, "object");
      for (const auto& o : out.objects) {
        for (const auto& t : o.types)
          if (t != "object" && !domain.types.count(t)) p.error(o.loc, "undefined type '" + t + "'");
        if (objects.count(o.name) && std::any_of(domain.constants.begin(), domain.constants.end(),
                                                 [&](const TypedName& c) { return c.name == o.name; }))
          p.error(o.loc, "object '" + o.name + "' duplicates a domain constant");
        objects[o.name] = o.types;
      }
    } else if (h == ":init") {
      init = &s;
    } else if (h == ":goal") {
      goal = &s;
    } else if (h == ":metric") {
      if (s.items.size() == 3 && s.items[1].isAtom("minimize") && s.items[2].isListWith("total-cost") &&
          s.items[2].items.size() == 1 && domain.uses_action_costs) {
        out.minimize_total_cost = true;
      } else if (!domain.uses_numeric_fluents) {
        p.error(s, domain.uses_action_costs
                       ? "unsupported metric '" + toString(s) +
                             "': only (:metric minimize (total-cost)) without :numeric-fluents"
                       : "(:metric ...) needs the requirement :action-costs or "
                         ":numeric-fluents in the domain");
      } else if (s.items.size() != 3 || !(s.items[1].isAtom("minimize") || s.items[1].isAtom("maximize"))) {
        p.error(s, "expected (:metric minimize|maximize expression)");
      } else {
        metric = &s;
      }
    } else if (h == ":constraints") {
      p.error(s, "unsupported requirement :constraints (section :constraints)");
    } else {
      p.error(s, "unknown problem section " + h);
    }
  }
  BodyParser body(file, diagnostics, domain, objects);
  if (init) {
    for (std::size_t k = 1; k < init->items.size(); ++k) {
      const Sexp& a = init->items[k];
      if (a.isListWith("=")) {
        if (a.items.size() != 3 || !a.items[1].is_list) {
          p.error(a, "expected (= (function args...) number)");
          continue;
        }
        GroundAtom g;
        g.loc = {a.line, a.col};
        std::vector<Term> args;
        if (a.items[1].isListWith("total-cost") && a.items[1].items.size() == 1) {
          g.predicate = "total-cost";
        } else if (!body.atom(a.items[1], domain.functions, "function", g.predicate, args)) {
          continue;
        }
        for (auto& t : args) g.args.push_back(t.name);
        char* end = nullptr;
        double v = a.items[2].isAtom() ? std::strtod(a.items[2].atom.c_str(), &end) : 0;
        if (!a.items[2].isAtom() || end == a.items[2].atom.c_str() || *end != '\0') {
          p.error(a.items[2], "expected a number, got '" + toString(a.items[2]) + "'");
          continue;
        }
        if (out.init_numeric.count(g)) p.error(a, "function value given twice: " + toString(a.items[1]));
        out.init_numeric[g] = v;
        continue;
      }
      if (a.isListWith("not")) {
        p.error(a, "negative literals are not allowed in :init (closed-world assumption)");
        continue;
      }
      if (a.isListWith("at") && a.items.size() == 3 && a.items[1].isAtom() && a.items[2].is_list &&
          !a.items[1].atom.empty() && (std::isdigit(static_cast<unsigned char>(a.items[1].atom[0])) != 0)) {
        p.error(a, "unsupported requirement :timed-initial-literals");
        continue;
      }
      GroundAtom g;
      g.loc = {a.line, a.col};
      std::vector<Term> args;
      if (!body.atom(a, domain.predicates, "predicate", g.predicate, args)) continue;
      for (auto& t : args) g.args.push_back(t.name);
      out.init.push_back(std::move(g));
    }
  } else {
    p.error(*def, "problem has no :init section");
  }
  if (metric) {
    body.allow_metric_functions = true;
    out.has_metric = body.numExpr(metric->items[2], out.metric);
    out.maximize = metric->items[1].isAtom("maximize");
    body.allow_metric_functions = false;
  }
  if (goal) {
    if (goal->items.size() != 2)
      p.error(*goal, "expected (:goal formula)");
    else
      body.formula(goal->items[1], out.goal);
  } else {
    p.error(*def, "problem has no :goal section");
  }
  if (out.domain_name.empty()) p.error(*def, "problem has no (:domain NAME) section");
  return diagnostics.size() == before;
}

}  // namespace asymov::symbolic::pddl
