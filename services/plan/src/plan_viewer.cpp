// renderPlanHtml: the plan as a view model (JSON: bodies' outlines and pose keyframes, obstacles,
// goals, actions, schedule) embedded in the viewer page (viewer_page.cpp).
#include "asymov/plan/plan_viewer.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>

#include "asymov/plan/plan_colours.h"
#include "asymov/plan/trajectory.h"
#include "plan_drawing.h"
#include "world_timeline.h"

namespace asymov::plan {

namespace internal {
extern const char* const kViewerPage;  // viewer_page.cpp
}

namespace {

using geometry::Pose2;
using geometry::Shape;
using nlohmann::json;

double round6(double v) { return std::round(v * 1e6) / 1e6; }

// A shape's outline for the page: {"poly": [[x,y],...]} in the body (or world) frame, {"circle":
// [x, y, r]}, or {"cells": [[xmin,ymin,xmax,ymax],...]} for OctoMaps.
json outline(const Shape& shape, const Pose2& frame) {
  if (shape.kind == Shape::Kind::kOcTree) {
    json cells = json::array();
    for (const auto& c : internal::octreeFootprint(shape)) {
      const Pose2 a = frame.compose({c.xmin, c.ymin, 0}), b = frame.compose({c.xmax, c.ymax, 0});
      cells.push_back({round6(std::min(a.x, b.x)), round6(std::min(a.y, b.y)), round6(std::max(a.x, b.x)),
                       round6(std::max(a.y, b.y))});
    }
    return {{"cells", cells}};
  }
  const auto f = internal::footprintShape(shape);
  if (f.corners.empty()) {
    const Pose2 c = frame.compose({shape.offset.x, shape.offset.y, 0.0});
    return {{"circle", {round6(c.x), round6(c.y), round6(f.radius)}}};
  }
  json poly = json::array();
  for (auto [x, y] : internal::footprintPolygon(f, frame)) poly.push_back({round6(x), round6(y)});
  return {{"poly", poly}};
}

json poseJson(double t, const Pose2& p) { return {round6(t), round6(p.x), round6(p.y), round6(p.yaw)}; }

// Keyframes of body b: its pose at every time it may change (its own waypoints, or its carrier's
// while carried) and at the ends of every span; the page interpolates linearly in between.
json keyframes(const internal::WorldTimeline& timeline, const PlanFile& plan, int b) {
  std::set<double> times{0.0, plan.makespan()};
  if (timeline.isRobot(b)) {
    for (const auto& m : timeline.motions(b))
      for (const auto& w : m.motion->waypoints) times.insert(w.t);
  } else {
    for (const auto& a : plan.actions) {
      times.insert(a.start);
      times.insert(a.end);
      for (const auto& m : a.motions) {
        if (std::find(m.carried.begin(), m.carried.end(), timeline.body(b).name) == m.carried.end()) continue;
        for (const auto& w : m.waypoints) times.insert(w.t);
      }
    }
  }
  auto samePose = [](const json& p, const json& q) { return p[1] == q[1] && p[2] == q[2] && p[3] == q[3]; };
  json out = json::array();
  for (double t : times) {
    json k = poseJson(t, timeline.poseAt(b, t));
    // Inside a rest (the last two keyframes and this one at one pose) only the rest's ends matter.
    if (out.size() >= 2 && samePose(k, out.back()) && samePose(k, out[out.size() - 2])) {
      out.back() = std::move(k);
    } else {
      out.push_back(std::move(k));
    }
  }
  return out;
}

std::string actionRobot(const PlanAction& a) {
  if (!a.robot.empty()) return a.robot;
  if (!a.motions.empty()) return a.motions.front().robot;
  return {};
}

json viewModel(const PlanFile& plan) {
  internal::WorldTimeline timeline(plan);
  internal::replayPlan(plan, timeline);
  json bodies = json::array();
  std::size_t robots = 0;
  for (std::size_t i = 0; i < plan.bodies.size(); ++i) {
    const auto& b = plan.bodies[i];
    json outlines = json::array();
    for (const auto& s : b.shapes) outlines.push_back(outline(s, Pose2{}));
    const bool robot = b.kind == "robot";
    double length = 0.0;
    if (robot)
      for (const auto& m : timeline.motions(static_cast<int>(i))) length += pathLength(m.motion->waypoints);
    bodies.push_back({{"name", b.name},
                      {"kind", b.kind},
                      {"colour", robot ? robotColour(robots++).hex() : kObjectColour.hex()},
                      {"outlines", outlines},
                      {"path_length", round6(length)},
                      {"keys", keyframes(timeline, plan, static_cast<int>(i))}});
  }
  json obstacles = json::array();
  for (const auto& o : plan.obstacles) {
    json outlines = json::array();
    for (const auto& s : o.shapes) outlines.push_back(outline(s, Pose2{}));
    obstacles.push_back({{"name", o.name}, {"absent_when", o.absent_when}, {"outlines", outlines}});
  }
  json goals = json::array();
  for (const auto& g : plan.goals)
    goals.push_back({{"body", g.body}, {"box", {g.xmin, g.ymin, g.xmax, g.ymax}}});
  for (const auto& g : plan.goal_poses)
    goals.push_back(
        {{"body", g.body}, {"pose", {g.pose.x, g.pose.y, g.pose.yaw}}, {"tolerance", g.position_tolerance}});
  json actions = json::array();
  for (const auto& a : plan.actions) {
    json paths = json::array();
    for (const auto& m : a.motions) {
      json pts = json::array();
      for (const auto& w : m.waypoints) pts.push_back({round6(w.x), round6(w.y)});
      paths.push_back({{"robot", m.robot}, {"points", pts}});
    }
    actions.push_back({{"index", a.index + 1},
                       {"pddl", a.pddl},
                       {"kind", a.kind},
                       {"start", round6(a.start)},
                       {"end", round6(a.end)},
                       {"robot", actionRobot(a)},
                       {"object", a.object},
                       {"paths", paths}});
  }
  double sequential = 0.0;
  for (const auto& a : plan.actions) sequential += a.end - a.start;
  const std::string problem = plan.problem_file.empty()
                                  ? std::string()
                                  : std::filesystem::path(plan.problem_file).filename().string();
  const std::string scene =
      plan.scene_file.empty() ? std::string() : std::filesystem::path(plan.scene_file).filename().string();
  return {{"problem", problem},
          {"scene", scene},
          {"bounds", {plan.xmin, plan.ymin, plan.xmax, plan.ymax}},
          {"makespan", round6(plan.makespan())},
          {"sequential", round6(sequential)},
          {"bodies", bodies},
          {"obstacles", obstacles},
          {"goals", goals},
          {"actions", actions}};
}

}  // namespace

std::map<std::string, Pose2> bodyPosesAt(const PlanFile& plan, double t) {
  internal::WorldTimeline timeline(plan);
  internal::replayPlan(plan, timeline);
  std::map<std::string, Pose2> out;
  for (std::size_t i = 0; i < plan.bodies.size(); ++i)
    out[plan.bodies[i].name] = timeline.poseAt(static_cast<int>(i), t);
  return out;
}

std::string renderPlanHtml(const PlanFile& plan) {
  std::string data = viewModel(plan).dump();
  // Inside <script>: "</" would end the element.
  for (std::size_t at = data.find("</"); at != std::string::npos; at = data.find("</", at + 3))
    data.replace(at, 2, "<\\/");
  std::string page = internal::kViewerPage;
  const std::string marker = "/*PLAN_DATA*/";
  page.replace(page.find(marker), marker.size(), data);
  return page;
}

Status writePlanHtml(const PlanFile& plan, const std::string& path) {
  std::ofstream out(path);
  if (!out) return Status(StatusCode::kInvalidArgument, "cannot open '" + path + "' for writing");
  out << renderPlanHtml(plan);
  out.close();
  if (!out) return Status(StatusCode::kDataLoss, "writing '" + path + "' failed");
  return Status::ok();
}

}  // namespace asymov::plan
