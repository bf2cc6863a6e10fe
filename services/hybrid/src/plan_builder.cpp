// Plan extraction: shortcut + time parameterisation of each motion, PlanFile assembly.
#include "asymov/hybrid/plan_builder.h"

#include "asymov/plan/plan_builder.h"
#include "asymov/roadmap/path_processing.h"

namespace asymov::hybrid {

namespace {

// A symbolic action's places: the parameters that are a robot's specific positions in a scene region
// (is-specific-pos P REGION), and that robot.
void setPlaces(plan::PlanAction& a, const symbolic::GroundAction& ground, const DomainBinding& binding,
               const geometry::Scene& scene) {
  for (const auto& arg : ground.args) {
    const PositionMeaning* pm = binding.position(arg);
    if (pm == nullptr || pm->kind != PositionKind::kInRegion) continue;
    const geometry::Region* r = scene.region(pm->region);
    const SymbolicBody* sb = binding.body(pm->body);
    if (r == nullptr || sb == nullptr || sb->kind != SymbolicBody::Kind::kRobot) continue;
    a.robot = sb->robot;
    a.places.push_back({arg, r->name, r->xmin, r->xmax, r->ymin, r->ymax});
  }
}

}  // namespace

plan::PlanFile buildPlan(WorldModel& model, const SearchOutcome& outcome, const PlanInputs& inputs) {
  const auto& scene = model.scene();
  const auto& binding = model.binding();
  const auto& task = model.task();
  const auto meanings = classifyActions(task, binding);
  plan::PlanFile p = plan::planSkeleton(scene, inputs.domain_file, inputs.problem_file);
  p.scene_file = inputs.scene_file;

  double t = 0;
  std::uint64_t seed = inputs.seed;
  for (std::size_t i = 0; i < outcome.steps.size(); ++i) {
    const auto& step = outcome.steps[i];
    const ActionMeaning& m = meanings[static_cast<std::size_t>(step.action)];
    plan::PlanAction a;
    a.index = static_cast<int>(i);
    a.pddl = task.actions()[static_cast<std::size_t>(step.action)].toString();
    a.start = t;
    switch (m.kind) {
      case ActionMeaning::Kind::kMotion: {
        a.kind = "goto";
        const SymbolicBody* sb = binding.body(m.body);
        const geometry::RobotModel* robot = scene.robot(sb->robot);
        const auto& record = *step.after.motion;
        auto& map = model.roadmapOf(m.body, Deadline::never());
        roadmap::Path path = roadmap::shortcut(map, record.path, record.others, inputs.shortcut_iterations,
                                               seed++, record.allow_overlap);
        auto timed = roadmap::timeParameterize(path, robot->max_speed, robot->max_yaw_rate, t);
        plan::BodyMotion motion;
        motion.body = m.body;
        motion.robot = sb->robot;
        if (sb->kind == SymbolicBody::Kind::kComposed) motion.carried.push_back(sb->object);
        for (const auto& tp : timed) {
          // A zero-length step (a Reeds–Shepp cusp kept twice) takes no time: keep one waypoint.
          if (!motion.waypoints.empty() && tp.t <= motion.waypoints.back().t + 1e-9) continue;
          motion.waypoints.push_back({tp.t, tp.pose.x, tp.pose.y, tp.pose.yaw});
        }
        if (motion.waypoints.size() == 1) {  // staying put still takes a moment
          auto w = motion.waypoints.front();
          w.t += 0.1;
          motion.waypoints.push_back(w);
        }
        t = motion.waypoints.back().t;
        a.motions.push_back(std::move(motion));
        break;
      }
      case ActionMeaning::Kind::kCompose:
        a.kind = "grasp";
        a.robot = m.robot;
        a.object = m.object;
        t += 1.0;
        break;
      case ActionMeaning::Kind::kDecompose:
        a.kind = "ungrasp";
        a.robot = m.robot;
        a.object = m.object;
        t += 1.0;
        break;
      default:
        a.kind = "symbolic";
        setPlaces(a, task.actions()[static_cast<std::size_t>(step.action)], binding, scene);
        t += 1.0;
        break;
    }
    a.end = t;
    p.ipc_plan += a.pddl + "\n";
    p.actions.push_back(std::move(a));
  }

  // Final configurations from the last geometric state.
  const GeometricState& last = outcome.steps.empty() ? outcome.initial : outcome.steps.back().after;
  for (const auto& [name, pose] : last.poses) {
    const SymbolicBody* sb = binding.body(name);
    if (sb == nullptr) continue;
    auto set = [&](const std::string& body, const geometry::Pose2& q) {
      for (auto& b : p.bodies) {
        if (b.name == body) b.final_pose = q;
      }
    };
    if (sb->kind == SymbolicBody::Kind::kComposed) {
      set(sb->robot, pose);
      set(sb->object, last.heldObjectPose(name, pose, sb->grasp->object_in_robot));
    } else {
      set(name, pose);
    }
  }
  // Goals with a geometric meaning: objects in goal regions, bodies back at their initial pose.
  for (auto f : task.goalFacts()) {
    const auto& fact = task.facts()[static_cast<std::size_t>(f)];
    if (fact.predicate != binding.onPredicate() || fact.args.size() != 2) continue;
    const PositionMeaning* pm = binding.position(fact.args[1]);
    const SymbolicBody* sb = binding.body(fact.args[0]);
    if (pm == nullptr || sb == nullptr) continue;
    if (!pm->region.empty() && sb->kind == SymbolicBody::Kind::kObject) {
      const geometry::Region* r = scene.region(pm->region);
      p.goals.push_back({sb->name, r->xmin, r->xmax, r->ymin, r->ymax});
    } else if (pm->kind == PositionKind::kInitial) {
      if (auto q = model.initialPose(sb->name)) p.goal_poses.push_back({sb->name, *q, 1e-3, 1e-3});
    }
  }
  p.statistics = {{"expansions", outcome.stats.expansions},
                  {"generated", outcome.stats.generated},
                  {"evaluations", outcome.stats.evaluations},
                  {"validations", outcome.stats.validations},
                  {"geometric_failures", outcome.stats.geometric_failures},
                  {"back_propagations", outcome.stats.back_propagations},
                  {"backprop_successes", outcome.stats.backprop_successes},
                  {"learning_actions", outcome.stats.learning_actions},
                  {"nogoods", outcome.stats.nogoods},
                  {"dangling_goals", outcome.stats.dangling_goals},
                  {"repaired_approaches", outcome.stats.repaired_approaches},
                  {"regrasped_approaches", outcome.stats.regrasped_approaches},
                  {"corridor_searches", outcome.stats.corridor_searches},
                  {"deferred_successors", outcome.stats.deferred},
                  {"relay_backprops", outcome.stats.relay_backprops},
                  {"pruned_forks_under", outcome.stats.pruned_forks_under},
                  {"roadmap_nodes", outcome.stats.roadmap_nodes},
                  {"roadmaps", outcome.stats.roadmaps},
                  {"planning_seconds", outcome.stats.seconds},
                  {"actions", outcome.steps.size()},
                  {"duration", t},
                  {"seed", inputs.seed}};
  return p;
}

}  // namespace asymov::hybrid
