// Fact landmarks by back-chaining over first achievers, and the landmark-count heuristic (see
// landmarks.h for the definitions and the papers).
#include "asymov/symbolic/landmarks.h"

#include <algorithm>
#include <deque>

namespace asymov::symbolic {
namespace {

// The delete relaxation as unary-precondition-counting operators: one per action (its unconditional
// adds) and one per conditional effect (action pre + effect pre -> effect adds). Negative
// preconditions are ignored, as in every relaxed heuristic of the engine.
struct RelaxedOps {
  struct Op {
    std::vector<FactId> pre;  // sorted, distinct
    std::vector<FactId> add;
  };
  std::vector<Op> ops;
  std::vector<std::vector<std::int32_t>> pre_of;     // fact -> ops with it as a precondition
  std::vector<std::vector<std::int32_t>> adders_of;  // fact -> ops adding it

  explicit RelaxedOps(const GroundTask& task) : pre_of(task.numFacts()), adders_of(task.numFacts()) {
    for (const GroundAction& a : task.actions()) {
      auto add_op = [&](std::vector<FactId> pre, const std::vector<FactId>& add) {
        if (add.empty()) return;
        std::sort(pre.begin(), pre.end());
        pre.erase(std::unique(pre.begin(), pre.end()), pre.end());
        const auto id = static_cast<std::int32_t>(ops.size());
        for (FactId f : pre) pre_of[static_cast<std::size_t>(f)].push_back(id);
        for (FactId f : add) adders_of[static_cast<std::size_t>(f)].push_back(id);
        ops.push_back({std::move(pre), add});
      };
      add_op(a.pre, a.add);
      for (const ConditionalEffect& c : a.cond) {
        std::vector<FactId> pre = a.pre;
        pre.insert(pre.end(), c.pre.begin(), c.pre.end());
        add_op(std::move(pre), c.add);
      }
    }
  }

  // Facts relaxed-reachable from `init` when no operator adding `excluded` (or -1: none) may fire.
  std::vector<std::uint8_t> reachable(const std::vector<FactId>& init, FactId excluded) const {
    std::vector<std::uint8_t> reached(pre_of.size(), 0);
    std::vector<std::int32_t> missing(ops.size());
    std::vector<FactId> queue;
    auto fire = [&](std::size_t op) {
      for (FactId f : ops[op].add) {
        if (!reached[static_cast<std::size_t>(f)]) {
          reached[static_cast<std::size_t>(f)] = 1;
          queue.push_back(f);
        }
      }
    };
    auto blocked = [&](std::size_t op) {
      return excluded >= 0 &&
             std::find(ops[op].add.begin(), ops[op].add.end(), excluded) != ops[op].add.end();
    };
    for (FactId f : init) {
      if (!reached[static_cast<std::size_t>(f)]) {
        reached[static_cast<std::size_t>(f)] = 1;
        queue.push_back(f);
      }
    }
    for (std::size_t op = 0; op < ops.size(); ++op) {
      missing[op] = static_cast<std::int32_t>(ops[op].pre.size());
      if (missing[op] == 0 && !blocked(op)) fire(op);
    }
    for (std::size_t head = 0; head < queue.size(); ++head) {
      for (std::int32_t op : pre_of[static_cast<std::size_t>(queue[head])]) {
        if (--missing[static_cast<std::size_t>(op)] == 0 && !blocked(static_cast<std::size_t>(op)))
          fire(static_cast<std::size_t>(op));
      }
    }
    return reached;
  }
};

}  // namespace

LandmarkGraph::LandmarkGraph(const GroundTask& task) : landmark_of_(task.numFacts(), -1) {
  const RelaxedOps relaxed(task);
  const State& init_state = task.initialState();
  std::vector<FactId> init;
  init_state.forEachTrue([&](FactId f) { init.push_back(f); }, task.factWords());

  auto add_landmark = [&](FactId f, bool goal) {
    std::int32_t& id = landmark_of_[static_cast<std::size_t>(f)];
    if (id < 0) {
      id = static_cast<std::int32_t>(facts_.size());
      facts_.push_back(f);
      parents_.emplace_back();
      is_goal_.push_back(0);
    }
    if (goal) is_goal_[static_cast<std::size_t>(id)] = 1;
    return id;
  };
  std::deque<std::int32_t> queue;
  for (FactId g : task.goalFacts()) queue.push_back(add_landmark(g, true));

  while (!queue.empty()) {
    const std::int32_t l = queue.front();
    queue.pop_front();
    const FactId fact = facts_[static_cast<std::size_t>(l)];
    if (init_state.test(fact)) continue;  // true from the start: nothing must precede it
    const std::vector<std::uint8_t> reached = relaxed.reachable(init, fact);
    // First achievers: adders of the landmark applicable before it is first reached.
    std::vector<FactId> shared;
    bool first = true;
    for (std::int32_t op : relaxed.adders_of[static_cast<std::size_t>(fact)]) {
      const auto& pre = relaxed.ops[static_cast<std::size_t>(op)].pre;
      if (!std::all_of(pre.begin(), pre.end(),
                       [&](FactId p) { return reached[static_cast<std::size_t>(p)]; }))
        continue;
      if (first) {
        shared = pre;
        first = false;
      } else {
        std::vector<FactId> both;
        std::set_intersection(shared.begin(), shared.end(), pre.begin(), pre.end(), std::back_inserter(both));
        shared.swap(both);
      }
    }
    if (first) {  // no first achiever: the landmark (so a goal) is relaxed-unreachable
      unreachable_ = true;
      continue;
    }
    for (FactId p : shared) {
      const bool is_new = landmark_of_[static_cast<std::size_t>(p)] < 0;
      const std::int32_t pid = add_landmark(p, false);
      auto& parents = parents_[static_cast<std::size_t>(l)];
      if (pid != l && std::find(parents.begin(), parents.end(), pid) == parents.end()) parents.push_back(pid);
      if (is_new) queue.push_back(pid);
    }
  }
}

std::size_t LandmarkGraph::numOrderings() const {
  std::size_t n = 0;
  for (const auto& p : parents_) n += p.size();
  return n;
}

LandmarkCountHeuristic::LandmarkCountHeuristic(const GroundTask& task, const LandmarkGraph& graph)
    : task_(task), graph_(graph), words_((graph.size() + 63) / 64), children_(graph.size()) {
  for (std::size_t i = 0; i < graph.size(); ++i)
    for (std::int32_t p : graph.parents(i))
      children_[static_cast<std::size_t>(p)].push_back(static_cast<std::int32_t>(i));
}

bool LandmarkCountHeuristic::parentsReached(const LandmarkSet& reached, std::size_t i) const {
  for (std::int32_t p : graph_.parents(i))
    if (!test(reached, static_cast<std::size_t>(p))) return false;
  return true;
}

LandmarkSet LandmarkCountHeuristic::initialReached(const State& initial) const {
  LandmarkSet reached(words_, 0);
  for (std::size_t i = 0; i < graph_.size(); ++i)
    if (initial.test(graph_.fact(i))) set(reached, i);
  return reached;
}

LandmarkSet LandmarkCountHeuristic::reachedAfter(const LandmarkSet& parent, const State& state) const {
  LandmarkSet reached = parent;
  for (std::size_t i = 0; i < graph_.size(); ++i)
    if (!test(parent, i) && state.test(graph_.fact(i)) && parentsReached(parent, i)) set(reached, i);
  return reached;
}

double LandmarkCountHeuristic::value(const State& state, const LandmarkSet& reached) const {
  std::size_t h = 0;
  for (std::size_t i = 0; i < graph_.size(); ++i) {
    if (!test(reached, i)) {
      ++h;
      continue;
    }
    if (state.test(graph_.fact(i))) continue;
    // Reached but false now: needed again if it is a goal or must precede an unreached landmark.
    bool needed = graph_.isGoal(i);
    for (std::size_t k = 0; !needed && k < children_[i].size(); ++k)
      needed = !test(reached, static_cast<std::size_t>(children_[i][k]));
    if (needed) ++h;
  }
  return static_cast<double>(h);
}

void LandmarkCountHeuristic::preferredOperators(const State& state, const LandmarkSet& reached,
                                                const std::vector<ActionId>& applicable,
                                                std::vector<ActionId>& out) const {
  out.clear();
  const auto& actions = task_.actions();
  auto takes_next = [&](FactId f) {
    const std::int32_t l = graph_.landmarkOf(f);
    if (l < 0 || state.test(f)) return false;
    const auto i = static_cast<std::size_t>(l);
    return (!test(reached, i) && parentsReached(reached, i)) || (test(reached, i) && graph_.isGoal(i));
  };
  for (ActionId a : applicable) {
    const GroundAction& action = actions[static_cast<std::size_t>(a)];
    bool preferred = std::any_of(action.add.begin(), action.add.end(), takes_next);
    for (std::size_t c = 0; !preferred && c < action.cond.size(); ++c) {
      const ConditionalEffect& e = action.cond[c];
      if (state.testAll(e.pre) && state.testNone(e.neg_pre))
        preferred = std::any_of(e.add.begin(), e.add.end(), takes_next);
    }
    if (preferred) out.push_back(a);
  }
}

}  // namespace asymov::symbolic
