// Partial order (shared bodies, causal links, swept-volume interference) and ASAP schedule.
#include "asymov/hybrid/team_schedule.h"

#include <algorithm>
#include <set>

namespace asymov::hybrid {

namespace {

// What an action occupies while it runs: bodies at poses (the swept volume, sampled).
struct Occupancy {
  std::set<std::string> bodies;              // symbolic bodies involved (robots, objects, compositions)
  std::vector<geometry::PlacedBody> volume;  // sampled poses of what moves or appears/disappears
};

std::vector<Occupancy> occupancies(const WorldModel& model, const plan::PlanFile& plan) {
  const auto& binding = model.binding();
  const auto& world = model.world();
  std::map<std::string, geometry::Pose2> robot_pose;  // last pose of each robot
  for (const auto& b : plan.bodies) robot_pose[b.name] = b.initial;
  std::vector<Occupancy> out(plan.actions.size());
  for (std::size_t i = 0; i < plan.actions.size(); ++i) {
    const auto& a = plan.actions[i];
    Occupancy& occ = out[i];
    auto addBody = [&](const std::string& name) {
      const SymbolicBody* b = binding.body(name);
      if (b == nullptr) return;
      occ.bodies.insert(b->robot);
      occ.bodies.insert(b->object);
    };
    if (a.kind == "goto" && !a.motions.empty()) {
      const auto& m = a.motions.front();
      addBody(m.body);
      const SymbolicBody* b = binding.body(m.body);
      const std::size_t n = m.waypoints.size();
      const std::size_t stride = std::max<std::size_t>(1, n / 60);
      for (std::size_t k = 0; k < n; k += stride) {
        const auto& w = m.waypoints[k];
        occ.volume.push_back({b->body, {w.x, w.y, w.yaw}});
      }
      const auto& w = m.waypoints.back();
      occ.volume.push_back({b->body, {w.x, w.y, w.yaw}});
      robot_pose[m.robot] = {w.x, w.y, w.yaw};
    } else if (a.kind == "grasp" || a.kind == "ungrasp") {
      addBody(a.robot);
      addBody(a.object);
      const geometry::BodyId composed = world.composedBody(a.robot, a.object);
      if (composed != geometry::kNoBody) occ.volume.push_back({composed, robot_pose[a.robot]});
    } else {
      // A purely symbolic action: the robots named in it, and obstacles whose condition it changes.
      for (const auto& [name, body] : binding.bodies()) {
        if (a.pddl.find(" " + name + " ") != std::string::npos ||
            a.pddl.find(" " + name + ")") != std::string::npos) {
          occ.bodies.insert(name);
          if (auto it = robot_pose.find(name); it != robot_pose.end())
            occ.volume.push_back({body.body, it->second});
        }
      }
      for (const auto& o : model.scene().obstacles) {
        if (!o.absent_when.empty()) occ.volume.push_back({world.obstacleBody(o.name), geometry::Pose2{}});
      }
    }
  }
  return out;
}

bool interfere(const geometry::CollisionWorld& world, const Occupancy& a, const Occupancy& b) {
  for (const auto& x : a.volume) {
    for (const auto& y : b.volume) {
      if (x.body == y.body) return true;
      if (world.collide(x.body, x.pose, y.body, y.pose, true)) return true;
    }
  }
  return false;
}

// Facts of a ground action given its PDDL text (by name and arguments).
const symbolic::GroundAction* groundAction(const symbolic::GroundTask& task, const std::string& pddl) {
  std::string text = pddl.substr(1, pddl.size() - 2);
  std::vector<std::string> words;
  std::size_t pos = 0;
  while (pos < text.size()) {
    auto next = text.find(' ', pos);
    if (next == std::string::npos) next = text.size();
    if (next > pos) words.push_back(text.substr(pos, next - pos));
    pos = next + 1;
  }
  if (words.empty()) return nullptr;
  std::vector<std::string> args(words.begin() + 1, words.end());
  auto id = task.findAction(words[0], args);
  return id ? &task.actions()[static_cast<std::size_t>(*id)] : nullptr;
}

bool intersects(const std::vector<symbolic::FactId>& a, const std::vector<symbolic::FactId>& b) {
  for (auto x : a) {
    if (std::find(b.begin(), b.end(), x) != b.end()) return true;
  }
  return false;
}

// Must j (later) wait for i? Causal link (i adds what j needs), threat (j deletes what i needs) or
// competing effects.
bool causal(const symbolic::GroundAction* i, const symbolic::GroundAction* j) {
  if (i == nullptr || j == nullptr) return true;
  return intersects(i->add, j->pre) || intersects(i->del, j->neg_pre) || intersects(j->del, i->pre) ||
         intersects(j->add, i->neg_pre) || intersects(i->add, j->del) || intersects(i->del, j->add) ||
         !i->cond.empty() || !j->cond.empty();
}

}  // namespace

TeamSchedule scheduleTeam(const WorldModel& model, const plan::PlanFile& plan) {
  TeamSchedule s;
  const std::size_t n = plan.actions.size();
  s.predecessors.resize(n);
  s.sequential_duration = plan.makespan();
  const auto occ = occupancies(model, plan);
  std::vector<const symbolic::GroundAction*> ground(n);
  for (std::size_t i = 0; i < n; ++i) ground[i] = groundAction(model.task(), plan.actions[i].pddl);
  std::vector<double> start(n), end(n);
  for (std::size_t j = 0; j < n; ++j) {
    double t = 0;
    for (std::size_t i = 0; i < j; ++i) {
      bool shared = false;
      for (const auto& b : occ[j].bodies) shared |= occ[i].bodies.count(b) != 0;
      if (shared || causal(ground[i], ground[j]) || interfere(model.world(), occ[i], occ[j])) {
        s.predecessors[j].push_back(static_cast<int>(i));
        t = std::max(t, end[i]);
      }
    }
    start[j] = t;
    end[j] = t + (plan.actions[j].end - plan.actions[j].start);
    s.makespan = std::max(s.makespan, end[j]);
  }
  return s;
}

void applySchedule(const TeamSchedule& schedule, plan::PlanFile& plan) {
  std::vector<double> end(plan.actions.size());
  for (std::size_t j = 0; j < plan.actions.size(); ++j) {
    double t = 0;
    for (int i : schedule.predecessors[j]) t = std::max(t, end[static_cast<std::size_t>(i)]);
    // Times relative to the action's start, added to its new start: an action starts exactly when
    // its predecessor ends (a carry that started 1e-15 s before its grasp ended had the validator
    // see the forks in the box it had not lifted yet).
    auto& a = plan.actions[j];
    const double old_start = a.start;
    a.start = t;
    a.end = t + (a.end - old_start);
    for (auto& m : a.motions) {
      for (auto& w : m.waypoints) w.t = t + (w.t - old_start);
    }
    end[j] = a.end;
  }
}

}  // namespace asymov::hybrid
