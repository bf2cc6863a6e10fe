// Scene loader: parses the YAML scene format of docs/scene-format.md, checks references and sizes,
// then builds a CollisionWorld to report bodies that start outside the bounds or in collision.
#include "asymov/geometry/scene_loader.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "asymov/geometry/collision_world.h"
#include "asymov/geometry/fcl_shapes.h"
#include "asymov/geometry/scene_limits.h"
#include "urdf_robot.h"
#include "yaml_reader.h"

namespace asymov::geometry {
namespace {

using internal::YamlReader;

std::string formatPose(const Pose2& p) {
  char buffer[96];
  std::snprintf(buffer, sizeof buffer, "(%.3g, %.3g, %.3g)", p.x, p.y, p.yaw);
  return buffer;
}

class SceneParser {
 public:
  SceneParser(const std::string& file, Diagnostics& diagnostics) : reader_(file, diagnostics) {
    scene_.file = file;
    const auto parent = std::filesystem::path(file).parent_path();
    directory_ = parent.empty() ? std::filesystem::path(".") : parent;
  }

  Scene parse(const YAML::Node& root) {
    if (!reader_.checkMap(root,
                          {"format", "name", "description", "bounds", "defaults", "obstacles", "robots",
                           "objects", "grasps", "regions", "named_configurations"},
                          "the scene")) {
      return scene_;
    }
    if (const YAML::Node format = root["format"]; format) {
      auto v = reader_.number(format, "format");
      if (v && *v != 1.0)
        reader_.error(format, "unsupported scene format " + format.Scalar() + " (this reader knows 1)");
    }
    parseBounds(reader_.required(root, "bounds", "the scene"));
    if (const YAML::Node defaults = root["defaults"]; defaults) parseDefaults(defaults);
    if (const YAML::Node list = root["obstacles"]; list && reader_.isSequence(list, "obstacles")) {
      for (const auto& item : list) parseObstacle(item);
    }
    if (const YAML::Node list = reader_.required(root, "robots", "the scene");
        list && reader_.isSequence(list, "robots")) {
      for (const auto& item : list) parseRobot(item);
    }
    if (const YAML::Node list = root["objects"]; list && reader_.isSequence(list, "objects")) {
      for (const auto& item : list) parseObject(item);
    }
    if (const YAML::Node list = root["regions"]; list && reader_.isSequence(list, "regions")) {
      for (const auto& item : list) parseRegion(item);
    }
    if (const YAML::Node list = root["grasps"]; list && reader_.isSequence(list, "grasps")) {
      for (const auto& item : list) parseGrasp(item);
    }
    if (const YAML::Node map = root["named_configurations"]; map) parseNamedConfigurations(map);
    checkPlacementRegions();
    checkGeometry();
    return scene_;
  }

 private:
  void parseBounds(const YAML::Node& node) {
    if (!node || !reader_.checkMap(node, {"x", "y"}, "bounds")) return;
    auto x = reader_.interval(reader_.required(node, "x", "bounds"), "bounds x");
    auto y = reader_.interval(reader_.required(node, "y", "bounds"), "bounds y");
    if (!x || !y) return;
    if (x->first == x->second || y->first == y->second)
      reader_.error(node, "bounds must have a non-zero extent");
    scene_.bounds = {x->first, x->second, y->first, y->second};
    bounds_ok_ = true;
  }

  void parseDefaults(const YAML::Node& node) {
    if (!reader_.checkMap(node, {"wall_thickness", "wall_height"}, "defaults")) return;
    if (node["wall_thickness"])
      wall_thickness_ = reader_.positive(node["wall_thickness"], "wall_thickness").value_or(wall_thickness_);
    if (node["wall_height"])
      wall_height_ = reader_.positive(node["wall_height"], "wall_height").value_or(wall_height_);
  }

  // Declares a body/obstacle name; false (and an error) when it is a duplicate.
  bool declareName(const YAML::Node& at, const std::string& name, std::string_view kind) {
    auto [it, inserted] = names_.emplace(name, at.Mark());
    if (!inserted) {
      reader_.error(at, std::string(kind) + " name '" + name + "' is already used (line " +
                            std::to_string(it->second.line + 1) + ")");
    }
    return inserted;
  }

  // Absolute (Shape::file's contract): a plan file written elsewhere than the working directory names
  // the same mesh or OctoMap (a scene given as a relative path gave relative shape files, which the
  // plan reader resolves against the plan's folder).
  std::string resolve(const std::string& file) const {
    std::filesystem::path p(file);
    if (p.is_relative()) p = directory_ / p;
    return std::filesystem::absolute(p).lexically_normal().string();
  }

  std::optional<Shape> parseShape(const YAML::Node& node, const std::string& what) {
    if (!reader_.checkMap(
            node, {"part", "box", "cylinder", "sphere", "mesh", "octomap", "at", "yaw", "scale"}, what)) {
      return std::nullopt;
    }
    Shape shape;
    int kinds = 0;
    bool ok = true;
    double rest_z = 0.0;  // z of the centre when the shape rests on the floor
    if (const YAML::Node n = node["box"]; n) {
      ++kinds;
      shape.kind = Shape::Kind::kBox;
      auto v = reader_.numbers(n, 3, 3, what + " box [length, width, height]");
      if (v) {
        for (double d : *v) {
          if (d <= 0) {
            reader_.error(n, what + " box sizes must be > 0");
            ok = false;
            break;
          }
        }
        shape.size_x = (*v)[0];
        shape.size_y = (*v)[1];
        shape.size_z = (*v)[2];
        rest_z = shape.size_z / 2;
      } else {
        ok = false;
      }
    }
    if (const YAML::Node n = node["cylinder"]; n) {
      ++kinds;
      shape.kind = Shape::Kind::kCylinder;
      if (reader_.checkMap(n, {"radius", "height"}, what + " cylinder")) {
        auto r =
            reader_.positive(reader_.required(n, "radius", what + " cylinder"), what + " cylinder radius");
        auto h =
            reader_.positive(reader_.required(n, "height", what + " cylinder"), what + " cylinder height");
        ok = ok && r && h;
        shape.size_x = shape.size_y = r.value_or(0);
        shape.size_z = h.value_or(0);
        rest_z = shape.size_z / 2;
      } else {
        ok = false;
      }
    }
    if (const YAML::Node n = node["sphere"]; n) {
      ++kinds;
      shape.kind = Shape::Kind::kSphere;
      if (reader_.checkMap(n, {"radius"}, what + " sphere")) {
        auto r = reader_.positive(reader_.required(n, "radius", what + " sphere"), what + " sphere radius");
        ok = ok && r;
        shape.size_x = shape.size_y = shape.size_z = r.value_or(0);
        rest_z = shape.size_x;
      } else {
        ok = false;
      }
    }
    for (const char* key : {"mesh", "octomap"}) {
      const YAML::Node n = node[key];
      if (!n) continue;
      ++kinds;
      shape.kind = std::string_view(key) == "mesh" ? Shape::Kind::kMesh : Shape::Kind::kOcTree;
      auto file = reader_.string(n, what + " " + key + " file");
      if (!file) {
        ok = false;
        continue;
      }
      shape.file = resolve(*file);
      if (!std::filesystem::exists(shape.file)) {
        reader_.error(n,
                      what + ": " + key + " file '" + *file + "' not found (looked for " + shape.file + ")");
        ok = false;
        continue;
      }
      if (kinds == 1) {
        if (auto g = makeFclGeometry(shape); !g.isOk()) {
          reader_.error(n, what + ": " + g.status().message());
          ok = false;
        }
      }
    }
    if (const YAML::Node n = node["scale"]; n) {
      if (shape.kind != Shape::Kind::kMesh) {
        reader_.error(n, what + ": 'scale' applies to meshes only");
        ok = false;
      } else if (n.IsSequence()) {
        auto v = reader_.numbers(n, 3, 3, what + " scale [x, y, z]");
        if (v && (*v)[0] > 0 && (*v)[1] > 0 && (*v)[2] > 0) {
          shape.size_x = (*v)[0];
          shape.size_y = (*v)[1];
          shape.size_z = (*v)[2];
        } else {
          if (v) reader_.error(n, what + " scale factors must be > 0");
          ok = false;
        }
      } else if (auto factor = reader_.positive(n, what + " scale")) {
        shape.size_x = shape.size_y = shape.size_z = *factor;
      } else {
        ok = false;
      }
    }
    if (kinds != 1) {
      reader_.error(node, what + " must have exactly one of box, cylinder, sphere, mesh, octomap (has " +
                              std::to_string(kinds) + ")");
      return std::nullopt;
    }
    shape.offset.z = rest_z;
    if (const YAML::Node n = node["at"]; n) {
      if (auto v = reader_.numbers(n, 2, 3, what + " at [x, y] or [x, y, z]")) {
        shape.offset.x = (*v)[0];
        shape.offset.y = (*v)[1];
        if (v->size() == 3) shape.offset.z = (*v)[2];
      } else {
        ok = false;
      }
    }
    if (const YAML::Node n = node["yaw"]; n) {
      if (auto v = reader_.number(n, what + " yaw"))
        shape.offset.yaw = normalizeAngle(*v);
      else
        ok = false;
    }
    if (const YAML::Node n = node["part"]; n) {
      if (auto v = reader_.string(n, what + " part"))
        shape.part = *v;
      else
        ok = false;
    }
    if (!ok) return std::nullopt;
    return shape;
  }

  // Shapes of a body; `ok` false when any shape was bad.
  std::vector<Shape> parseShapes(const YAML::Node& list, const std::string& what, bool& ok) {
    std::vector<Shape> shapes;
    if (!list || !reader_.isSequence(list, what + " shapes")) {
      ok = false;
      return shapes;
    }
    if (list.size() == 0) {
      reader_.error(list, what + " has no shapes");
      ok = false;
    }
    int index = 0;
    for (const auto& item : list) {
      auto shape = parseShape(item, what + " shape " + std::to_string(index++));
      if (shape)
        shapes.push_back(*shape);
      else
        ok = false;
    }
    return shapes;
  }

  // A wall centred on the line x = a (or y = a) from `from` to `to`, minus openings.
  void parseWall(const YAML::Node& node, const std::string& what, std::vector<Shape>& shapes, bool& ok) {
    if (!reader_.checkMap(node, {"along_x", "along_y", "from", "to", "openings", "thickness", "height"},
                          what + " wall")) {
      ok = false;
      return;
    }
    const bool along_x = static_cast<bool>(node["along_x"]);
    if (along_x == static_cast<bool>(node["along_y"])) {
      reader_.error(node, what + " wall needs exactly one of along_x, along_y");
      ok = false;
      return;
    }
    auto line = reader_.number(node[along_x ? "along_x" : "along_y"], what + " wall line");
    auto from = reader_.number(reader_.required(node, "from", what + " wall"), what + " wall from");
    auto to = reader_.number(reader_.required(node, "to", what + " wall"), what + " wall to");
    double thickness = wall_thickness_, height = wall_height_;
    if (node["thickness"])
      thickness = reader_.positive(node["thickness"], what + " wall thickness").value_or(-1);
    if (node["height"]) height = reader_.positive(node["height"], what + " wall height").value_or(-1);
    if (!line || !from || !to || thickness <= 0 || height <= 0) {
      ok = false;
      return;
    }
    if (*from >= *to) {
      reader_.error(node, what + " wall must have from < to");
      ok = false;
      return;
    }
    std::vector<std::pair<double, double>> openings;
    if (const YAML::Node list = node["openings"]; list && reader_.isSequence(list, what + " wall openings")) {
      for (const auto& item : list) {
        auto o = reader_.interval(item, what + " wall opening");
        if (!o) {
          ok = false;
          continue;
        }
        if (o->first < *from || o->second > *to) {
          reader_.error(item, what + " wall opening must lie within [from, to]");
          ok = false;
          continue;
        }
        openings.push_back(*o);
      }
    }
    std::sort(openings.begin(), openings.end());
    double start = *from;
    auto segment = [&](double a, double b) {
      if (b - a <= 1e-9) return;
      Shape s;
      s.kind = Shape::Kind::kBox;
      const double centre = (a + b) / 2, length = b - a;
      s.size_x = along_x ? thickness : length;
      s.size_y = along_x ? length : thickness;
      s.size_z = height;
      s.offset = along_x ? Offset3{*line, centre, height / 2, 0} : Offset3{centre, *line, height / 2, 0};
      s.part = "wall";
      shapes.push_back(s);
    };
    for (const auto& [a, b] : openings) {
      if (a < start) {
        reader_.error(node, what + " wall openings overlap");
        ok = false;
      }
      segment(start, a);
      start = std::max(start, b);
    }
    segment(start, *to);
  }

  void parseObstacle(const YAML::Node& node) {
    if (!reader_.checkMap(node, {"name", "shapes", "wall", "absent_when"}, "an obstacle")) return;
    auto name = reader_.string(reader_.required(node, "name", "an obstacle"), "obstacle name");
    if (!name) return;
    const std::string what = "obstacle '" + *name + "'";
    bool ok = declareName(node["name"], *name, "obstacle");
    ObstacleModel obstacle;
    obstacle.name = *name;
    if (node["shapes"]) obstacle.shapes = parseShapes(node["shapes"], what, ok);
    if (const YAML::Node wall = node["wall"]; wall) parseWall(wall, what, obstacle.shapes, ok);
    if (!node["shapes"] && !node["wall"]) {
      reader_.error(node, what + " needs 'shapes' or 'wall'");
      ok = false;
    }
    if (const YAML::Node n = node["absent_when"]; n) {
      auto fact = reader_.string(n, what + " absent_when");
      if (fact && (fact->front() != '(' || fact->back() != ')')) {
        reader_.error(
            n, what + " absent_when must be a ground fact like \"(door-open d1)\", got '" + *fact + "'");
        ok = false;
      } else if (fact) {
        obstacle.absent_when = *fact;
      } else {
        ok = false;
      }
    }
    if (ok) scene_.obstacles.push_back(std::move(obstacle));
  }

  void parseRobot(const YAML::Node& node) {
    if (!reader_.checkMap(
            node,
            {"name", "steering", "turning_radius", "max_speed", "max_yaw_rate", "initial", "shapes", "urdf"},
            "a robot")) {
      return;
    }
    auto name = reader_.string(reader_.required(node, "name", "a robot"), "robot name");
    if (!name) return;
    const std::string what = "robot '" + *name + "'";
    bool ok = declareName(node["name"], *name, "robot");
    RobotModel robot;
    robot.name = *name;
    // Errors in the settings below are reported but do not remove the robot from the geometric
    // checks (only its name, initial pose and shapes matter there), so they cause no follow-up errors.
    if (const YAML::Node n = node["steering"]; n) {
      auto s = reader_.string(n, what + " steering");
      if (s == "holonomic") {
        robot.steering = Steering::kHolonomic;
      } else if (s == "reeds_shepp") {
        robot.steering = Steering::kReedsShepp;
      } else {
        if (s) reader_.error(n, what + " steering must be 'holonomic' or 'reeds_shepp', got '" + *s + "'");
      }
    }
    if (const YAML::Node n = node["turning_radius"]; n) {
      auto r = reader_.positive(n, what + " turning_radius");
      robot.turning_radius = r.value_or(0);
      const double diagonal = scene_.bounds.diagonal();
      if (r && bounds_ok_ && *r < minTurningRadius(diagonal)) {
        reader_.error(n, what + " turning_radius " + n.Scalar() + " is too small for bounds " +
                             std::to_string(diagonal) + " m across: at least " +
                             std::to_string(minTurningRadius(diagonal)) + " (docs/scene-format.md, Limits)");
      }
    } else if (robot.steering == Steering::kReedsShepp) {
      reader_.error(node, "missing field 'turning_radius' in " + what + " (needed by reeds_shepp steering)");
    }
    if (const YAML::Node n = node["max_speed"]; n) {
      auto v = reader_.inRange(n, kMinSpeed, kMaxSpeed, what + " max_speed");
      robot.max_speed = v.value_or(1);
    }
    if (const YAML::Node n = node["max_yaw_rate"]; n) {
      auto v = reader_.inRange(n, kMinSpeed, kMaxSpeed, what + " max_yaw_rate");
      robot.max_yaw_rate = v.value_or(1);
    }
    auto initial = reader_.pose(reader_.required(node, "initial", what), what + " initial");
    ok = ok && initial;
    robot.initial = initial.value_or(Pose2{});
    if (const YAML::Node n = node["urdf"]; n) {
      // Collision geometry from a URDF file (link names become part names), plus any listed shapes.
      if (auto file = reader_.string(n, what + " urdf file")) {
        scene_.urdf_files.push_back(resolve(*file));
        auto shapes = internal::urdfCollisionShapes(scene_.urdf_files.back());
        if (shapes.isOk()) {
          robot.shapes = *shapes;
        } else {
          reader_.error(n, what + ": " + shapes.status().message());
          ok = false;
        }
      } else {
        ok = false;
      }
      if (node["shapes"]) {
        auto more = parseShapes(node["shapes"], what, ok);
        robot.shapes.insert(robot.shapes.end(), more.begin(), more.end());
      }
    } else {
      robot.shapes = parseShapes(reader_.required(node, "shapes", what), what, ok);
    }
    if (ok) {
      initial_marks_[robot.name] = node["initial"].Mark();
      scene_.robots.push_back(std::move(robot));
    } else {
      broken_.insert(robot.name);
    }
  }

  void parseObject(const YAML::Node& node) {
    if (!reader_.checkMap(node, {"name", "initial", "shapes", "placement_regions"}, "an object")) return;
    auto name = reader_.string(reader_.required(node, "name", "an object"), "object name");
    if (!name) return;
    const std::string what = "object '" + *name + "'";
    bool ok = declareName(node["name"], *name, "object");
    ObjectModel object;
    object.name = *name;
    auto initial = reader_.pose(reader_.required(node, "initial", what), what + " initial");
    ok = ok && initial;
    object.initial = initial.value_or(Pose2{});
    object.shapes = parseShapes(reader_.required(node, "shapes", what), what, ok);
    if (const YAML::Node n = node["placement_regions"]; n) {
      auto regions = reader_.strings(n, what + " placement_regions");  // errors do not drop the object
      object.placement_regions = regions.value_or(std::vector<std::string>{});
      if (regions) placement_marks_[object.name] = n.Mark();
    }
    if (ok) {
      initial_marks_[object.name] = node["initial"].Mark();
      scene_.objects.push_back(std::move(object));
    } else {
      broken_.insert(object.name);
    }
  }

  void parseRegion(const YAML::Node& node) {
    if (!reader_.checkMap(node, {"name", "x", "y", "center", "size"}, "a region")) return;
    auto name = reader_.string(reader_.required(node, "name", "a region"), "region name");
    if (!name) return;
    const std::string what = "region '" + *name + "'";
    bool ok = true;
    if (!region_names_.insert(*name).second) {
      reader_.error(node["name"], "region name '" + *name + "' is already used");
      ok = false;
    }
    Region region;
    region.name = *name;
    const bool by_interval = node["x"] || node["y"], by_centre = node["center"] || node["size"];
    broken_regions_.insert(region.name);  // until it is complete
    if (by_interval == by_centre) {
      reader_.error(node, what + " needs either x and y intervals or center and size");
      return;
    }
    if (by_interval) {
      auto x = reader_.interval(reader_.required(node, "x", what), what + " x");
      auto y = reader_.interval(reader_.required(node, "y", what), what + " y");
      if (!x || !y) return;
      region.xmin = x->first;
      region.xmax = x->second;
      region.ymin = y->first;
      region.ymax = y->second;
    } else {
      auto c = reader_.numbers(reader_.required(node, "center", what), 2, 2, what + " center");
      auto s = reader_.numbers(reader_.required(node, "size", what), 2, 2, what + " size");
      if (!c || !s) return;
      if ((*s)[0] <= 0 || (*s)[1] <= 0) {
        reader_.error(node["size"], what + " size must be > 0");
        return;
      }
      region.xmin = (*c)[0] - (*s)[0] / 2;
      region.xmax = (*c)[0] + (*s)[0] / 2;
      region.ymin = (*c)[1] - (*s)[1] / 2;
      region.ymax = (*c)[1] + (*s)[1] / 2;
    }
    if (ok) {
      broken_regions_.erase(region.name);
      scene_.regions.push_back(region);
    }
  }

  void parseGrasp(const YAML::Node& node) {
    if (!reader_.checkMap(node, {"robot", "object", "object_in_robot", "both_ends", "overlap_parts"},
                          "a grasp"))
      return;
    auto robot = reader_.string(reader_.required(node, "robot", "a grasp"), "grasp robot");
    auto object = reader_.string(reader_.required(node, "object", "a grasp"), "grasp object");
    const std::string what = "grasp " + robot.value_or("?") + "/" + object.value_or("?");
    auto pose = reader_.pose(reader_.required(node, "object_in_robot", what), what + " object_in_robot");
    bool ok = robot && object && pose;
    const RobotModel* robot_model = robot ? scene_.robot(*robot) : nullptr;
    // Names of robots/objects that had errors of their own are known: no second error for them.
    if (robot && !robot_model) {
      if (!broken_.contains(*robot)) reader_.error(node["robot"], what + ": unknown robot '" + *robot + "'");
      ok = false;
    }
    if (object && !scene_.object(*object)) {
      if (!broken_.contains(*object))
        reader_.error(node["object"], what + ": unknown object '" + *object + "'");
      ok = false;
    }
    if (robot && object && scene_.grasp(*robot, *object)) {
      reader_.error(node, what + " is declared twice");
      ok = false;
    }
    GraspModel grasp;
    grasp.robot = robot.value_or("");
    grasp.object = object.value_or("");
    grasp.object_in_robot = pose.value_or(Pose2{});
    if (const YAML::Node n = node["both_ends"]; n) {
      auto b = reader_.boolean(n, what + " both_ends");
      ok = ok && b;
      grasp.both_ends = b.value_or(false);
    }
    if (const YAML::Node n = node["overlap_parts"]; n) {
      auto parts = reader_.strings(n, what + " overlap_parts");
      ok = ok && parts;
      for (const auto& part : parts.value_or(std::vector<std::string>{})) {
        if (robot_model && std::none_of(robot_model->shapes.begin(), robot_model->shapes.end(),
                                        [&](const Shape& s) { return s.part == part; })) {
          reader_.error(n, what + ": robot '" + robot_model->name + "' has no part '" + part + "'");
          ok = false;
        }
      }
      grasp.overlap_parts = parts.value_or(std::vector<std::string>{});
    }
    if (ok) {
      grasp_marks_[grasp.robot + "/" + grasp.object] = node.Mark();
      scene_.grasps.push_back(std::move(grasp));
    }
  }

  void parseNamedConfigurations(const YAML::Node& node) {
    if (!node.IsMap()) {
      reader_.error(node, "named_configurations must be a map from names to poses");
      return;
    }
    for (auto it = node.begin(); it != node.end(); ++it) {
      const std::string name = it->first.Scalar();
      auto pose = reader_.pose(it->second, "named configuration '" + name + "'");
      if (!pose) continue;
      if (bounds_ok_ && !scene_.bounds.contains(pose->x, pose->y)) {
        reader_.error(it->second,
                      "named configuration '" + name + "' " + formatPose(*pose) + " is outside the bounds");
        continue;
      }
      scene_.named_configurations[name] = *pose;
    }
  }

  void checkPlacementRegions() {
    for (const auto& object : scene_.objects) {
      for (const auto& region : object.placement_regions) {
        if (!scene_.region(region) && !broken_regions_.contains(region)) {
          reader_.error(placement_marks_[object.name],
                        "object '" + object.name + "': unknown placement region '" + region + "'");
        }
      }
    }
  }

  // Builds the collision world and reports bodies starting outside the bounds or in collision, and
  // grasps whose object overlaps a robot part that is not an overlap part.
  void checkGeometry() {
    if (!bounds_ok_) return;
    auto world_or = CollisionWorld::create(scene_);
    if (!world_or.isOk()) {
      reader_.error(YAML::Mark::null_mark(), world_or.status().message());
      return;
    }
    const CollisionWorld& world = **world_or;
    struct Placed {
      std::string kind, name;
      BodyId body;
      Pose2 pose;
    };
    std::vector<Placed> placed;
    for (const auto& r : scene_.robots)
      placed.push_back({"robot", r.name, world.robotBody(r.name), r.initial});
    for (const auto& o : scene_.objects)
      placed.push_back({"object", o.name, world.objectBody(o.name), o.initial});
    for (std::size_t i = 0; i < placed.size(); ++i) {
      const auto& p = placed[i];
      const YAML::Mark mark = initial_marks_[p.name];
      if (!world.insideBounds(p.body, p.pose)) {
        reader_.error(mark, p.kind + " '" + p.name + "' at its initial pose " + formatPose(p.pose) +
                                " is not inside the bounds");
      }
      for (const auto& obstacle : world.staticCollisions(p.body, p.pose)) {
        reader_.error(mark,
                      p.kind + " '" + p.name + "' starts in collision with obstacle '" + obstacle + "'");
      }
      for (std::size_t j = 0; j < i; ++j) {
        const auto& q = placed[j];
        if (world.collide(q.body, q.pose, p.body, p.pose, /*allow_grasp_overlap=*/true)) {
          reader_.error(
              mark, p.kind + " '" + p.name + "' starts in collision with " + q.kind + " '" + q.name + "'");
        }
      }
    }
    for (const auto& g : scene_.grasps) {
      const BodyId robot = world.robotBody(g.robot), object = world.objectBody(g.object);
      for (int reversed = 0; reversed < (g.both_ends ? 2 : 1); ++reversed) {
        Pose2 grasp = g.object_in_robot;
        if (reversed) grasp.yaw = normalizeAngle(grasp.yaw + M_PI);
        if (world.collide(robot, Pose2{}, object, grasp, /*allow_grasp_overlap=*/true)) {
          std::string parts;
          for (const auto& part : g.overlap_parts) parts += (parts.empty() ? "" : ", ") + part;
          reader_.error(grasp_marks_[g.robot + "/" + g.object],
                        "grasp " + g.robot + "/" + g.object + (reversed ? " (reversed)" : "") + ": object '" +
                            g.object + "' at " + formatPose(grasp) + " collides with robot '" + g.robot +
                            "' outside its overlap parts (" + (parts.empty() ? "none" : parts) + ")");
        }
      }
    }
  }

  YamlReader reader_;
  Scene scene_;
  std::filesystem::path directory_;
  double wall_thickness_ = 0.2, wall_height_ = 2.5;
  bool bounds_ok_ = false;
  std::map<std::string, YAML::Mark> names_, initial_marks_, placement_marks_, grasp_marks_;
  std::set<std::string> region_names_;
  std::set<std::string> broken_, broken_regions_;  // declared, but with errors (left out of the scene)
};

}  // namespace

StatusOr<Scene> loadSceneFromString(const std::string& yaml_text, const std::string& file_name,
                                    Diagnostics& diagnostics) {
  const std::size_t before = diagnostics.size();
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::ParserException& e) {
    diagnostics.error(file_name, e.mark.line + 1, e.mark.column + 1, "YAML syntax error: " + e.msg);
    return invalidArgument(file_name + ": YAML syntax error");
  }
  Scene scene;
  try {
    scene = SceneParser(file_name, diagnostics).parse(root);
  } catch (const YAML::Exception& e) {
    diagnostics.error(file_name, e.mark.line + 1, e.mark.column + 1, "cannot read the scene: " + e.msg);
  }
  if (diagnostics.size() > before) {
    return invalidArgument(file_name + ": " + std::to_string(diagnostics.size() - before) +
                           " error(s) in the scene");
  }
  return scene;
}

StatusOr<Scene> loadScene(const std::string& path, Diagnostics& diagnostics) {
  std::ifstream in(path);
  if (!in) {
    diagnostics.error(path, 0, 0, "cannot open the scene file");
    return notFound("cannot open scene file '" + path + "'");
  }
  std::stringstream text;
  text << in.rdbuf();
  return loadSceneFromString(text.str(), path, diagnostics);
}

}  // namespace asymov::geometry
