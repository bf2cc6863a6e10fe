// Issue 17 §5, "a validator that earns its name": real plans of the planner (B1, B1 car-like, B2, B5
// and a concurrent B6 (4 robots, 8 boxes, 4 rooms), one fixed seed each, through runPlanningPipeline as
// `asymov plan` runs it) pass `asymov validate` unchanged; each semantic mutation of one of them
// (a motion 100x too fast, a relabelled kind, take-key retimed after open-door, a symbolic action
// while driving, a robot 2 m short of its region, an obstacle or a goal deleted from the file, a crate
// inside a wall, ...) is rejected with a reason naming what is wrong.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "asymov/hybrid/planning_pipeline.h"
#include "asymov/plan/plan_json.h"
#include "asymov/plan/plan_validator.h"
#include "bench_gen.h"
#include "test_support.h"

namespace asymov::hybrid {
namespace {

using nlohmann::json;
using testing::source;

std::filesystem::path workDir() {
  static const std::filesystem::path dir = [] {
    auto d = std::filesystem::temp_directory_path() / ("asymov-plan-mutation-" + std::to_string(::getpid()));
    std::filesystem::create_directories(d);
    return d;
  }();
  return dir;
}

// The real plans, made once per process.
struct RealPlan {
  std::string scene, domain, problem;
  std::uint64_t seed = 1;
};

std::map<std::string, RealPlan> realPlanInputs() {
  std::map<std::string, RealPlan> inputs;
  for (const auto& [name, folder, scene] :
       {std::tuple{"b1", "b1", "scene.yaml"}, std::tuple{"b1car", "b1", "scene-carlike.yaml"},
        std::tuple{"b5", "b5", "scene.yaml"}, std::tuple{"b2", "b2", "scene.yaml"}}) {
    const std::string base = std::string("problems/") + folder + "/";
    inputs[name] = {source(base + scene), source(base + "domain.pddl"), source(base + "problem.pddl"), 1};
  }
  inputs["b2"].seed = 9;  // solved in 1-2 s (benchmark_problems_test)
  // B8: B1's scene with batteries (numeric fluents).
  inputs["b8"] = {source("problems/b1/scene.yaml"), source("problems/b8/domain.pddl"),
                  source("problems/b8/problem.pddl"), 1};
  const auto b6 = workDir() / "b6-4-8-4";
  inputs["b6"] = {(b6 / "scene.yaml").string(), (b6 / "domain.pddl").string(), (b6 / "problem.pddl").string(),
                  1};
  return inputs;
}

const json& realPlan(const std::string& name) {
  static std::map<std::string, json> plans;
  auto it = plans.find(name);
  if (it != plans.end()) return it->second;
  const auto inputs = realPlanInputs();
  const RealPlan& in = inputs.at(name);
  if (name == "b6") {
    coordinator::WarehouseSpec spec;
    spec.robots = 4;
    spec.boxes = 8;
    spec.rooms = 4;
    spec.seed = 1;
    EXPECT_TRUE(
        coordinator::writeWarehouse(spec, std::filesystem::path(in.scene).parent_path().string()).isOk());
  }
  PlanningRequest request;
  request.scene_file = in.scene;
  request.domain_file = in.domain;
  request.problem_file = in.problem;
  request.world.seed = in.seed;
  request.time_limit = 120;
  const PlanningResult r = runPlanningPipeline(request);
  EXPECT_TRUE(r.plan.has_value()) << name << ": " << r.status.toString() << "\n" << r.diagnostics;
  return plans[name] = r.plan ? plan::planToJson(*r.plan) : json();
}

struct Outcome {
  bool input_error = false;
  bool valid = false;
  std::string text;  // diagnostics of an input error, or the validator's errors
};

Outcome validate(const json& doc, const std::string& file_name, const plan::ValidationOptions& options) {
  const auto path = workDir() / (file_name + ".json");
  std::ofstream(path) << doc.dump(1) << "\n";
  Diagnostics diagnostics;
  auto report = plan::validatePlanFile(path.string(), options, diagnostics);
  Outcome o;
  if (!report.isOk()) {
    o.input_error = true;
    o.text = diagnostics.toString() + report.status().toString();
  } else {
    o.valid = report->valid;
    o.text = report->toString();
  }
  return o;
}

// --- edits of a plan document ---------------------------------------------------------------------

json& action(json& doc, const std::string& pddl_prefix) {
  for (auto& a : doc["actions"])
    if (a["pddl"].get<std::string>().rfind(pddl_prefix, 0) == 0) return a;
  ADD_FAILURE() << "no action " << pddl_prefix;
  static json none;
  return none = json::object();
}

json& waypoints(json& doc, const std::string& pddl_prefix) {
  return action(doc, pddl_prefix)["motions"][0]["waypoints"];
}

json& body(json& doc, const std::string& name) {
  for (auto& b : doc["bodies"])
    if (b["name"] == name) return b;
  ADD_FAILURE() << "no body " << name;
  static json none;
  return none = json::object();
}

json& obstacle(json& doc, const std::string& name) {
  for (auto& o : doc["obstacles"])
    if (o["name"] == name) return o;
  ADD_FAILURE() << "no obstacle " << name;
  static json none;
  return none = json::object();
}

void eraseNamed(json& array, const std::string& key, const std::string& value) {
  for (std::size_t i = 0; i < array.size(); ++i) {
    if (array[i][key] == value) {
      array.erase(i);
      return;
    }
  }
  ADD_FAILURE() << "nothing with " << key << " = " << value;
}

// The motion's times squeezed towards its start by `factor` (the action ends as before).
void compress(json& doc, const std::string& pddl_prefix, double factor) {
  json& wps = waypoints(doc, pddl_prefix);
  const double t0 = wps[0][0].get<double>();
  for (auto& w : wps) w[0] = t0 + (w[0].get<double>() - t0) / factor;
}

// The motion's positions scaled about its start (yaws kept): its end falls `short_by` metres short.
void shorten(json& doc, const std::string& pddl_prefix, double short_by) {
  json& wps = waypoints(doc, pddl_prefix);
  const double x0 = wps[0][1].get<double>(), y0 = wps[0][2].get<double>();
  const json& last = wps.back();
  const double length = std::hypot(last[1].get<double>() - x0, last[2].get<double>() - y0);
  const double k = (length - short_by) / length;
  for (auto& w : wps) {
    w[1] = x0 + (w[1].get<double>() - x0) * k;
    w[2] = y0 + (w[2].get<double>() - y0) * k;
  }
}

void shiftTimes(json& a, double dt) {
  a["start"] = a["start"].get<double>() + dt;
  a["end"] = a["end"].get<double>() + dt;
  if (a.contains("motions"))
    for (auto& m : a["motions"])
      for (auto& w : m["waypoints"]) w[0] = w[0].get<double>() + dt;
}

void setInterval(json& a, double start, double end) {
  a["start"] = start;
  a["end"] = end;
}

// Centre of an obstacle's first shape.
std::pair<double, double> centreOf(const json& o) {
  return {o["shapes"][0]["offset"][0].get<double>(), o["shapes"][0]["offset"][1].get<double>()};
}

struct Mutation {
  std::string name;  // test name
  std::string plan;  // b1, b1car, b2, b5, b6
  std::function<void(json&)> edit;
  std::string reason;           // must appear in the rejection
  bool self_contained = false;  // asymov validate --self-contained
  std::string scene_override;   // asymov validate --scene
};

std::vector<Mutation> mutations() {
  std::vector<Mutation> m;
  auto add = [&](std::string name, std::string plan, std::function<void(json&)> edit, std::string reason,
                 bool self_contained = false) {
    m.push_back({std::move(name), std::move(plan), std::move(edit), std::move(reason), self_contained, {}});
  };
  // 1. Motion limits.
  add(
      "B5MotionCompressed100x", "b5", [](json& d) { compress(d, "(goto f1 p_key_f1 p_door_f1", 100); },
      "f1 moves at");
  add(
      "B5MotionCompressed100xTurnsTooFast", "b5",
      [](json& d) { compress(d, "(goto f1 p_init_f1 p_key_f1", 100); }, "above its max_yaw_rate");
  add(
      "B1CarryCompressed100x", "b1", [](json& d) { compress(d, "(goto f1-fb", 100); }, "above its max_speed");
  add(
      "B6MotionCompressed3x", "b6", [](json& d) { compress(d, "(goto r3-b4", 3); }, "above its max_speed");
  add(
      "B5SpeedLimitRaisedToHideSpeeding", "b5",
      [](json& d) {
        compress(d, "(goto f1 p_key_f1 p_door_f1", 100);
        body(d, "f1")["max_speed"] = 100.0;
        body(d, "f1")["max_yaw_rate"] = 100.0;
      },
      "max_speed 100.000 differs from the scene's 1.000");
  add(
      "B5SpeedLimitMissingInVersion2", "b5", [](json& d) { body(d, "f1").erase("max_speed"); },
      "/bodies/0/max_speed: missing required field");
  add(
      "B1CarLikeSteeringClaimedHolonomic", "b1car",
      [](json& d) {
        body(d, "f1")["steering"] = "holonomic";
        body(d, "f1").erase("turning_radius");
      },
      "steering 'holonomic' differs from the scene's 'reeds_shepp'");
  add(
      "B1CarLikeTurnsSharperThanItsRadius", "b1car",
      [](json& d) { shorten(d, "(goto f2 p_ta_ti_fb_f2", 3.0); }, "below its turning_radius", true);
  add(
      "B1CarLikeDrivesSideways", "b1car",
      [](json& d) {
        for (auto& w : waypoints(d, "(goto f2 p_ta_ti_fb_f2")) w[3] = w[3].get<double>() + M_PI / 2;
      },
      "moves sideways", true);
  add(
      "B1CarLikeTurnsOnTheSpot", "b1car",
      [](json& d) {
        json& wps = waypoints(d, "(goto f2 p_ta_ti_fb_f2");
        json first = wps[0];
        json turned = first;
        turned[0] = first[0].get<double>() + 0.2;
        turned[3] = first[3].get<double>() + 0.1;
        json back = first;
        back[0] = first[0].get<double>() + 0.4;
        for (std::size_t i = 1; i < wps.size(); ++i) wps[i][0] = wps[i][0].get<double>() + 0.4;
        wps.insert(wps.begin() + 1, back);
        wps.insert(wps.begin() + 1, turned);
        action(d, "(goto f2 p_ta_ti_fb_f2")["end"] = wps.back()[0];
      },
      "turns on the spot", true);
  add(
      "B5SteeringClaimedCarLike", "b5",
      [](json& d) {
        body(d, "f1")["steering"] = "reeds_shepp";
        body(d, "f1")["turning_radius"] = 50.0;
      },
      "(car-like)", true);
  // 2. Kinds from the PDDL action's effects on `on`.
  add(
      "B5GraspRelabelledUngrasp", "b5", [](json& d) { action(d, "(grasp f1 box1")["kind"] = "ungrasp"; },
      "kind is \"ungrasp\" but its PDDL action f1 takes box1");
  add(
      "B5OpenDoorRelabelledGrasp", "b5",
      [](json& d) {
        json& a = action(d, "(open-door");
        a["kind"] = "grasp";
        a.erase("places");
        a["object"] = "box1";
      },
      "kind is \"grasp\" but its PDDL action changes no 'on' fact");
  add(
      "B5GotoRelabelledSymbolic", "b5",
      [](json& d) {
        json& a = action(d, "(goto f1 p_door_f1");
        a["kind"] = "symbolic";
        a.erase("motions");
      },
      "kind is \"symbolic\" but its PDDL action moves f1 from p_door_f1 to p_ti_ta_box1_f1");
  add(
      "B1UngraspRelabelledGrasp", "b1", [](json& d) { action(d, "(ungrasp f1 fb")["kind"] = "grasp"; },
      "kind is \"grasp\" but its PDDL action f1 puts fb down");
  add(
      "B1GraspByTheWrongRobot", "b1", [](json& d) { action(d, "(grasp f1 fb")["robot"] = "f2"; },
      "says f2 / fb but its PDDL action f1 takes fb");
  add(
      "B1MotionOfTheWrongBody", "b1", [](json& d) { action(d, "(goto f1-fb")["motions"][0]["body"] = "f1"; },
      "the motion moves body 'f1' but its PDDL action moves f1-fb");
  add(
      "B6CarriedBoxDropped", "b6",
      [](json& d) { action(d, "(goto r3-b4")["motions"][0]["carried"] = json::array(); },
      "the motion's carried objects differ from what r3-b4 holds");
  // 3. Symbolic actions: robot and place.
  add(
      "B5SymbolicActionWhileDriving", "b5",
      [](json& d) {
        const json& drive = action(d, "(goto f1 p_key_f1 p_door_f1");
        const double mid = (drive["start"].get<double>() + drive["end"].get<double>()) / 2;
        setInterval(action(d, "(take-key"), mid, mid + 1);
      },
      "f1 must be at rest during");
  add(
      "B5RobotTwoMetresShortOfTheDoorArea", "b5",
      [](json& d) { shorten(d, "(goto f1 p_key_f1 p_door_f1", 2.0); }, "m outside region door_area");
  add(
      "B5PlaceRecordedElsewhere", "b5",
      [](json& d) {
        json& place = action(d, "(open-door")["places"][0];
        place["xmin"] = 14.0, place["xmax"] = 16.0;
      },
      "place p_door_f1: region door_area [14.000, 16.000]");
  add(
      "B5PlaceMovedAwayFromTheRobot", "b5",
      [](json& d) {
        json& place = action(d, "(open-door")["places"][0];
        place["xmin"] = 14.0, place["xmax"] = 16.0;
      },
      "m outside region door_area", true);
  add(
      "B5PlaceDeleted", "b5", [](json& d) { action(d, "(open-door").erase("places"); },
      "the plan records no place p_door_f1 / door_area");
  add(
      "B5PlaceOfAnotherPosition", "b5",
      [](json& d) { action(d, "(open-door")["places"][0]["position"] = "p_key_f1"; },
      "place p_key_f1 / door_area is no specific position");
  add(
      "B5SymbolicActionByAnObject", "b5", [](json& d) { action(d, "(take-key")["robot"] = "box1"; },
      "acting robot 'box1' is not a robot");
  // 4. Causal order.
  add(
      "B5TakeKeyRetimedAfterOpenDoor", "b5",
      [](json& d) {
        const double end = action(d, "(open-door")["end"].get<double>();
        setInterval(action(d, "(take-key"), end, end + 1);
      },
      "before action 1 (take-key f1 p_key_f1) ends");
  add(
      "B5LeavesTheDoorWhileOpeningIt", "b5",
      [](json& d) {
        const json& open = action(d, "(open-door");
        const double mid = (open["start"].get<double>() + open["end"].get<double>()) / 2;
        json& leave = action(d, "(goto f1 p_door_f1");
        shiftTimes(leave, mid - leave["start"].get<double>());
      },
      "which makes its precondition (on f1 p_door_f1) false");
  add(
      "B5GraspBeforeTheApproachEnds", "b5", [](json& d) { shiftTimes(action(d, "(grasp f1 box1"), -2.0); },
      "before action 4 (goto f1 p_door_f1 p_ti_ta_box1_f1 ti) ends");
  add(
      "B1ConcurrentGraspBeforeItsApproach", "b1",
      [](json& d) { shiftTimes(action(d, "(grasp f2 bb"), -4.0); },
      "makes its precondition (on f2 p_ti_ta_bb_f2) true");
  add(
      "B6PutDownBeforeArriving", "b6", [](json& d) { shiftTimes(action(d, "(ungrasp r2 b5"), -3.0); },
      "makes its precondition (on r2-b5 p_ta_ti_r2-b5_goal-b5) true");
  // 5. The world of the plan against the scene and the problem.
  add(
      "B5ObstacleDeleted", "b5", [](json& d) { eraseNamed(d["obstacles"], "name", "wall-middle"); },
      "obstacle wall-middle of the scene is missing from the plan");
  add(
      "B5DoorDeleted", "b5", [](json& d) { eraseNamed(d["obstacles"], "name", "d1"); },
      "obstacle d1 of the scene is missing from the plan");
  add(
      "B5DoorNeverOpens", "b5", [](json& d) { obstacle(d, "d1").erase("absent_when"); },
      "collides with obstacle d1", true);
  add(
      "B5DoorConditionChanged", "b5",
      [](json& d) { obstacle(d, "d1")["absent_when"] = "(have-magnetic-key f1)"; },
      "absent_when '(have-magnetic-key f1)' differs from the scene's '(door-open d1)'");
  add(
      "B5WallThinned", "b5", [](json& d) { obstacle(d, "wall-north")["shapes"][0]["size"][1] = 0.01; },
      "obstacle wall-north: its shapes differ");
  add(
      "B5ObstacleAdded", "b5",
      [](json& d) {
        json o = obstacle(d, "wall-south");
        o["name"] = "pillar";
        o["shapes"][0]["size"] = json::array({0.1, 0.1, 1.0});
        o["shapes"][0]["offset"] = json::array({19.5, 9.5, 0.5, 0.0});
        d["obstacles"].push_back(o);
      },
      "obstacle pillar of the plan is not in the scene");
  add(
      "B5GoalDeleted", "b5", [](json& d) { d["goals"] = json::array(); },
      "asks box1 inside region goal but the plan has no such goal region");
  add(
      "B5GoalMoved", "b5", [](json& d) { d["goals"][0]["xmin"] = 1.0; }, "goal region of box1 is not a goal");
  add(
      "B1GoalOfAnotherBody", "b1", [](json& d) { d["goals"][0]["body"] = "bb"; },
      "asks fb inside region goal but the plan has no such goal region");
  add(
      "B5WorkspaceEnlarged", "b5", [](json& d) { d["workspace"]["xmax"] = 40.0; }, "workspace [");
  add(
      "B5CrateStartsElsewhere", "b5", [](json& d) { body(d, "box1")["initial"][0] = 6.0; },
      "object box1: initial pose (6.000, 2.500, 0.000) differs from the scene's (5.000, 2.500, 0.000)");
  add(
      "B5CratePlacedInsideAWall", "b5",
      [](json& d) {
        const auto [x, y] = centreOf(obstacle(d, "wall-middle"));
        body(d, "box1")["initial"] = json::array({x, y, 0.0});
      },
      "at rest: box1 collides with obstacle wall-middle", true);
  add(
      "B1CrateUnderAWaitingForkLift", "b1",
      [](json& d) { body(d, "bb")["initial"] = body(d, "f1")["initial"]; }, "at rest: f1 collides with bb",
      true);
  add(
      "B5RobotShrunk", "b5",
      [](json& d) {
        body(d, "f1")["shapes"][0]["size"] = json::array({0.1, 0.1, 0.1});
      },
      "robot f1: its shapes differ from the scene's");
  add(
      "B1GraspTransformChanged", "b1",
      [](json& d) {
        for (auto& g : d["grasps"])
          if (g["robot"] == "f1" && g["object"] == "fb") g["object_in_robot"][0] = 0.5;
      },
      "grasp f1/fb: object_in_robot differs from the scene's");
  add(
      "B1GraspDeleted", "b1", [](json& d) { d["grasps"].erase(d["grasps"].size() - 1); },
      "of the scene is missing from the plan");
  add(
      "B6BodyAddedThatTheSceneLacks", "b6",
      [](json& d) {
        json extra = body(d, "b1");
        extra["name"] = "b99";
        extra["initial"] = json::array({0.9, 0.9, 0.0});
        extra["final"] = extra["initial"];
        d["bodies"].push_back(extra);
      },
      "body b99 of the plan is not in the scene");
  add(
      "B6RobotFasterInTheFile", "b6", [](json& d) { body(d, "r1")["max_speed"] = 10.0; },
      "robot r1: max_speed 10.000 differs from the scene's");
  add(
      "B2HomeGoalDeleted", "b2", [](json& d) { d.erase("goal_poses"); },
      "asks f1 back at its initial pose but the plan has no such goal pose");
  add(
      "B2HomeGoalLoosened", "b2", [](json& d) { d["goal_poses"][0]["position_tolerance"] = 5.0; },
      "goal pose of f1 allows 5.000 m / 0.001 rad around its initial pose, looser than the problem's");
  add(
      "B2HomeGoalElsewhere", "b2", [](json& d) { d["goal_poses"][0]["pose"][1] = 1.0; },
      "goal pose of f1 is not a goal of the problem");
  add(
      "B5SceneFileIsADevice", "b5", [](json& d) { d["scene_file"] = "/dev/zero"; },
      "world: the scene /dev/zero is not a regular file");
  // Older checks, on the real plans.
  add(
      "B5Teleport", "b5", [](json& d) { waypoints(d, "(goto f1 p_door_f1")[0][1] = 9.0; }, "jump of");
  add(
      "B5IpcPlanSwapped", "b5",
      [](json& d) {
        std::string ipc;
        std::vector<std::string> lines;
        for (const auto& a : d["actions"]) lines.push_back(a["pddl"].get<std::string>());
        std::swap(lines[1], lines[3]);
        for (const auto& l : lines) ipc += l + "\n";
        d["ipc_plan"] = ipc;
      },
      "ipc_plan step 1 (open-door f1 p_door_f1 d1) differs");
  add(
      "B5FinalPoseForged", "b5", [](json& d) { body(d, "box1")["final"][0] = 3.0; }, "final: box1 ends at");
  add(
      "B5OpenDoorAtTheKeyStation", "b5",
      [](json& d) {
        json& a = action(d, "(open-door");
        a["pddl"] = "(open-door f1 p_key_f1 d1)";
      },
      "symbolic:");
  // Numeric fluents: a recharge of F2's battery moved onto the next motion that battery drives.
  add(
      "B8RechargeOverlapsAMotionOfItsBattery", "b8",
      [](json& d) {
        auto& actions = d["actions"];
        for (std::size_t i = 0; i < actions.size(); ++i) {
          if (actions[i]["pddl"].get<std::string>().rfind("(recharge f2", 0) != 0) continue;
          for (std::size_t k = i + 1; k < actions.size(); ++k) {
            const std::string pddl = actions[k]["pddl"];
            if (actions[k]["kind"] != "goto" || pddl.find(" f2)") == std::string::npos) continue;
            actions[i]["start"] = actions[k]["start"];
            actions[i]["end"] = actions[k]["end"];
            return;
          }
        }
        ADD_FAILURE() << "no recharge of f2 followed by a motion on its battery";
      },
      "while the other uses it");
  // --scene: a plan checked against another scene than its own.
  m.push_back({"B5AgainstTheSceneOfB1", "b5", [](json&) {},
               "obstacle beam of the scene is missing from the plan", false,
               source("problems/b1/scene.yaml")});
  return m;
}

void PrintTo(const Mutation& m, std::ostream* os) { *os << m.name << " of " << m.plan; }

class PlanMutationTest : public ::testing::TestWithParam<Mutation> {};

TEST_P(PlanMutationTest, IsRejectedWithItsReason) {
  const Mutation& mutation = GetParam();
  const json& original = realPlan(mutation.plan);
  ASSERT_FALSE(original.is_null());
  json doc = original;
  mutation.edit(doc);
  if (mutation.scene_override.empty()) {
    ASSERT_TRUE(doc != original) << "the mutation changed nothing";
  }
  plan::ValidationOptions options;
  options.self_contained = mutation.self_contained;
  options.scene_file = mutation.scene_override;
  const Outcome o = validate(doc, mutation.name, options);
  EXPECT_FALSE(!o.input_error && o.valid) << mutation.name << " was accepted";
  EXPECT_NE(o.text.find(mutation.reason), std::string::npos)
      << mutation.name << ": expected a reason containing \"" << mutation.reason << "\", got:\n"
      << o.text;
}

INSTANTIATE_TEST_SUITE_P(Semantic, PlanMutationTest, ::testing::ValuesIn(mutations()),
                         [](const ::testing::TestParamInfo<Mutation>& info) { return info.param.name; });

// The unmutated real plans pass, against their files and self-contained.
class RealPlanTest : public ::testing::TestWithParam<std::string> {};

TEST_P(RealPlanTest, PassesTheValidator) {
  const json& doc = realPlan(GetParam());
  ASSERT_FALSE(doc.is_null());
  for (bool self_contained : {false, true}) {
    plan::ValidationOptions options;
    options.self_contained = self_contained;
    const Outcome o = validate(doc, "real-" + GetParam(), options);
    EXPECT_FALSE(o.input_error) << o.text;
    EXPECT_TRUE(o.valid) << GetParam() << (self_contained ? " (self-contained)" : "") << ":\n" << o.text;
  }
}

TEST_P(RealPlanTest, CarriesTheRobotsLimitsAndThePlacesOfItsSymbolicActions) {
  const json& doc = realPlan(GetParam());
  ASSERT_FALSE(doc.is_null());
  EXPECT_EQ(doc["version"], plan::kPlanFormatVersion);
  for (const auto& b : doc["bodies"]) {
    if (b["kind"] != "robot") continue;
    EXPECT_GT(b["max_speed"].get<double>(), 0) << b["name"];
    EXPECT_GT(b["max_yaw_rate"].get<double>(), 0) << b["name"];
    EXPECT_EQ(b["steering"], GetParam() == "b1car" ? "reeds_shepp" : "holonomic") << b["name"];
  }
  for (const auto& a : doc["actions"]) {
    if (a["kind"] != "symbolic") continue;
    if (GetParam() == "b8") {  // B8 recharges at a charger that is no specific position: no place
      EXPECT_TRUE(!a.contains("places") || a["places"].empty()) << a["pddl"];
      continue;
    }
    EXPECT_EQ(a["robot"], "f1") << a["pddl"];  // B5's take-key and open-door
    ASSERT_EQ(a["places"].size(), 1u) << a["pddl"];
  }
}

INSTANTIATE_TEST_SUITE_P(Planner, RealPlanTest, ::testing::Values("b1", "b1car", "b2", "b5", "b6", "b8"));

TEST(RealPlans, B6PlanIsConcurrent) {
  const json& doc = realPlan("b6");
  ASSERT_FALSE(doc.is_null());
  int overlapping = 0;
  const auto& a = doc["actions"];
  for (std::size_t i = 0; i < a.size(); ++i)
    for (std::size_t j = i + 1; j < a.size(); ++j)
      overlapping += a[i]["start"].get<double>() < a[j]["end"].get<double>() - 1e-6 &&
                     a[j]["start"].get<double>() < a[i]["end"].get<double>() - 1e-6;
  EXPECT_GT(overlapping, 0);
}

// A version-1 file (no limits, no places) is still read and checked.
TEST(RealPlans, Version1FileOfB5IsStillReadAndValid) {
  json doc = realPlan("b5");
  ASSERT_FALSE(doc.is_null());
  doc["version"] = 1;
  for (auto& b : doc["bodies"])
    for (const char* key : {"max_speed", "max_yaw_rate", "steering", "turning_radius"}) b.erase(key);
  for (auto& a : doc["actions"]) {
    a.erase("places");
    if (a["kind"] == "symbolic") a.erase("robot");
  }
  const Outcome o = validate(doc, "version-1", {});
  EXPECT_FALSE(o.input_error) << o.text;
  EXPECT_TRUE(o.valid) << o.text;
}

}  // namespace
}  // namespace asymov::hybrid
