// Hand-made plans for the plan library's tests.
#include "plan_fixture.h"

#include <numbers>

namespace asymov::plan::testing {

using geometry::Offset3;
using geometry::Pose2;
using geometry::Shape;

namespace {

Shape box(double lx, double ly, double lz, Offset3 offset, std::string part = {}) {
  Shape s;
  s.kind = Shape::Kind::kBox;
  s.size_x = lx, s.size_y = ly, s.size_z = lz;
  s.offset = offset;
  s.part = std::move(part);
  return s;
}

// Fork-lift F1 of the benchmarks: body 1.2 x 0.8 x 2.2, forks 1.0 x 0.6 x 0.1 at the front.
BodyInfo forkLift(const std::string& name, Pose2 initial) {
  BodyInfo b{name,
             "robot",
             {box(1.2, 0.8, 2.2, {0, 0, 1.1, 0}, "body"), box(1.0, 0.6, 0.1, {1.1, 0, 0.05, 0}, "forks")},
             initial,
             initial};
  b.max_speed = 1.0;  // the scene format's defaults
  b.max_yaw_rate = 1.0;
  b.steering = "holonomic";
  return b;
}

ObstacleInfo wall(const std::string& name, double cx, double cy, double lx, double ly) {
  return {name, {box(lx, ly, 2.5, {cx, cy, 1.25, 0})}, ""};
}

PlanAction gotoAction(int index, std::string pddl, std::string robot, std::vector<std::string> carried,
                      std::vector<Waypoint> wps) {
  PlanAction a;
  a.index = index;
  a.pddl = std::move(pddl);
  a.kind = "goto";
  a.start = wps.front().t;
  a.end = wps.back().t;
  std::string body = robot;
  for (const auto& c : carried) body += "-" + c;
  a.motions.push_back({body, robot, std::move(carried), std::move(wps)});
  return a;
}

PlanAction graspAction(int index, std::string pddl, std::string kind, double t0, double t1) {
  PlanAction a;
  a.index = index;
  a.pddl = std::move(pddl);
  a.kind = std::move(kind);
  a.start = t0, a.end = t1;
  a.robot = "r1";
  a.object = "fb";
  return a;
}

}  // namespace

std::string dataPath(const std::string& name) { return std::string(ASYMOV_PLAN_TEST_DATA) + "/" + name; }

PlanFile makeRoomPlan(bool with_door) {
  PlanFile p;
  p.scene_file = "";
  p.domain_file = dataPath("room-domain.pddl");
  p.problem_file = dataPath("room-problem.pddl");
  p.xmin = 0, p.xmax = 10, p.ymin = 0, p.ymax = 6;
  p.obstacles = {wall("wall_west", 0, 3, 0.2, 6.2), wall("wall_east", 10, 3, 0.2, 6.2),
                 wall("wall_south", 5, 0, 10.2, 0.2), wall("wall_north", 5, 6, 10.2, 0.2),
                 wall("wall_mid", 5, 1, 0.2, 2)};
  if (with_door) p.obstacles.push_back({"door", {box(0.1, 2.0, 2.0, {4.0, 3.0, 1.0, 0})}, "(door-open d1)"});
  p.bodies.push_back(forkLift("r1", {2, 3, 0}));
  p.bodies.push_back(forkLift("r2", {8.5, 4.8, std::numbers::pi}));
  p.bodies.push_back({"fb", "object", {box(1.0, 0.8, 0.3, {0, 0, 0.15, 0})}, {6.15, 3, 0}, {6.15, 3, 0}});
  p.bodies.push_back({"crate", "object", {box(0.6, 0.6, 1.0, {0, 0, 0.5, 0})}, {8, 1.5, 0}, {8, 1.5, 0}});
  p.grasps.push_back({"r1", "fb", {1.15, 0, 0}, true, {"forks"}});
  p.grasps.push_back({"r2", "fb", {1.15, 0, 0}, true, {"forks"}});
  double t = 0;
  int i = 0;
  if (with_door) {
    PlanAction open;
    open.index = i++;
    open.pddl = "(open-door r1 d1 p_init)";
    open.kind = "symbolic";
    open.start = 0, open.end = 1;
    p.actions.push_back(open);
    t = 1;
  }
  p.actions.push_back(gotoAction(i++, "(goto r1 p_init p_take)", "r1", {}, {{t, 2, 3, 0}, {t + 6, 5, 3, 0}}));
  t += 6;
  p.actions.push_back(graspAction(i++, "(grasp r1 fb p_take b_init)", "grasp", t, t + 1));
  t += 1;
  p.actions.push_back(gotoAction(i++, "(goto r1 p_take p_drop)", "r1", {"fb"},
                                 {{t, 5, 3, 0}, {t + 4, 3, 3, 0}, {t + 7, 3, 4.5, 0}}));
  t += 7;
  p.actions.push_back(graspAction(i++, "(ungrasp r1 fb p_drop b_goal)", "ungrasp", t, t + 1));
  t += 1;
  p.actions.push_back(
      gotoAction(i++, "(goto r1 p_drop p_back)", "r1", {}, {{t, 3, 4.5, 0}, {t + 3, 1.5, 4.5, 0}}));
  p.bodies[0].final_pose = {1.5, 4.5, 0};
  p.bodies[2].final_pose = {4.15, 4.5, 0};
  p.goals.push_back({"fb", 3.5, 5.0, 3.8, 5.2});
  for (const auto& a : p.actions) p.ipc_plan += a.pddl + "\n";
  p.statistics = {{"planner", "hand-made"}, {"actions", p.actions.size()}};
  return p;
}

PlanFile makeCrossingPlan(bool concurrent) {
  PlanFile p;
  p.xmin = 0, p.xmax = 10, p.ymin = 0, p.ymax = 8;
  p.bodies.push_back(forkLift("r1", {2, 3.5, 0}));
  p.bodies.push_back(forkLift("r2", {5, 6, -std::numbers::pi / 2}));
  p.bodies[0].final_pose = {8, 3.5, 0};
  p.bodies[1].final_pose = {5, 2, -std::numbers::pi / 2};
  const double h = -std::numbers::pi / 2;
  p.actions.push_back(gotoAction(0, "(goto r1 a b)", "r1", {}, {{0, 2, 3.5, 0}, {6, 8, 3.5, 0}}));
  const double t0 = concurrent ? 0 : 6;
  p.actions.push_back(gotoAction(1, "(goto r2 c d)", "r2", {}, {{t0, 5, 6, h}, {t0 + 4, 5, 2, h}}));
  return p;
}

PlanFile makeCornerPassPlan(bool concurrent) {
  PlanFile p;
  p.xmin = 0, p.xmax = 10, p.ymin = 0, p.ymax = 8;
  // r1 drives diagonally in 50 steps of 1.4 cm in x and y (times 0.02 s apart); at step 25 its body's
  // top-left corner is at (1.75, 4.25). The crate's bottom-right corner is at (1.7584, 4.2556): clear
  // of the body at steps 25 and 26, inside it half-way between them (by 1.4 mm in x and y).
  constexpr double kStep = 0.014, kDt = 0.02;
  constexpr int kSteps = 50;
  std::vector<Waypoint> w1;
  for (int k = 0; k <= kSteps; ++k) w1.push_back({k * kDt, 2 + k * kStep, 3.5 + k * kStep, 0});
  p.bodies.push_back(forkLift("r1", {2, 3.5, 0}));
  p.bodies[0].final_pose = {2 + kSteps * kStep, 3.5 + kSteps * kStep, 0};
  const double h = -std::numbers::pi / 2;
  p.bodies.push_back(forkLift("r2", {5, 6, h}));
  p.bodies[1].final_pose = {5, 5.5, h};
  p.bodies.push_back(
      {"crate", "object", {box(0.6, 0.6, 1.0, {0, 0, 0.5, 0})}, {1.4584, 4.5556, 0}, {1.4584, 4.5556, 0}});
  p.actions.push_back(gotoAction(0, "(goto r1 a b)", "r1", {}, std::move(w1)));
  // r2 drives 0.5 m far from both, its samples between r1's (concurrent) or after r1 (sequential).
  const double t0 = concurrent ? kDt / 2 : kSteps * kDt;
  std::vector<Waypoint> w2;
  for (int k = 0; k <= 25; ++k) w2.push_back({t0 + k * kDt, 5, 6 - k * 0.02, h});
  p.actions.push_back(gotoAction(1, "(goto r2 c d)", "r2", {}, std::move(w2)));
  return p;
}

int findAction(const PlanFile& plan, const std::string& pddl) {
  for (const auto& a : plan.actions)
    if (a.pddl == pddl) return a.index;
  return -1;
}

}  // namespace asymov::plan::testing
