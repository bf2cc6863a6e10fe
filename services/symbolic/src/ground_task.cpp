// GroundTask: indexes, applicability, successors, lookups; loadTask() wiring parser and grounder.
#include <algorithm>
#include <bit>
#include <cmath>

#include "asymov/symbolic/task.h"
#include "grounder.h"
#include "pddl_parser.h"
#include "sexpr.h"

namespace asymov::symbolic {
namespace {

std::string atomKey(std::string_view predicate, std::span<const std::string> args) {
  std::string k = pddl::toLower(std::string(predicate));
  for (const auto& a : args) {
    k += ' ';
    k += pddl::toLower(a);
  }
  return k;
}

}  // namespace

std::string FactInfo::toString() const {
  std::string s = "(" + predicate;
  for (const auto& a : args) s += " " + a;
  return s + ")";
}

std::string GroundAction::toString() const {
  std::string s = "(" + name;
  for (const auto& a : args) s += " " + a;
  return s + ")";
}

GroundTask::GroundTask(GroundTaskData data) : data_(std::move(data)), initial_(data_.facts.size()) {
  for (FactId f : data_.init) initial_.set(f);
  fact_words_ = initial_.numWords();
  data_.num_init.resize(data_.num_vars.size(), std::nan(""));
  for (double v : data_.num_init) initial_.words().push_back(std::bit_cast<std::uint64_t>(v));
  for (std::size_t i = 0; i < data_.facts.size(); ++i)
    fact_index_[atomKey(data_.facts[i].predicate, data_.facts[i].args)] = static_cast<FactId>(i);
  for (std::size_t i = 0; i < data_.static_facts.size(); ++i)
    static_index_[atomKey(data_.static_facts[i].predicate, data_.static_facts[i].args)] =
        static_cast<std::int32_t>(i);
  for (std::size_t i = 0; i < data_.objects.size(); ++i)
    object_index_[data_.objects[i]] = static_cast<std::int32_t>(i);
  if (data_.object_types.size() < data_.objects.size())
    data_.object_types.resize(data_.objects.size(), {"object"});

  // Watch index: each action watches the precondition fact with the fewest watchers so far.
  const std::size_t nf = data_.facts.size();
  std::vector<std::int32_t> count(nf, 0);
  std::vector<FactId> watch(data_.actions.size(), -1);
  for (std::size_t a = 0; a < data_.actions.size(); ++a) {
    const auto& pre = data_.actions[a].pre;
    if (pre.empty()) {
      no_pre_actions_.push_back(static_cast<ActionId>(a));
      continue;
    }
    FactId best = pre[0];
    for (FactId f : pre)
      if (count[static_cast<std::size_t>(f)] < count[static_cast<std::size_t>(best)]) best = f;
    watch[a] = best;
    ++count[static_cast<std::size_t>(best)];
  }
  watch_start_.assign(nf + 1, 0);
  for (std::size_t f = 0; f < nf; ++f) watch_start_[f + 1] = watch_start_[f] + count[f];
  watch_actions_.resize(static_cast<std::size_t>(watch_start_[nf]));
  std::vector<std::int32_t> fill(watch_start_.begin(), watch_start_.end() - 1);
  for (std::size_t a = 0; a < data_.actions.size(); ++a)
    if (watch[a] >= 0)
      watch_actions_[static_cast<std::size_t>(fill[static_cast<std::size_t>(watch[a])]++)] =
          static_cast<ActionId>(a);

  // Achievers.
  std::vector<std::vector<ActionId>> ach(nf);
  for (std::size_t a = 0; a < data_.actions.size(); ++a) {
    const auto& act = data_.actions[a];
    for (FactId f : act.add) ach[static_cast<std::size_t>(f)].push_back(static_cast<ActionId>(a));
    for (const auto& c : act.cond)
      for (FactId f : c.add) ach[static_cast<std::size_t>(f)].push_back(static_cast<ActionId>(a));
  }
  achiever_start_.assign(nf + 1, 0);
  for (std::size_t f = 0; f < nf; ++f) {
    auto& v = ach[f];
    std::sort(v.begin(), v.end());
    v.erase(std::unique(v.begin(), v.end()), v.end());
    achiever_start_[f + 1] = achiever_start_[f] + static_cast<std::int32_t>(v.size());
    achiever_actions_.insert(achiever_actions_.end(), v.begin(), v.end());
  }
}

bool GroundTask::isApplicable(const State& s, ActionId a) const {
  const auto& act = data_.actions[static_cast<std::size_t>(a)];
  if (!s.testAll(act.pre) || !s.testNone(act.neg_pre)) return false;
  if (act.num_pre.empty() && act.num_eff.empty()) return true;
  const std::uint64_t* values = numericWords(s);
  if (!numericHold(s, act.num_pre)) return false;
  // An effect reading an undefined value (or dividing by zero) makes the action inapplicable.
  for (const auto& e : act.num_eff)
    if (std::isnan(e.amount.eval(values)) ||
        (e.op != NumericAssign::kAssign && std::isnan(std::bit_cast<double>(values[e.var]))))
      return false;
  return true;
}

bool GroundTask::numericHold(const State& s, const std::vector<std::int32_t>& conditions) const {
  if (conditions.empty()) return true;
  const std::uint64_t* values = numericWords(s);
  for (auto c : conditions)
    if (!data_.num_conditions[static_cast<std::size_t>(c)].holds(values)) return false;
  return true;
}

double GroundTask::numericValue(const State& s, NumVarId v) const {
  return std::bit_cast<double>(numericWords(s)[static_cast<std::size_t>(v)]);
}

void GroundTask::numericValues(const State& s, std::vector<double>& out) const {
  out.resize(data_.num_vars.size());
  for (std::size_t v = 0; v < out.size(); ++v) out[v] = numericValue(s, static_cast<NumVarId>(v));
}

void GroundTask::applicable(const State& s, std::vector<ActionId>& out) const {
  out.clear();
  for (ActionId a : no_pre_actions_)
    if (isApplicable(s, a)) out.push_back(a);
  s.forEachTrue(
      [&](FactId f) {
        for (std::int32_t i = watch_start_[static_cast<std::size_t>(f)];
             i < watch_start_[static_cast<std::size_t>(f) + 1]; ++i) {
          ActionId a = watch_actions_[static_cast<std::size_t>(i)];
          if (isApplicable(s, a)) out.push_back(a);
        }
      },
      fact_words_);
}

void GroundTask::successorInPlace(const State& s, ActionId a, State& out) const {
  const auto& act = data_.actions[static_cast<std::size_t>(a)];
  out = s;
  if (!act.num_eff.empty()) {
    const std::uint64_t* before = numericWords(s);
    std::uint64_t* after = out.words().data() + fact_words_;
    for (const auto& e : act.num_eff) {
      const double amount = e.amount.eval(before);
      // Amounts are read in the state before the action; two effects on one variable both apply.
      const double old = std::bit_cast<double>(after[e.var]);
      double v = amount;
      switch (e.op) {
        case NumericAssign::kAssign:
          break;
        case NumericAssign::kIncrease:
          v = old + amount;
          break;
        case NumericAssign::kDecrease:
          v = old - amount;
          break;
        case NumericAssign::kScaleUp:
          v = old * amount;
          break;
        case NumericAssign::kScaleDown:
          v = amount == 0 ? std::nan("") : old / amount;
          break;
      }
      if (v == 0) v = 0;  // -0.0 and 0.0: one state
      after[e.var] = std::bit_cast<std::uint64_t>(v);
    }
  }
  if (act.cond.empty()) {
    for (FactId f : act.del) out.reset(f);
    for (FactId f : act.add) out.set(f);
    return;
  }
  for (FactId f : act.del) out.reset(f);
  for (const auto& c : act.cond)
    if (s.testAll(c.pre) && s.testNone(c.neg_pre))
      for (FactId f : c.del) out.reset(f);
  for (FactId f : act.add) out.set(f);
  for (const auto& c : act.cond)
    if (s.testAll(c.pre) && s.testNone(c.neg_pre))
      for (FactId f : c.add) out.set(f);
}

State GroundTask::successor(const State& s, ActionId a) const {
  State out;
  successorInPlace(s, a, out);
  return out;
}

std::optional<FactId> GroundTask::findFact(std::string_view predicate,
                                           std::span<const std::string> args) const {
  auto it = fact_index_.find(atomKey(predicate, args));
  if (it == fact_index_.end()) return std::nullopt;
  return it->second;
}

bool GroundTask::isStaticFact(std::string_view predicate, std::span<const std::string> args) const {
  return static_index_.count(atomKey(predicate, args)) > 0;
}

std::optional<ActionId> GroundTask::findAction(std::string_view name,
                                               std::span<const std::string> args) const {
  std::string n = pddl::toLower(std::string(name));
  for (std::size_t a = 0; a < data_.actions.size(); ++a) {
    const auto& act = data_.actions[a];
    if (act.name != n || act.args.size() != args.size()) continue;
    bool same = true;
    for (std::size_t i = 0; i < args.size() && same; ++i) same = act.args[i] == pddl::toLower(args[i]);
    if (same) return static_cast<ActionId>(a);
  }
  return std::nullopt;
}

std::vector<ActionId> GroundTask::actionsTouching(std::string_view predicate) const {
  std::string p = pddl::toLower(std::string(predicate));
  auto touches = [&](const std::vector<FactId>& fs) {
    for (FactId f : fs)
      if (data_.facts[static_cast<std::size_t>(f)].predicate == p) return true;
    return false;
  };
  std::vector<ActionId> out;
  for (std::size_t a = 0; a < data_.actions.size(); ++a) {
    const auto& act = data_.actions[a];
    bool t = touches(act.pre) || touches(act.neg_pre) || touches(act.add) || touches(act.del);
    for (const auto& c : act.cond)
      t = t || touches(c.pre) || touches(c.neg_pre) || touches(c.add) || touches(c.del);
    for (auto si : act.static_pre) t = t || data_.static_facts[static_cast<std::size_t>(si)].predicate == p;
    if (t) out.push_back(static_cast<ActionId>(a));
  }
  return out;
}

std::span<const ActionId> GroundTask::achievers(FactId f) const {
  auto b = static_cast<std::size_t>(achiever_start_[static_cast<std::size_t>(f)]);
  auto e = static_cast<std::size_t>(achiever_start_[static_cast<std::size_t>(f) + 1]);
  return {achiever_actions_.data() + b, e - b};
}

bool GroundTask::objectIsOfType(std::string_view object, std::string_view type) const {
  auto it = object_index_.find(pddl::toLower(std::string(object)));
  if (it == object_index_.end()) return false;
  std::string t = pddl::toLower(std::string(type));
  const auto& types = data_.object_types[static_cast<std::size_t>(it->second)];
  return std::find(types.begin(), types.end(), t) != types.end();
}

double GroundTask::planCost(std::span<const ActionId> plan) const {
  double c = 0;
  for (ActionId a : plan) c += data_.actions[static_cast<std::size_t>(a)].cost;
  return c;
}

StatusOr<std::shared_ptr<const GroundTask>> loadTaskFromText(
    const std::string& domain_text, const std::string& domain_name, const std::string& problem_text,
    const std::string& problem_name, Diagnostics& diagnostics, const Deadline& deadline) {
  pddl::Domain domain;
  if (!pddl::parseDomain(domain_text, domain_name, domain, diagnostics))
    return invalidArgument("errors in domain file " + domain_name);
  pddl::Problem problem;
  if (!pddl::parseProblem(problem_text, problem_name, domain, problem, diagnostics))
    return invalidArgument("errors in problem file " + problem_name);
  GroundTaskData data;
  if (Status grounded = groundTask(domain, problem, data, diagnostics, deadline); !grounded.isOk())
    return grounded;
  return std::shared_ptr<const GroundTask>(std::make_shared<GroundTask>(std::move(data)));
}

StatusOr<std::shared_ptr<const GroundTask>> loadTask(const std::string& domain_path,
                                                     const std::string& problem_path,
                                                     Diagnostics& diagnostics, const Deadline& deadline) {
  std::string d, p;
  bool ok_d = pddl::readFile(domain_path, d, diagnostics);
  bool ok_p = pddl::readFile(problem_path, p, diagnostics);
  if (!ok_d || !ok_p) return invalidArgument("cannot read input files");
  return loadTaskFromText(d, domain_path, p, problem_path, diagnostics, deadline);
}

}  // namespace asymov::symbolic
