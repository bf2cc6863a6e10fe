// Partial order (shared bodies, causal links, swept-volume interference) and ASAP schedule.
#include "asymov/hybrid/team_schedule.h"

#include <algorithm>
#include <set>

#include "timed_track.h"

namespace asymov::hybrid {

namespace {

// Where one body of an action is over time, and the symbolic bodies whose chain of actions bounds
// the track's window (from the end of the previous action of one of them to the start of the next).
struct TrackPart {
  TimedTrack track;
  std::set<std::string> chain;
};

// What an action occupies while it runs: bodies at poses (the swept volume, sampled).
struct Occupancy {
  std::set<std::string> bodies;              // symbolic bodies involved (robots, objects, compositions)
  std::vector<geometry::PlacedBody> volume;  // sampled poses of what moves or appears/disappears
  // For overlapping in time (goto, grasp and ungrasp only; empty for symbolic actions): a goto's
  // moving body; a grasp's or ungrasp's robot and object, each resting where it is.
  std::vector<TrackPart> parts;
};

TrackPart restingPart(geometry::BodyId body, const geometry::Pose2& pose, double duration,
                      const std::string& chain) {
  TrackPart part;
  part.track.body = body;
  part.track.times = {0.0, duration};
  part.track.poses = {pose, pose};
  part.chain = {chain};
  return part;
}

std::vector<Occupancy> occupancies(const WorldModel& model, const plan::PlanFile& plan) {
  const auto& binding = model.binding();
  const auto& world = model.world();
  std::map<std::string, geometry::Pose2> pose_of;        // last pose of each robot and object
  std::map<std::string, geometry::Pose2> held_in_robot;  // a held object's pose in its robot's frame
  for (const auto& b : plan.bodies) pose_of[b.name] = b.initial;
  std::vector<Occupancy> out(plan.actions.size());
  for (std::size_t i = 0; i < plan.actions.size(); ++i) {
    const auto& a = plan.actions[i];
    Occupancy& occ = out[i];
    auto addBody = [&](const std::string& name) {
      const SymbolicBody* b = binding.body(name);
      if (b == nullptr) return;
      occ.bodies.insert(b->robot);
      occ.bodies.insert(b->object);
      occ.bodies.erase("");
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
      pose_of[m.robot] = {w.x, w.y, w.yaw};
      TrackPart part;
      part.track.body = b->body;
      for (const auto& p : m.waypoints) {
        part.track.times.push_back(p.t - a.start);
        part.track.poses.push_back({p.x, p.y, p.yaw});
      }
      part.chain = occ.bodies;
      occ.parts.push_back(std::move(part));
    } else if (a.kind == "grasp" || a.kind == "ungrasp") {
      addBody(a.robot);
      addBody(a.object);
      const geometry::Pose2 robot = pose_of[a.robot];
      if (a.kind == "grasp") {
        held_in_robot[a.object] = robot.inverse().compose(pose_of[a.object]);
      } else if (auto it = held_in_robot.find(a.object); it != held_in_robot.end()) {
        pose_of[a.object] = robot.compose(it->second);
      }
      const geometry::BodyId composed = world.composedBody(a.robot, a.object);
      const geometry::BodyId robot_body = world.robotBody(a.robot);
      const geometry::BodyId object_body = world.objectBody(a.object);
      if (composed != geometry::kNoBody) occ.volume.push_back({composed, robot});
      if (robot_body != geometry::kNoBody && object_body != geometry::kNoBody &&
          (a.kind == "grasp" || held_in_robot.count(a.object) != 0)) {
        const double duration = a.end - a.start;
        occ.parts.push_back(restingPart(robot_body, robot, duration, a.robot));
        occ.parts.push_back(restingPart(object_body, pose_of[a.object], duration, a.object));
      }
    } else {
      // A purely symbolic action: the robots named in it, and obstacles whose condition it changes.
      for (const auto& [name, body] : binding.bodies()) {
        if (a.pddl.find(" " + name + " ") != std::string::npos ||
            a.pddl.find(" " + name + ")") != std::string::npos) {
          occ.bodies.insert(name);
          if (auto it = pose_of.find(name); it != pose_of.end())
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

// Must j (later) wait for i? Causal link (i adds what j needs), threat (j deletes what i needs),
// competing effects, or a numeric variable one changes and the other uses.
bool causal(const symbolic::GroundTask& task, const symbolic::GroundAction* i,
            const symbolic::GroundAction* j) {
  if (i == nullptr || j == nullptr) return true;
  return intersects(i->add, j->pre) || intersects(i->del, j->neg_pre) || intersects(j->del, i->pre) ||
         intersects(j->add, i->neg_pre) || intersects(i->add, j->del) || intersects(i->del, j->add) ||
         !i->cond.empty() || !j->cond.empty() || task.numericConflict(*i, *j) >= 0;
}

bool sharesChain(const TrackPart& part, const Occupancy& other) {
  for (const auto& x : part.chain) {
    if (other.bodies.count(x) != 0) return true;
  }
  return false;
}

// Where a part of action i stands for its body: from the end of the previous action of the part's
// chain to the start of the next one among the first `limit` actions (those scheduled so far).
TrackWindow windowOf(const std::vector<Occupancy>& occ, const std::vector<double>& start,
                     const std::vector<double>& end, std::size_t i, const TrackPart& part,
                     std::size_t limit) {
  TrackWindow w;
  for (std::size_t k = 0; k < limit; ++k) {
    if (k == i || !sharesChain(part, occ[k])) continue;
    if (k < i) w.from = std::max(w.from, end[k]);
    if (k > i) w.until = std::min(w.until, start[k]);
  }
  return w;
}

// The earliest start >= `earliest` below `latest` at which every part of action j is free of every
// part of the `overlapped` actions (already scheduled), or `latest` (after all of them: the
// conservative order).
double earliestOverlap(const geometry::CollisionWorld& world, const std::vector<Occupancy>& occ,
                       const std::vector<double>& start, const std::vector<double>& end, std::size_t j,
                       const std::vector<std::size_t>& overlapped, double earliest, double latest,
                       const Deadline& deadline) {
  std::vector<double> candidates{earliest};
  for (std::size_t i : overlapped) {
    for (double c : {start[i], end[i]}) {
      if (c > earliest && c < latest) candidates.push_back(c);
    }
  }
  constexpr int kGridSteps = 48;
  const double step = std::max(0.25, (latest - earliest) / kGridSteps);
  for (double c = earliest + step; c < latest; c += step) candidates.push_back(c);
  std::sort(candidates.begin(), candidates.end());
  struct Placed {
    const TrackPart* part;
    double start;
    TrackWindow window;
  };
  std::vector<Placed> others;
  for (std::size_t i : overlapped) {
    for (const auto& part : occ[i].parts)
      others.push_back({&part, start[i], windowOf(occ, start, end, i, part, j)});
  }
  std::vector<TrackWindow> own;
  for (const auto& part : occ[j].parts) own.push_back(windowOf(occ, start, end, j, part, j));
  for (double c : candidates) {
    if (deadline.expired()) return latest;
    bool free = true;
    for (std::size_t k = 0; k < occ[j].parts.size() && free; ++k) {
      for (const auto& o : others) {
        free = tracksFree(world, o.part->track, o.start, o.window, occ[j].parts[k].track, c, own[k]);
        if (!free) break;
      }
    }
    if (free) return c;
  }
  return latest;
}

}  // namespace

TeamSchedule scheduleTeam(const WorldModel& model, const plan::PlanFile& plan,
                          const ScheduleOptions& options) {
  TeamSchedule s;
  const std::size_t n = plan.actions.size();
  s.predecessors.resize(n);
  s.start.resize(n);
  s.sequential_duration = plan.makespan();
  const auto occ = occupancies(model, plan);
  std::vector<const symbolic::GroundAction*> ground(n);
  for (std::size_t i = 0; i < n; ++i) ground[i] = groundAction(model.task(), plan.actions[i].pddl);
  std::vector<double> start(n), end(n);
  for (std::size_t j = 0; j < n; ++j) {
    double t = 0;
    std::vector<std::size_t> overlapped;  // interfere only geometrically: may overlap in time
    double latest = 0;
    for (std::size_t i = 0; i < j; ++i) {
      bool shared = false;
      for (const auto& b : occ[j].bodies) shared |= occ[i].bodies.count(b) != 0;
      if (shared || causal(model.task(), ground[i], ground[j])) {
        s.predecessors[j].push_back(static_cast<int>(i));
        t = std::max(t, end[i]);
      } else if (interfere(model.world(), occ[i], occ[j])) {
        if (options.overlap && !occ[i].parts.empty() && !occ[j].parts.empty()) {
          overlapped.push_back(i);
          latest = std::max(latest, end[i]);
        } else {
          s.predecessors[j].push_back(static_cast<int>(i));
          t = std::max(t, end[i]);
        }
      }
    }
    if (!overlapped.empty() && latest > t) {
      t = earliestOverlap(model.world(), occ, start, end, j, overlapped, t, latest, options.deadline);
      if (t < latest) ++s.overlaps;
    }
    for (std::size_t i : overlapped) {
      if (end[i] <= t) s.predecessors[j].push_back(static_cast<int>(i));
    }
    std::sort(s.predecessors[j].begin(), s.predecessors[j].end());
    start[j] = t;
    end[j] = t + (plan.actions[j].end - plan.actions[j].start);
    s.start[j] = t;
    s.makespan = std::max(s.makespan, end[j]);
  }
  return s;
}

void applySchedule(const TeamSchedule& schedule, plan::PlanFile& plan) {
  for (std::size_t j = 0; j < plan.actions.size(); ++j) {
    const double t = schedule.start[j];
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
  }
}

}  // namespace asymov::hybrid
