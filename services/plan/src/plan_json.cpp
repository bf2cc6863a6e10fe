// Plan file <-> JSON (schema: docs/plan-format.md). The reader checks every field and reports each
// problem with its JSON pointer, all at once.
#include "asymov/plan/plan_json.h"

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

namespace asymov::plan {

using geometry::Offset3;
using geometry::Pose2;
using geometry::Shape;
using nlohmann::json;

namespace {

const char* shapeKindName(Shape::Kind kind) {
  switch (kind) {
    case Shape::Kind::kBox:
      return "box";
    case Shape::Kind::kCylinder:
      return "cylinder";
    case Shape::Kind::kSphere:
      return "sphere";
    case Shape::Kind::kMesh:
      return "mesh";
    case Shape::Kind::kOcTree:
      return "octomap";
  }
  return "box";
}

json poseJson(const Pose2& p) { return json::array({p.x, p.y, p.yaw}); }

json shapeJson(const Shape& s) {
  json j;
  j["kind"] = shapeKindName(s.kind);
  switch (s.kind) {
    case Shape::Kind::kBox:
      j["size"] = json::array({s.size_x, s.size_y, s.size_z});
      break;
    case Shape::Kind::kCylinder:
      j["radius"] = s.size_x;
      j["height"] = s.size_z;
      break;
    case Shape::Kind::kSphere:
      j["radius"] = s.size_x;
      break;
    case Shape::Kind::kMesh:
    case Shape::Kind::kOcTree:
      j["file"] = s.file;
      break;
  }
  j["offset"] = json::array({s.offset.x, s.offset.y, s.offset.z, s.offset.yaw});
  if (!s.part.empty()) j["part"] = s.part;
  return j;
}

json shapesJson(const std::vector<Shape>& shapes) {
  json a = json::array();
  for (const auto& s : shapes) a.push_back(shapeJson(s));
  return a;
}

// Schema checker: each accessor reports a missing or mistyped field under its JSON pointer.
class Reader {
 public:
  Reader(std::string file, Diagnostics& diagnostics) : file_(std::move(file)), diagnostics_(diagnostics) {}

  void error(const std::string& path, const std::string& message) {
    diagnostics_.error(file_, 0, 0, (path.empty() ? std::string("/") : path) + ": " + message);
    ++errors_;
  }
  int errors() const { return errors_; }

  // `j` must be an object whose keys are all in `allowed`.
  bool object(const json& j, const std::string& path, std::initializer_list<const char*> allowed) {
    if (!j.is_object()) {
      error(path, std::string("expected an object, got ") + j.type_name());
      return false;
    }
    std::set<std::string> names;
    for (const char* a : allowed) names.insert(a);
    for (auto it = j.begin(); it != j.end(); ++it)
      if (!names.count(it.key())) error(path + "/" + it.key(), "unknown key");
    return true;
  }

  const json* field(const json& j, const std::string& path, const char* key, bool required) {
    auto it = j.find(key);
    if (it == j.end()) {
      if (required) error(path + "/" + key, "missing required field");
      return nullptr;
    }
    return &*it;
  }

  std::string string(const json& j, const std::string& path, const char* key, bool required = true) {
    const json* v = field(j, path, key, required);
    if (!v) return {};
    if (!v->is_string()) {
      error(path + "/" + key, std::string("expected a string, got ") + v->type_name());
      return {};
    }
    return v->get<std::string>();
  }

  double number(const json& v, const std::string& path) {
    if (!v.is_number()) {
      error(path, std::string("expected a number, got ") + v.type_name());
      return 0.0;
    }
    const double d = v.get<double>();
    if (!std::isfinite(d)) {
      error(path, "expected a finite number");
    } else if (std::fabs(d) > kMaxPlanMagnitude) {
      error(path, "must be within ±1e9 (the plan format's limit)");
      return 0.0;
    }
    return d;
  }

  double number(const json& j, const std::string& path, const char* key, bool required = true,
                double dflt = 0.0) {
    const json* v = field(j, path, key, required);
    if (!v) return dflt;
    return number(*v, path + "/" + key);
  }

  // A positive number; 0 when absent and not required.
  double positive(const json& j, const std::string& path, const char* key, bool required) {
    if (!j.contains(key) && !required) return 0.0;
    const double d = number(j, path, key, required);
    if (d <= 0.0 && j.contains(key) && j[key].is_number()) error(path + "/" + key, "must be positive");
    return d;
  }

  // Non-negative size.
  double size(const json& j, const std::string& path, const char* key) {
    const double d = number(j, path, key);
    if (d <= 0.0 && j.contains(key) && j[key].is_number()) error(path + "/" + key, "must be positive");
    return d;
  }

  bool boolean(const json& j, const std::string& path, const char* key, bool dflt) {
    const json* v = field(j, path, key, false);
    if (!v) return dflt;
    if (!v->is_boolean()) {
      error(path + "/" + key, std::string("expected true or false, got ") + v->type_name());
      return dflt;
    }
    return v->get<bool>();
  }

  int integer(const json& j, const std::string& path, const char* key, bool required = true) {
    const json* v = field(j, path, key, required);
    if (!v) return 0;
    if (!v->is_number_integer()) {
      error(path + "/" + key, std::string("expected an integer, got ") + v->type_name());
      return 0;
    }
    return v->get<int>();
  }

  // A fixed-length array of numbers.
  std::vector<double> numbers(const json& v, const std::string& path, std::size_t n, const char* what) {
    std::vector<double> out(n, 0.0);
    if (!v.is_array() || v.size() != n) {
      error(path, std::string("expected ") + what);
      return out;
    }
    for (std::size_t i = 0; i < n; ++i) out[i] = number(v[i], path + "/" + std::to_string(i));
    return out;
  }

  Pose2 pose(const json& j, const std::string& path, const char* key) {
    const json* v = field(j, path, key, true);
    if (!v) return {};
    auto n = numbers(*v, path + "/" + key, 3, "an array [x, y, yaw]");
    return {n[0], n[1], n[2]};
  }

  const json* array(const json& j, const std::string& path, const char* key, bool required) {
    const json* v = field(j, path, key, required);
    if (!v) return nullptr;
    if (!v->is_array()) {
      error(path + "/" + key, std::string("expected an array, got ") + v->type_name());
      return nullptr;
    }
    return v;
  }

  std::vector<std::string> strings(const json& j, const std::string& path, const char* key) {
    std::vector<std::string> out;
    const json* a = array(j, path, key, false);
    if (!a) return out;
    for (std::size_t i = 0; i < a->size(); ++i) {
      if (!(*a)[i].is_string())
        error(path + "/" + key + "/" + std::to_string(i), "expected a string");
      else
        out.push_back((*a)[i].get<std::string>());
    }
    return out;
  }

  Shape shape(const json& j, const std::string& path) {
    Shape s;
    if (!object(j, path, {"kind", "size", "radius", "height", "file", "offset", "part"})) return s;
    const std::string kind = string(j, path, "kind");
    if (kind == "box") {
      s.kind = Shape::Kind::kBox;
      if (const json* v = field(j, path, "size", true)) {
        auto n = numbers(*v, path + "/size", 3, "an array [length_x, length_y, height]");
        for (std::size_t i = 0; i < 3; ++i)
          if (v->is_array() && v->size() == 3 && n[i] <= 0.0)
            error(path + "/size/" + std::to_string(i), "must be positive");
        s.size_x = n[0], s.size_y = n[1], s.size_z = n[2];
      }
    } else if (kind == "cylinder") {
      s.kind = Shape::Kind::kCylinder;
      s.size_x = size(j, path, "radius");
      s.size_z = size(j, path, "height");
    } else if (kind == "sphere") {
      s.kind = Shape::Kind::kSphere;
      s.size_x = size(j, path, "radius");
    } else if (kind == "mesh" || kind == "octomap") {
      s.kind = kind == "mesh" ? Shape::Kind::kMesh : Shape::Kind::kOcTree;
      s.file = string(j, path, "file");
      if (s.file.empty() && j.contains("file") && j["file"].is_string())
        error(path + "/file", "must not be empty");
    } else if (j.contains("kind") && j["kind"].is_string()) {
      error(path + "/kind",
            "unknown shape kind '" + kind + "', expected box, cylinder, sphere, mesh or octomap");
    }
    if (const json* v = field(j, path, "offset", false)) {
      auto n = numbers(*v, path + "/offset", 4, "an array [x, y, z, yaw]");
      s.offset = Offset3{n[0], n[1], n[2], n[3]};
    }
    s.part = string(j, path, "part", false);
    return s;
  }

  std::vector<Shape> shapes(const json& j, const std::string& path, bool non_empty) {
    std::vector<Shape> out;
    const json* a = array(j, path, "shapes", true);
    if (!a) return out;
    if (non_empty && a->empty()) error(path + "/shapes", "must contain at least one shape");
    for (std::size_t i = 0; i < a->size(); ++i)
      out.push_back(shape((*a)[i], path + "/shapes/" + std::to_string(i)));
    return out;
  }

 private:
  std::string file_;
  Diagnostics& diagnostics_;
  int errors_ = 0;
};

std::string resolvePath(const std::string& p, const std::filesystem::path& base) {
  if (p.empty() || base.empty()) return p;
  std::filesystem::path path(p);
  if (path.is_absolute()) return p;
  return (base / path).lexically_normal().string();
}

}  // namespace

nlohmann::json planToJson(const PlanFile& plan) {
  json j;
  j["format"] = "asymov-plan";
  j["version"] = plan.version;
  j["scene_file"] = plan.scene_file;
  j["domain_file"] = plan.domain_file;
  j["problem_file"] = plan.problem_file;
  j["workspace"] = {{"xmin", plan.xmin}, {"xmax", plan.xmax}, {"ymin", plan.ymin}, {"ymax", plan.ymax}};
  j["obstacles"] = json::array();
  for (const auto& o : plan.obstacles) {
    json oj{{"name", o.name}, {"shapes", shapesJson(o.shapes)}};
    if (!o.absent_when.empty()) oj["absent_when"] = o.absent_when;
    j["obstacles"].push_back(std::move(oj));
  }
  j["bodies"] = json::array();
  for (const auto& b : plan.bodies) {
    json bj{{"name", b.name},
            {"kind", b.kind},
            {"shapes", shapesJson(b.shapes)},
            {"initial", poseJson(b.initial)},
            {"final", poseJson(b.final_pose)}};
    if (b.max_speed > 0) bj["max_speed"] = b.max_speed;
    if (b.max_yaw_rate > 0) bj["max_yaw_rate"] = b.max_yaw_rate;
    if (!b.steering.empty()) bj["steering"] = b.steering;
    if (b.steering == "reeds_shepp") bj["turning_radius"] = b.turning_radius;
    j["bodies"].push_back(std::move(bj));
  }
  j["grasps"] = json::array();
  for (const auto& g : plan.grasps)
    j["grasps"].push_back({{"robot", g.robot},
                           {"object", g.object},
                           {"object_in_robot", poseJson(g.object_in_robot)},
                           {"both_ends", g.both_ends},
                           {"overlap_parts", g.overlap_parts}});
  j["actions"] = json::array();
  for (const auto& a : plan.actions) {
    json aj{{"index", a.index}, {"pddl", a.pddl}, {"kind", a.kind}, {"start", a.start}, {"end", a.end}};
    if (!a.motions.empty()) {
      aj["motions"] = json::array();
      for (const auto& m : a.motions) {
        json wp = json::array();
        for (const auto& w : m.waypoints) wp.push_back(json::array({w.t, w.x, w.y, w.yaw}));
        aj["motions"].push_back(
            {{"body", m.body}, {"robot", m.robot}, {"carried", m.carried}, {"waypoints", wp}});
      }
    }
    if (!a.robot.empty()) aj["robot"] = a.robot;
    if (!a.object.empty()) aj["object"] = a.object;
    if (!a.places.empty()) {
      aj["places"] = json::array();
      for (const auto& pl : a.places)
        aj["places"].push_back({{"position", pl.position},
                                {"region", pl.region},
                                {"xmin", pl.xmin},
                                {"xmax", pl.xmax},
                                {"ymin", pl.ymin},
                                {"ymax", pl.ymax}});
    }
    j["actions"].push_back(std::move(aj));
  }
  j["goals"] = json::array();
  for (const auto& g : plan.goals)
    j["goals"].push_back(
        {{"body", g.body}, {"xmin", g.xmin}, {"xmax", g.xmax}, {"ymin", g.ymin}, {"ymax", g.ymax}});
  if (!plan.goal_poses.empty()) {
    j["goal_poses"] = json::array();
    for (const auto& g : plan.goal_poses)
      j["goal_poses"].push_back({{"body", g.body},
                                 {"pose", poseJson(g.pose)},
                                 {"position_tolerance", g.position_tolerance},
                                 {"yaw_tolerance", g.yaw_tolerance}});
  }
  j["ipc_plan"] = plan.ipc_plan;
  j["statistics"] = plan.statistics.is_null() ? json::object() : plan.statistics;
  return j;
}

StatusOr<PlanFile> planFromJson(const nlohmann::json& doc, const std::string& file_label,
                                Diagnostics& diagnostics) {
  Reader r(file_label, diagnostics);
  PlanFile plan;
  if (!r.object(doc, "",
                {"format", "version", "scene_file", "domain_file", "problem_file", "workspace", "obstacles",
                 "bodies", "grasps", "actions", "goals", "goal_poses", "ipc_plan", "statistics"}))
    return invalidArgument(file_label + ": plan file is not a JSON object");
  const std::string format = r.string(doc, "", "format");
  if (doc.contains("format") && doc["format"].is_string() && format != "asymov-plan")
    r.error("/format", "expected \"asymov-plan\", got \"" + format + "\"");
  plan.version = r.integer(doc, "", "version");
  if (doc.contains("version") && doc["version"].is_number_integer() &&
      (plan.version < kOldestPlanFormatVersion || plan.version > kPlanFormatVersion))
    r.error("/version", "unsupported version " + std::to_string(plan.version) +
                            " (this reader knows versions " + std::to_string(kOldestPlanFormatVersion) +
                            " to " + std::to_string(kPlanFormatVersion) + ")");
  const bool limits_required = plan.version >= 2;
  plan.scene_file = r.string(doc, "", "scene_file", false);
  plan.domain_file = r.string(doc, "", "domain_file", false);
  plan.problem_file = r.string(doc, "", "problem_file", false);
  if (const json* w = r.field(doc, "", "workspace", true)) {
    if (r.object(*w, "/workspace", {"xmin", "xmax", "ymin", "ymax"})) {
      const int before = r.errors();
      plan.xmin = r.number(*w, "/workspace", "xmin");
      plan.xmax = r.number(*w, "/workspace", "xmax");
      plan.ymin = r.number(*w, "/workspace", "ymin");
      plan.ymax = r.number(*w, "/workspace", "ymax");
      if (r.errors() == before && plan.xmin >= plan.xmax)
        r.error("/workspace", "xmin must be less than xmax");
      if (r.errors() == before && plan.ymin >= plan.ymax)
        r.error("/workspace", "ymin must be less than ymax");
    }
  }
  if (const json* a = r.array(doc, "", "obstacles", true)) {
    for (std::size_t i = 0; i < a->size(); ++i) {
      const std::string p = "/obstacles/" + std::to_string(i);
      const json& o = (*a)[i];
      if (!r.object(o, p, {"name", "shapes", "absent_when"})) continue;
      ObstacleInfo info;
      info.name = r.string(o, p, "name");
      info.shapes = r.shapes(o, p, true);
      info.absent_when = r.string(o, p, "absent_when", false);
      plan.obstacles.push_back(std::move(info));
    }
  }
  std::set<std::string> body_names;
  if (const json* a = r.array(doc, "", "bodies", true)) {
    for (std::size_t i = 0; i < a->size(); ++i) {
      const std::string p = "/bodies/" + std::to_string(i);
      const json& b = (*a)[i];
      if (!r.object(b, p,
                    {"name", "kind", "shapes", "initial", "final", "max_speed", "max_yaw_rate", "steering",
                     "turning_radius"}))
        continue;
      BodyInfo info;
      info.name = r.string(b, p, "name");
      if (!info.name.empty() && !body_names.insert(info.name).second)
        r.error(p + "/name", "duplicate body name '" + info.name + "'");
      info.kind = r.string(b, p, "kind");
      if (b.contains("kind") && b["kind"].is_string() && info.kind != "robot" && info.kind != "object")
        r.error(p + "/kind", "expected \"robot\" or \"object\", got \"" + info.kind + "\"");
      info.shapes = r.shapes(b, p, true);
      info.initial = r.pose(b, p, "initial");
      info.final_pose = r.pose(b, p, "final");
      const bool robot = info.kind == "robot";
      if (!robot) {
        for (const char* key : {"max_speed", "max_yaw_rate", "steering", "turning_radius"})
          if (b.contains(key)) r.error(p + "/" + key, "only robots have motion limits");
      } else {
        info.max_speed = r.positive(b, p, "max_speed", limits_required);
        info.max_yaw_rate = r.positive(b, p, "max_yaw_rate", limits_required);
        info.steering = r.string(b, p, "steering", limits_required);
        if (b.contains("steering") && b["steering"].is_string() && info.steering != "holonomic" &&
            info.steering != "reeds_shepp")
          r.error(p + "/steering",
                  "expected \"holonomic\" or \"reeds_shepp\", got \"" + info.steering + "\"");
        if (info.steering == "reeds_shepp")
          info.turning_radius = r.positive(b, p, "turning_radius", true);
        else if (b.contains("turning_radius"))
          r.error(p + "/turning_radius", "only a reeds_shepp robot has a turning radius");
      }
      plan.bodies.push_back(std::move(info));
    }
  }
  if (const json* a = r.array(doc, "", "grasps", true)) {
    for (std::size_t i = 0; i < a->size(); ++i) {
      const std::string p = "/grasps/" + std::to_string(i);
      const json& g = (*a)[i];
      if (!r.object(g, p, {"robot", "object", "object_in_robot", "both_ends", "overlap_parts"})) continue;
      GraspInfo info;
      info.robot = r.string(g, p, "robot");
      info.object = r.string(g, p, "object");
      info.object_in_robot = r.pose(g, p, "object_in_robot");
      info.both_ends = r.boolean(g, p, "both_ends", false);
      info.overlap_parts = r.strings(g, p, "overlap_parts");
      if (!info.robot.empty() && !body_names.count(info.robot))
        r.error(p + "/robot", "unknown body '" + info.robot + "'");
      if (!info.object.empty() && !body_names.count(info.object))
        r.error(p + "/object", "unknown body '" + info.object + "'");
      plan.grasps.push_back(std::move(info));
    }
  }
  if (const json* a = r.array(doc, "", "actions", true)) {
    for (std::size_t i = 0; i < a->size(); ++i) {
      const std::string p = "/actions/" + std::to_string(i);
      const json& aj = (*a)[i];
      if (!r.object(aj, p, {"index", "pddl", "kind", "start", "end", "motions", "robot", "object", "places"}))
        continue;
      PlanAction act;
      act.index = r.integer(aj, p, "index");
      if (aj.contains("index") && aj["index"].is_number_integer() && act.index != static_cast<int>(i))
        r.error(p + "/index", "expected " + std::to_string(i) + " (actions are listed in plan order), got " +
                                  std::to_string(act.index));
      act.pddl = r.string(aj, p, "pddl");
      act.kind = r.string(aj, p, "kind");
      if (aj.contains("kind") && aj["kind"].is_string() && act.kind != "goto" && act.kind != "grasp" &&
          act.kind != "ungrasp" && act.kind != "symbolic")
        r.error(p + "/kind", "expected one of goto, grasp, ungrasp, symbolic, got \"" + act.kind + "\"");
      act.start = r.number(aj, p, "start");
      act.end = r.number(aj, p, "end");
      if (act.end < act.start) r.error(p + "/end", "ends before it starts");
      if (const json* ms = r.array(aj, p, "motions", false)) {
        for (std::size_t k = 0; k < ms->size(); ++k) {
          const std::string mp = p + "/motions/" + std::to_string(k);
          const json& mj = (*ms)[k];
          if (!r.object(mj, mp, {"body", "robot", "carried", "waypoints"})) continue;
          BodyMotion m;
          m.body = r.string(mj, mp, "body");
          m.robot = r.string(mj, mp, "robot");
          m.carried = r.strings(mj, mp, "carried");
          if (const json* wps = r.array(mj, mp, "waypoints", true)) {
            if (wps->empty()) r.error(mp + "/waypoints", "must contain at least one waypoint");
            for (std::size_t w = 0; w < wps->size(); ++w) {
              auto n =
                  r.numbers((*wps)[w], mp + "/waypoints/" + std::to_string(w), 4, "an array [t, x, y, yaw]");
              m.waypoints.push_back({n[0], n[1], n[2], n[3]});
            }
          }
          act.motions.push_back(std::move(m));
        }
      }
      if (act.kind == "goto" && act.motions.empty()) r.error(p + "/motions", "a goto needs one motion");
      act.robot = r.string(aj, p, "robot", act.kind == "grasp" || act.kind == "ungrasp");
      act.object = r.string(aj, p, "object", act.kind == "grasp" || act.kind == "ungrasp");
      if (act.kind == "symbolic" && !act.object.empty())
        r.error(p + "/object", "a symbolic action names its robot only");
      if (const json* pls = r.array(aj, p, "places", false)) {
        if (act.kind != "symbolic") r.error(p + "/places", "only symbolic actions have places");
        if (act.robot.empty() && !pls->empty())
          r.error(p + "/robot", "an action with places needs its robot");
        for (std::size_t k = 0; k < pls->size(); ++k) {
          const std::string pp = p + "/places/" + std::to_string(k);
          const json& pj = (*pls)[k];
          if (!r.object(pj, pp, {"position", "region", "xmin", "xmax", "ymin", "ymax"})) continue;
          ActionPlace place;
          place.position = r.string(pj, pp, "position");
          place.region = r.string(pj, pp, "region");
          place.xmin = r.number(pj, pp, "xmin");
          place.xmax = r.number(pj, pp, "xmax");
          place.ymin = r.number(pj, pp, "ymin");
          place.ymax = r.number(pj, pp, "ymax");
          if (place.xmin > place.xmax || place.ymin > place.ymax) r.error(pp, "empty region (min > max)");
          act.places.push_back(std::move(place));
        }
      }
      plan.actions.push_back(std::move(act));
    }
  }
  if (const json* a = r.array(doc, "", "goals", false)) {
    for (std::size_t i = 0; i < a->size(); ++i) {
      const std::string p = "/goals/" + std::to_string(i);
      const json& g = (*a)[i];
      if (!r.object(g, p, {"body", "xmin", "xmax", "ymin", "ymax"})) continue;
      GoalRegion goal;
      goal.body = r.string(g, p, "body");
      goal.xmin = r.number(g, p, "xmin");
      goal.xmax = r.number(g, p, "xmax");
      goal.ymin = r.number(g, p, "ymin");
      goal.ymax = r.number(g, p, "ymax");
      if (goal.xmin > goal.xmax || goal.ymin > goal.ymax) r.error(p, "empty region (min > max)");
      plan.goals.push_back(std::move(goal));
    }
  }
  if (const json* a = r.array(doc, "", "goal_poses", false)) {
    for (std::size_t i = 0; i < a->size(); ++i) {
      const std::string p = "/goal_poses/" + std::to_string(i);
      const json& g = (*a)[i];
      if (!r.object(g, p, {"body", "pose", "position_tolerance", "yaw_tolerance"})) continue;
      GoalPose goal;
      goal.body = r.string(g, p, "body");
      goal.pose = r.pose(g, p, "pose");
      goal.position_tolerance = r.number(g, p, "position_tolerance");
      goal.yaw_tolerance = r.number(g, p, "yaw_tolerance", false, -1.0);
      plan.goal_poses.push_back(std::move(goal));
    }
  }
  plan.ipc_plan = r.string(doc, "", "ipc_plan", false);
  if (const json* s = r.field(doc, "", "statistics", false)) {
    if (!s->is_object())
      r.error("/statistics", std::string("expected an object, got ") + s->type_name());
    else
      plan.statistics = *s;
  }
  if (r.errors() > 0)
    return invalidArgument(file_label + ": " + std::to_string(r.errors()) +
                           " schema error(s) in the plan file");
  return plan;
}

Status writePlanJson(const PlanFile& plan, const std::string& path) {
  std::ofstream out(path);
  if (!out) return Status(StatusCode::kInvalidArgument, "cannot open '" + path + "' for writing");
  out << planToJson(plan).dump(1) << "\n";
  out.close();
  if (!out) return Status(StatusCode::kDataLoss, "writing '" + path + "' failed");
  return Status::ok();
}

namespace {

// Line and column (1-based) of byte `offset` of `text`.
std::pair<int, int> lineColumnOf(const std::string& text, std::size_t offset) {
  int line = 1, column = 1;
  for (std::size_t i = 0; i < offset && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  return {line, column};
}

// One pass over the text before nlohmann sees it: nesting beyond kMaxJsonDepth and numbers beyond
// double range are reported at their line and column (nlohmann's own errors for them have no
// position, and deep documents exhaust the stack of whatever recurses over them later).
bool checkJsonLimits(const std::string& text, const std::string& path, Diagnostics& diagnostics) {
  int depth = 0;
  const std::size_t n = text.size();
  for (std::size_t i = 0; i < n; ++i) {
    const char c = text[i];
    if (c == '"') {  // skip the string, escapes included
      for (++i; i < n && text[i] != '"'; ++i)
        if (text[i] == '\\') ++i;
      continue;
    }
    if (c == '[' || c == '{') {
      if (++depth > kMaxJsonDepth) {
        auto [line, column] = lineColumnOf(text, i);
        diagnostics.error(path, line, column,
                          "arrays and objects nest deeper than " + std::to_string(kMaxJsonDepth) +
                              " levels (the plan format's limit)");
        return false;
      }
    } else if (c == ']' || c == '}') {
      --depth;
    } else if (c == '-' || (c >= '0' && c <= '9')) {
      std::size_t end = i + 1;
      while (end < n && (std::isdigit(static_cast<unsigned char>(text[end])) || text[end] == '.' ||
                         text[end] == 'e' || text[end] == 'E' || text[end] == '+' || text[end] == '-'))
        ++end;
      const std::string token = text.substr(i, end - i);
      const double v = std::strtod(token.c_str(), nullptr);
      if (std::isinf(v)) {
        auto [line, column] = lineColumnOf(text, i);
        diagnostics.error(path, line, column, "number " + token + " is out of the range of a double");
        return false;
      }
      i = end - 1;
    }
  }
  return true;
}

}  // namespace

StatusOr<PlanFile> readPlanJson(const std::string& path, Diagnostics& diagnostics) {
  std::ifstream in(path);
  if (!in) {
    diagnostics.error(path, 0, 0, "cannot open plan file");
    return notFound(path + ": cannot open plan file");
  }
  std::stringstream buffer;
  buffer << in.rdbuf();
  const std::string text = buffer.str();
  if (!checkJsonLimits(text, path, diagnostics))
    return invalidArgument(path + ": beyond the plan format's limits");
  json doc;
  try {
    doc = json::parse(text);
  } catch (const json::parse_error& e) {
    // Byte offset -> line and column.
    int line = 1, column = 1;
    const std::size_t upto = std::min<std::size_t>(e.byte > 0 ? e.byte - 1 : 0, text.size());
    for (std::size_t i = 0; i < upto; ++i) {
      if (text[i] == '\n') {
        ++line;
        column = 1;
      } else {
        ++column;
      }
    }
    std::string what = e.what();
    // nlohmann's message: "[json.exception.parse_error.101] parse error at line 3, column 5: syntax error
    // ..."
    if (auto colon = what.find(": "); colon != std::string::npos) what = what.substr(colon + 2);
    diagnostics.error(path, line, column, "invalid JSON: " + what);
    return invalidArgument(path + ": invalid JSON");
  } catch (const json::exception& e) {  // anything the pre-scan did not foresee: still bad input
    diagnostics.error(path, 0, 0, std::string("invalid JSON: ") + e.what());
    return invalidArgument(path + ": invalid JSON");
  }
  auto plan = planFromJson(doc, path, diagnostics);
  if (!plan.isOk()) return plan.status();
  const std::filesystem::path base = std::filesystem::path(path).parent_path();
  plan->scene_file = resolvePath(plan->scene_file, base);
  plan->domain_file = resolvePath(plan->domain_file, base);
  plan->problem_file = resolvePath(plan->problem_file, base);
  for (auto& o : plan->obstacles)
    for (auto& s : o.shapes) s.file = resolvePath(s.file, base);
  for (auto& b : plan->bodies)
    for (auto& s : b.shapes) s.file = resolvePath(s.file, base);
  return plan;
}

}  // namespace asymov::plan
