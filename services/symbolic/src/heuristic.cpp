// Relaxed exploration with counters (h_add / h_max) and FF relaxed-plan extraction.
#include "asymov/symbolic/heuristic.h"

#include <algorithm>
#include <cmath>

#include "numeric_relaxation.h"

namespace asymov::symbolic {

RelaxedHeuristic::~RelaxedHeuristic() = default;
RelaxedHeuristic::RelaxedHeuristic(RelaxedHeuristic&&) noexcept = default;

RelaxedHeuristic::RelaxedHeuristic(std::shared_ptr<const GroundTask> task, Kind kind, CostType cost_type)
    : task_(std::move(task)), kind_(kind), cost_type_(cost_type) {
  const auto& actions = task_->actions();
  nf_ = task_->numFacts();
  const std::size_t num_conditions = task_->numericConditions().size();
  if (task_->hasNumeric()) numeric_ = std::make_unique<internal::NumericRelaxation>(*task_);
  action_op_.assign(actions.size(), -1);
  std::vector<FactId> pre;
  auto addOp = [&](ActionId a, std::vector<FactId> p, const std::vector<FactId>& eff, bool main = false) {
    const bool numeric_effects = main && !actions[static_cast<std::size_t>(a)].num_eff.empty();
    if (eff.empty() && !numeric_effects) return;
    if (numeric_effects) action_op_[static_cast<std::size_t>(a)] = static_cast<std::int32_t>(ops_.size());
    std::sort(p.begin(), p.end());
    p.erase(std::unique(p.begin(), p.end()), p.end());
    UnaryOp op;
    op.pre_begin = static_cast<std::int32_t>(op_pre_.size());
    op_pre_.insert(op_pre_.end(), p.begin(), p.end());
    op.pre_end = static_cast<std::int32_t>(op_pre_.size());
    op.eff_begin = static_cast<std::int32_t>(op_eff_.size());
    op_eff_.insert(op_eff_.end(), eff.begin(), eff.end());
    op.eff_end = static_cast<std::int32_t>(op_eff_.size());
    op.action = a;
    ops_.push_back(op);
  };
  for (std::size_t a = 0; a < actions.size(); ++a) {
    const auto& act = actions[a];
    std::vector<FactId> main_pre = act.pre;
    for (auto c : act.num_pre) main_pre.push_back(static_cast<FactId>(nf_) + c);
    addOp(static_cast<ActionId>(a), main_pre, act.add, true);
    for (const auto& c : act.cond) {
      pre = main_pre;
      pre.insert(pre.end(), c.pre.begin(), c.pre.end());
      addOp(static_cast<ActionId>(a), pre, c.add);
    }
  }
  const std::size_t nf = nf_ + num_conditions;  // facts and numeric pseudo-facts
  std::vector<std::int32_t> count(nf + 1, 0);
  for (const auto& op : ops_) {
    if (op.pre_begin == op.pre_end) no_pre_ops_.push_back(static_cast<std::int32_t>(&op - ops_.data()));
    for (auto i = op.pre_begin; i < op.pre_end; ++i)
      ++count[static_cast<std::size_t>(op_pre_[static_cast<std::size_t>(i)]) + 1];
  }
  pre_of_start_.assign(nf + 1, 0);
  for (std::size_t f = 0; f < nf; ++f) pre_of_start_[f + 1] = pre_of_start_[f] + count[f + 1];
  pre_of_ops_.resize(static_cast<std::size_t>(pre_of_start_[nf]));
  std::vector<std::int32_t> fill(pre_of_start_.begin(), pre_of_start_.end() - 1);
  for (std::size_t o = 0; o < ops_.size(); ++o)
    for (auto i = ops_[o].pre_begin; i < ops_[o].pre_end; ++i)
      pre_of_ops_[static_cast<std::size_t>(
          fill[static_cast<std::size_t>(op_pre_[static_cast<std::size_t>(i)])]++)] =
          static_cast<std::int32_t>(o);
  goal_ = task_->goalFacts();
  for (auto c : task_->goalNumericConditions()) goal_.push_back(static_cast<FactId>(nf_) + c);
  op_fired_.assign(ops_.size(), 0);
  condition_initial_.assign(num_conditions, 0);
  op_pre_count_.resize(ops_.size());
  op_base_cost_.resize(ops_.size());
  op_cost_scratch_.resize(ops_.size());
  base_costs_integral_ = true;
  for (std::size_t o = 0; o < ops_.size(); ++o) {
    op_pre_count_[o] = ops_[o].pre_end - ops_[o].pre_begin;
    double c = cost_type_ == CostType::kUnit ? 1 : actions[static_cast<std::size_t>(ops_[o].action)].cost;
    if (cost_type_ == CostType::kPlusOne) c += 1;
    op_base_cost_[o] = c;
    if (c != std::floor(c) || c > 1e6) base_costs_integral_ = false;
  }
  fact_cost_.assign(nf, kInfinity);
  supporter_.assign(nf, -1);
  unsatisfied_.assign(ops_.size(), 0);
  op_cost_acc_.assign(ops_.size(), 0);
  marked_.assign(nf, 0);
  action_marked_.assign(actions.size(), 0);
}

double RelaxedHeuristic::opCost(const UnaryOp& op, std::span<const double> cost_override) const {
  if (cost_override.empty()) return op_base_cost_[static_cast<std::size_t>(&op - ops_.data())];
  double o = cost_override[static_cast<std::size_t>(op.action)];
  if (std::isinf(o)) return kInfinity;
  if (cost_type_ == CostType::kUnit && o == 1) return 1;
  return cost_type_ == CostType::kPlusOne ? o + 1 : o;
}

void RelaxedHeuristic::push(double c, FactId f) {
  if (integral_) {
    auto b = static_cast<std::size_t>(c);
    if (b >= buckets_.size()) buckets_.resize(b + 1);
    buckets_[b].push_back(f);
    ++queued_;
  } else {
    heap_.emplace_back(c, f);
    std::push_heap(heap_.begin(), heap_.end(), HeapGreater{});
  }
}

bool RelaxedHeuristic::pop(double& c, FactId& f) {
  if (integral_) {
    if (queued_ == 0) return false;
    while (buckets_[bucket_index_].empty()) ++bucket_index_;
    f = buckets_[bucket_index_].back();
    buckets_[bucket_index_].pop_back();
    --queued_;
    c = static_cast<double>(bucket_index_);
    return true;
  }
  if (heap_.empty()) return false;
  std::pop_heap(heap_.begin(), heap_.end(), HeapGreater{});
  c = heap_.back().first;
  f = heap_.back().second;
  heap_.pop_back();
  return true;
}

double RelaxedHeuristic::queueMin() const {
  if (integral_) {
    if (queued_ == 0) return kInfinity;
    std::size_t b = bucket_index_;
    while (buckets_[b].empty()) ++b;
    return static_cast<double>(b);
  }
  return heap_.empty() ? kInfinity : heap_.front().first;
}

void RelaxedHeuristic::clearQueue() {
  for (std::size_t b = bucket_index_; b < buckets_.size(); ++b) buckets_[b].clear();
  bucket_index_ = 0;
  queued_ = 0;
  heap_.clear();
}

void RelaxedHeuristic::fire(std::int32_t o) {
  double c = op_cost_[o];
  if (std::isinf(c)) return;
  const UnaryOp& op = ops_[static_cast<std::size_t>(o)];
  double total = op_cost_acc_[static_cast<std::size_t>(o)] + c;
  for (auto i = op.eff_begin; i < op.eff_end; ++i) {
    FactId e = op_eff_[static_cast<std::size_t>(i)];
    if (total < fact_cost_[static_cast<std::size_t>(e)]) {
      fact_cost_[static_cast<std::size_t>(e)] = total;
      supporter_[static_cast<std::size_t>(e)] = o;
      push(total, e);
    }
  }
  if (numeric_ && action_op_[static_cast<std::size_t>(op.action)] == o) applyNumeric(o, total);
}

void RelaxedHeuristic::applyNumeric(std::int32_t o, double total) {
  op_fired_[static_cast<std::size_t>(o)] = 1;
  numeric_work_.assign(1, o);
  // Each re-application widens some interval; bounded all the same (interval widening by assign
  // chains could in principle go on), after which the relaxation is only less informed.
  std::size_t budget = 64 + 4 * ops_.size();
  while (!numeric_work_.empty() && budget-- > 0) {
    const std::int32_t p = numeric_work_.back();
    numeric_work_.pop_back();
    changed_.clear();
    numeric_->apply(ops_[static_cast<std::size_t>(p)].action, changed_);
    for (NumVarId v : changed_) {
      for (auto c : numeric_->conditionsReading(v)) {
        const auto f = nf_ + static_cast<std::size_t>(c);
        if (std::isinf(fact_cost_[f]) && numeric_->satisfiable(c)) {
          fact_cost_[f] = total;
          supporter_[f] = p;
          push(total, static_cast<FactId>(f));
        }
      }
      for (ActionId a : numeric_->effectsReading(v)) {
        const std::int32_t q = action_op_[static_cast<std::size_t>(a)];
        if (q >= 0 && q != p && op_fired_[static_cast<std::size_t>(q)]) numeric_work_.push_back(q);
      }
    }
  }
}

void RelaxedHeuristic::process(double c, FactId f) {
  if (c > fact_cost_[static_cast<std::size_t>(f)]) return;  // stale entry
  if (marked_[static_cast<std::size_t>(f)] == 2) {
    marked_[static_cast<std::size_t>(f)] = 0;
    --goals_left_;
  }
  const bool is_max = kind_ == Kind::kMax;
  const std::int32_t end = pre_of_start_[static_cast<std::size_t>(f) + 1];
  for (auto i = pre_of_start_[static_cast<std::size_t>(f)]; i < end; ++i) {
    auto o = pre_of_ops_[static_cast<std::size_t>(i)];
    auto& acc = op_cost_acc_[static_cast<std::size_t>(o)];
    acc = is_max ? std::max(acc, c) : acc + c;
    if (--unsatisfied_[static_cast<std::size_t>(o)] == 0) fire(o);
  }
}

double RelaxedHeuristic::factCost(FactId f) {
  // The exploration stops once the goals are reached; finish it as far as `f` needs.
  double c;
  FactId g;
  while (fact_cost_[static_cast<std::size_t>(f)] > queueMin() && pop(c, g)) process(c, g);
  return fact_cost_[static_cast<std::size_t>(f)];
}

double RelaxedHeuristic::explore(const State& s, std::span<const double> cost_override) {
  const bool is_max = kind_ == Kind::kMax;
  const std::size_t num_ops = ops_.size();
  clearQueue();
  std::fill(fact_cost_.begin(), fact_cost_.end(), kInfinity);
  std::fill(supporter_.begin(), supporter_.end(), -1);
  std::copy(op_pre_count_.begin(), op_pre_count_.end(), unsatisfied_.begin());
  std::fill(op_cost_acc_.begin(), op_cost_acc_.end(), 0.0);
  // Per-evaluation op costs; integral costs use a bucket queue (Dial), others a binary heap.
  op_cost_ = op_base_cost_.data();
  integral_ = base_costs_integral_;
  if (!cost_override.empty()) {
    for (std::size_t o = 0; o < num_ops; ++o) {
      double c = opCost(ops_[o], cost_override);
      op_cost_scratch_[o] = c;
      if (!std::isinf(c) && (c != std::floor(c) || c > 1e6)) integral_ = false;
    }
    op_cost_ = op_cost_scratch_.data();
  }
  s.forEachTrue(
      [&](FactId f) {
        fact_cost_[static_cast<std::size_t>(f)] = 0;
        push(0, f);
      },
      task_->factWords());
  if (numeric_) {
    numeric_->reset(s);
    std::fill(op_fired_.begin(), op_fired_.end(), 0);
    for (std::size_t c = 0; c < condition_initial_.size(); ++c) {
      condition_initial_[c] = numeric_->satisfiable(static_cast<std::int32_t>(c)) ? 1 : 0;
      if (!condition_initial_[c]) continue;
      fact_cost_[nf_ + c] = 0;
      push(0, static_cast<FactId>(nf_ + c));
    }
  }
  for (auto o : no_pre_ops_) fire(o);
  // Goal counter: stop once every goal fact is popped.
  goals_left_ = 0;
  for (FactId g : goal_)
    if (!marked_[static_cast<std::size_t>(g)]) {
      marked_[static_cast<std::size_t>(g)] = 2;
      ++goals_left_;
    }
  double c;
  FactId f;
  while (goals_left_ > 0 && pop(c, f)) process(c, f);
  for (FactId g : goal_) marked_[static_cast<std::size_t>(g)] = 0;
  double h = 0;
  for (FactId g : goal_) {
    double gc = fact_cost_[static_cast<std::size_t>(g)];
    if (std::isinf(gc)) return kInfinity;
    h = is_max ? std::max(h, gc) : h + gc;
  }
  return h;
}

void RelaxedHeuristic::extractRelaxedPlan(const State& s, HeuristicResult& out, bool helpful) {
  const auto& actions = task_->actions();
  stack_.clear();
  std::vector<FactId> marked_list;
  for (FactId g : goal_)
    if (!trueIn(s, g) && !marked_[static_cast<std::size_t>(g)]) {
      marked_[static_cast<std::size_t>(g)] = 1;
      marked_list.push_back(g);
      stack_.push_back(g);
    }
  std::vector<std::int32_t> plan_ops;
  double h = 0;
  while (!stack_.empty()) {
    FactId f = stack_.back();
    stack_.pop_back();
    std::int32_t o = supporter_[static_cast<std::size_t>(f)];
    if (o < 0) continue;
    const UnaryOp& op = ops_[static_cast<std::size_t>(o)];
    if (!action_marked_[static_cast<std::size_t>(op.action)]) {
      action_marked_[static_cast<std::size_t>(op.action)] = 1;
      plan_ops.push_back(o);
    }
    for (auto i = op.pre_begin; i < op.pre_end; ++i) {
      FactId p = op_pre_[static_cast<std::size_t>(i)];
      if (!trueIn(s, p) && !marked_[static_cast<std::size_t>(p)]) {
        marked_[static_cast<std::size_t>(p)] = 1;
        marked_list.push_back(p);
        stack_.push_back(p);
      }
    }
  }
  // Order by precondition cost (a valid relaxed order), price each distinct action once.
  std::stable_sort(plan_ops.begin(), plan_ops.end(), [&](std::int32_t a, std::int32_t b) {
    return op_cost_acc_[static_cast<std::size_t>(a)] < op_cost_acc_[static_cast<std::size_t>(b)];
  });
  out.relaxed_plan.clear();
  for (auto o : plan_ops) {
    const UnaryOp& op = ops_[static_cast<std::size_t>(o)];
    out.relaxed_plan.push_back(op.action);
    h += opCost(op, override_);
  }
  out.h = h;
  // Helpful actions: applicable actions adding a marked fact whose supporter is applicable now.
  out.helpful_actions.clear();
  for (FactId f : marked_list) {
    if (!helpful) break;
    std::int32_t o = supporter_[static_cast<std::size_t>(f)];
    if (o < 0) continue;
    const UnaryOp& op = ops_[static_cast<std::size_t>(o)];
    bool first_layer = true;
    for (auto i = op.pre_begin; i < op.pre_end && first_layer; ++i)
      first_layer = trueIn(s, op_pre_[static_cast<std::size_t>(i)]);
    if (!first_layer) continue;
    if (static_cast<std::size_t>(f) >= nf_) {  // a numeric condition: its supporter is the helpful action
      const ActionId a = op.action;
      if (action_marked_[static_cast<std::size_t>(a)] == 2 || !task_->isApplicable(s, a)) continue;
      if (!override_.empty() && std::isinf(override_[static_cast<std::size_t>(a)])) continue;
      action_marked_[static_cast<std::size_t>(a)] = 2;
      out.helpful_actions.push_back(a);
      continue;
    }
    for (ActionId a : task_->achievers(f)) {
      if (action_marked_[static_cast<std::size_t>(a)] == 2) continue;
      if (!override_.empty() && std::isinf(override_[static_cast<std::size_t>(a)])) continue;
      if (!task_->isApplicable(s, a)) continue;
      const auto& act = actions[static_cast<std::size_t>(a)];
      bool adds = std::find(act.add.begin(), act.add.end(), f) != act.add.end();
      for (std::size_t k = 0; k < act.cond.size() && !adds; ++k) {
        const auto& c = act.cond[k];
        adds = std::find(c.add.begin(), c.add.end(), f) != c.add.end() && s.testAll(c.pre) &&
               s.testNone(c.neg_pre);
      }
      if (!adds) continue;
      action_marked_[static_cast<std::size_t>(a)] = 2;
      out.helpful_actions.push_back(a);
    }
  }
  for (FactId f : marked_list) marked_[static_cast<std::size_t>(f)] = 0;
  for (auto o : plan_ops)
    action_marked_[static_cast<std::size_t>(ops_[static_cast<std::size_t>(o)].action)] = 0;
  for (ActionId a : out.helpful_actions) action_marked_[static_cast<std::size_t>(a)] = 0;
}

HeuristicResult RelaxedHeuristic::evaluate(const State& s, std::span<const double> cost_override) {
  HeuristicResult r;
  override_ = cost_override;
  double h = explore(s, cost_override);
  if (std::isinf(h)) {
    r.h = kInfinity;
    r.dead_end = true;
    return r;
  }
  if (kind_ == Kind::kFF) {
    extractRelaxedPlan(s, r, true);
  } else {
    r.h = h;
  }
  return r;
}

double RelaxedHeuristic::value(const State& s, std::span<const double> cost_override) {
  scratch_result_.relaxed_plan.clear();
  override_ = cost_override;
  double h = explore(s, cost_override);
  if (std::isinf(h)) return kInfinity;
  if (kind_ != Kind::kFF) return h;
  extractRelaxedPlan(s, scratch_result_, false);
  return scratch_result_.h;
}

std::vector<HeuristicResult> RelaxedHeuristic::evaluateBatch(std::span<const State> states,
                                                             std::span<const double> cost_override) {
  std::vector<HeuristicResult> out;
  out.reserve(states.size());
  for (const auto& s : states) out.push_back(evaluate(s, cost_override));
  return out;
}

}  // namespace asymov::symbolic
