// Scene loading: the valid format, and every kind of error reported as file:line:col with all of
// them collected at once.
#include "asymov/geometry/scene_loader.h"

#include <gtest/gtest.h>

#include <fstream>
#include <random>
#include <sstream>
#include <string>

namespace asymov::geometry {
namespace {

// A small valid scene; tests patch it with string replacements.
const char* kBase = R"(format: 1
bounds: {x: [0, 10], y: [0, 6]}
obstacles:
  - name: wall
    wall: {along_x: 5, from: 0, to: 6, openings: [[2, 4]]}
robots:
  - name: r1
    steering: reeds_shepp
    turning_radius: 1.5
    initial: [1, 1, pi/2]
    shapes:
      - {part: body, box: [1.0, 0.6, 1.0], at: [0, 0]}
      - {part: forks, box: [0.8, 0.4, 0.1], at: [0.9, 0]}
objects:
  - name: crate
    initial: [8, 3, 0]
    placement_regions: [dock]
    shapes:
      - {box: [0.6, 0.6, 0.5], at: [0, 0]}
grasps:
  - {robot: r1, object: crate, object_in_robot: [0.85, 0, 0], overlap_parts: [forks]}
regions:
  - {name: dock, x: [7, 9], y: [1, 5]}
  - {name: station, center: [1, 5], size: [1, 1]}
named_configurations:
  home: [1, 1, 0]
)";

struct Loaded {
  StatusOr<Scene> scene;
  Diagnostics diagnostics;
  std::string text() const { return diagnostics.toString(); }
};

Loaded load(const std::string& yaml) {
  Diagnostics d;
  auto scene = loadSceneFromString(yaml, "test.yaml", d);
  return {std::move(scene), std::move(d)};
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto pos = text.find(from);
  EXPECT_NE(pos, std::string::npos) << from;
  if (pos != std::string::npos) text.replace(pos, from.size(), to);
  return text;
}

bool hasDiagnostic(const Diagnostics& d, int line, const std::string& fragment) {
  for (const auto& item : d.items()) {
    if (item.file == "test.yaml" && item.line == line && item.message.find(fragment) != std::string::npos)
      return true;
  }
  return false;
}

TEST(SceneLoader, LoadsTheValidScene) {
  auto r = load(kBase);
  ASSERT_TRUE(r.scene.isOk()) << r.text();
  const Scene& s = *r.scene;
  EXPECT_EQ(s.bounds, (Bounds2{0, 10, 0, 6}));
  ASSERT_EQ(s.obstacles.size(), 1u);
  ASSERT_EQ(s.obstacles[0].shapes.size(), 2u);  // the wall minus its opening
  EXPECT_DOUBLE_EQ(s.obstacles[0].shapes[0].offset.x, 5.0);
  EXPECT_DOUBLE_EQ(s.obstacles[0].shapes[0].offset.y, 1.0);
  EXPECT_DOUBLE_EQ(s.obstacles[0].shapes[0].size_y, 2.0);
  EXPECT_DOUBLE_EQ(s.obstacles[0].shapes[0].size_x, 0.2);
  EXPECT_DOUBLE_EQ(s.obstacles[0].shapes[1].offset.y, 5.0);
  const RobotModel* r1 = s.robot("r1");
  ASSERT_NE(r1, nullptr);
  EXPECT_EQ(r1->steering, Steering::kReedsShepp);
  EXPECT_DOUBLE_EQ(r1->turning_radius, 1.5);
  EXPECT_NEAR(r1->initial.yaw, M_PI / 2, 1e-12);
  ASSERT_EQ(r1->shapes.size(), 2u);
  EXPECT_EQ(r1->shapes[1].part, "forks");
  EXPECT_DOUBLE_EQ(r1->shapes[1].offset.z, 0.05);  // [x, y] rests the shape on the floor
  EXPECT_DOUBLE_EQ(r1->shapes[0].offset.z, 0.5);
  ASSERT_NE(s.grasp("r1", "crate"), nullptr);
  EXPECT_EQ(s.grasp("r1", "crate")->overlap_parts, std::vector<std::string>{"forks"});
  EXPECT_EQ(s.grasp("crate", "r1"), nullptr);
  const Region* station = s.region("station");
  ASSERT_NE(station, nullptr);
  EXPECT_DOUBLE_EQ(station->xmin, 0.5);
  EXPECT_DOUBLE_EQ(station->ymax, 5.5);
  ASSERT_NE(s.namedConfiguration("home"), nullptr);
  EXPECT_DOUBLE_EQ(s.namedConfiguration("home")->x, 1.0);
}

TEST(SceneLoader, UnknownKeyNamesFileLineAndColumn) {
  auto r =
      load(replaced(kBase, "    steering: reeds_shepp\n", "    steering: reeds_shepp\n    colour: red\n"));
  ASSERT_FALSE(r.scene.isOk());
  EXPECT_EQ(r.scene.status().code(), StatusCode::kInvalidArgument);
  ASSERT_EQ(r.diagnostics.size(), 1u) << r.text();
  EXPECT_EQ(r.diagnostics.items()[0].toString().substr(0, 46),
            "test.yaml:9:5: unknown key 'colour' in a robot");
}

TEST(SceneLoader, MissingField) {
  auto r = load(replaced(kBase, "    initial: [1, 1, pi/2]\n", ""));
  ASSERT_FALSE(r.scene.isOk());
  EXPECT_TRUE(hasDiagnostic(r.diagnostics, 7, "missing field 'initial' in robot 'r1'")) << r.text();
}

TEST(SceneLoader, NegativeSize) {
  auto r = load(replaced(kBase, "box: [0.6, 0.6, 0.5]", "box: [0.6, -0.6, 0.5]"));
  ASSERT_FALSE(r.scene.isOk());
  EXPECT_TRUE(hasDiagnostic(r.diagnostics, 19, "object 'crate' shape 0 box sizes must be > 0")) << r.text();
}

TEST(SceneLoader, NegativeTurningRadiusAndBadSteering) {
  auto r =
      load(replaced(replaced(kBase, "turning_radius: 1.5", "turning_radius: -2"), "reeds_shepp", "tank"));
  ASSERT_FALSE(r.scene.isOk());
  EXPECT_TRUE(hasDiagnostic(r.diagnostics, 8, "steering must be 'holonomic' or 'reeds_shepp', got 'tank'"))
      << r.text();
  EXPECT_TRUE(hasDiagnostic(r.diagnostics, 9, "turning_radius must be > 0, got -2")) << r.text();
}

TEST(SceneLoader, ReedsSheppNeedsATurningRadius) {
  auto r = load(replaced(kBase, "    turning_radius: 1.5\n", ""));
  ASSERT_FALSE(r.scene.isOk());
  EXPECT_TRUE(hasDiagnostic(r.diagnostics, 7, "missing field 'turning_radius' in robot 'r1'")) << r.text();
}

TEST(SceneLoader, UnknownReferences) {
  std::string text = replaced(kBase, "object: crate,", "object: barrel,");
  text = replaced(text, "placement_regions: [dock]", "placement_regions: [dock, harbour]");
  text = replaced(text, "overlap_parts: [forks]", "overlap_parts: [forks, mast]");
  auto r = load(text);
  ASSERT_FALSE(r.scene.isOk());
  EXPECT_TRUE(hasDiagnostic(r.diagnostics, 21, "grasp r1/barrel: unknown object 'barrel'")) << r.text();
  EXPECT_TRUE(hasDiagnostic(r.diagnostics, 21, "robot 'r1' has no part 'mast'")) << r.text();
  EXPECT_TRUE(hasDiagnostic(r.diagnostics, 17, "object 'crate': unknown placement region 'harbour'"))
      << r.text();
  EXPECT_EQ(r.diagnostics.size(), 3u) << r.text();
}

TEST(SceneLoader, UnknownGraspRobot) {
  auto r = load(replaced(kBase, "{robot: r1, object: crate", "{robot: r9, object: crate"));
  ASSERT_FALSE(r.scene.isOk());
  EXPECT_TRUE(hasDiagnostic(r.diagnostics, 21, "grasp r9/crate: unknown robot 'r9'")) << r.text();
}

TEST(SceneLoader, RobotStartingInCollisionWithObjectNamesBoth) {
  auto r = load(replaced(kBase, "initial: [8, 3, 0]", "initial: [1.2, 1.2, 0]"));
  ASSERT_FALSE(r.scene.isOk());
  EXPECT_TRUE(hasDiagnostic(r.diagnostics, 16, "object 'crate' starts in collision with robot 'r1'"))
      << r.text();
}

TEST(SceneLoader, BodyStartingInCollisionWithObstacleNamesBoth) {
  auto r = load(replaced(kBase, "initial: [1, 1, pi/2]", "initial: [5, 1, pi/2]"));
  ASSERT_FALSE(r.scene.isOk());
  EXPECT_TRUE(hasDiagnostic(r.diagnostics, 10, "robot 'r1' starts in collision with obstacle 'wall'"))
      << r.text();
}

TEST(SceneLoader, ForksUnderTheirObjectAtStartAreAllowed) {
  // r1 faces the crate with its forks under it (the grasp pose): allowed, since r1 may grasp it.
  auto r = load(replaced(kBase, "initial: [1, 1, pi/2]", "initial: [7.15, 3, 0]"));
  EXPECT_TRUE(r.scene.isOk()) << r.text();
}

TEST(SceneLoader, BodyOutsideTheBounds) {
  auto r = load(replaced(kBase, "initial: [8, 3, 0]", "initial: [9.9, 3, 0]"));
  ASSERT_FALSE(r.scene.isOk());
  EXPECT_TRUE(hasDiagnostic(r.diagnostics, 16,
                            "object 'crate' at its initial pose (9.9, 3, 0) is not inside the bounds"))
      << r.text();
}

TEST(SceneLoader, GraspOverlappingTheRobotBody) {
  auto r = load(replaced(kBase, "object_in_robot: [0.85, 0, 0]", "object_in_robot: [0.7, 0, 0]"));
  ASSERT_FALSE(r.scene.isOk());
  EXPECT_TRUE(hasDiagnostic(r.diagnostics, 21,
                            "grasp r1/crate: object 'crate' at (0.7, 0, 0) collides with robot 'r1' "
                            "outside its overlap parts (forks)"))
      << r.text();
}

TEST(SceneLoader, DuplicateNames) {
  auto r = load(replaced(kBase, "  - name: crate", "  - name: r1"));
  ASSERT_FALSE(r.scene.isOk());
  EXPECT_TRUE(hasDiagnostic(r.diagnostics, 15, "object name 'r1' is already used (line 7)")) << r.text();
}

TEST(SceneLoader, WrongTypesAndShapeKinds) {
  std::string text = replaced(kBase, "initial: [8, 3, 0]", "initial: [8, three, 0]");
  text = replaced(text, "{part: body, box: [1.0, 0.6, 1.0], at: [0, 0]}",
                  "{part: body, box: [1.0, 0.6, 1.0], sphere: {radius: 1}}");
  auto r = load(text);
  ASSERT_FALSE(r.scene.isOk());
  EXPECT_TRUE(hasDiagnostic(r.diagnostics, 16, "object 'crate' initial must be a number, got 'three'"))
      << r.text();
  EXPECT_TRUE(hasDiagnostic(r.diagnostics, 12,
                            "must have exactly one of box, cylinder, sphere, mesh, octomap (has 2)"))
      << r.text();
}

TEST(SceneLoader, ReportsAllErrorsAtOnce) {
  std::string text = replaced(kBase, "turning_radius: 1.5", "turning_radius: 0");
  text = replaced(text, "box: [0.6, 0.6, 0.5]", "box: [0.6, 0.6]");
  text = replaced(text, "  - {name: dock, x: [7, 9], y: [1, 5]}", "  - {name: dock, x: [9, 7], y: [1, 5]}");
  text = replaced(text, "format: 1", "format: 1\nextra: true");
  auto r = load(text);
  ASSERT_FALSE(r.scene.isOk());
  EXPECT_TRUE(hasDiagnostic(r.diagnostics, 2, "unknown key 'extra' in the scene")) << r.text();
  EXPECT_TRUE(hasDiagnostic(r.diagnostics, 10, "turning_radius must be > 0")) << r.text();
  EXPECT_TRUE(hasDiagnostic(r.diagnostics, 20, "box [length, width, height] must be a list of 3 numbers"))
      << r.text();
  EXPECT_TRUE(hasDiagnostic(r.diagnostics, 24, "region 'dock' x must be [min, max] with min <= max"))
      << r.text();
  EXPECT_GE(r.diagnostics.size(), 4u);
}

// Regression: a robot with a bad setting was dropped, so every grasp naming it also reported
// "unknown robot" and its start collisions went unchecked.
TEST(SceneLoader, BadSettingCausesNoFollowUpErrors) {
  std::string text = replaced(kBase, "steering: reeds_shepp", "steering: tank");
  text = replaced(text, "initial: [8, 3, 0]", "initial: [1.2, 1.2, 0]");
  auto r = load(text);
  ASSERT_FALSE(r.scene.isOk());
  EXPECT_TRUE(hasDiagnostic(r.diagnostics, 8, "steering must be")) << r.text();
  EXPECT_TRUE(hasDiagnostic(r.diagnostics, 16, "object 'crate' starts in collision with robot 'r1'"))
      << r.text();
  EXPECT_EQ(r.diagnostics.size(), 2u) << r.text();
  // A robot whose shapes are bad is left out of the checks, and grasps naming it stay quiet.
  auto bad_shape = load(replaced(kBase, "box: [1.0, 0.6, 1.0]", "box: [1.0, 0.6, 0]"));
  EXPECT_EQ(bad_shape.diagnostics.size(), 1u) << bad_shape.text();
}

TEST(SceneLoader, YamlSyntaxErrorHasALine) {
  auto r = load("bounds: {x: [0, 10], y: [0, 6]}\nrobots: [\n  {name: r1\n");
  ASSERT_FALSE(r.scene.isOk());
  ASSERT_EQ(r.diagnostics.size(), 1u);
  EXPECT_NE(r.diagnostics.items()[0].message.find("YAML syntax error"), std::string::npos);
  EXPECT_GT(r.diagnostics.items()[0].line, 0);
}

TEST(SceneLoader, MissingFileIsNotFound) {
  Diagnostics d;
  auto scene = loadScene("/nonexistent/scene.yaml", d);
  ASSERT_FALSE(scene.isOk());
  EXPECT_EQ(scene.status().code(), StatusCode::kNotFound);
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d.items()[0].file, "/nonexistent/scene.yaml");
}

TEST(SceneLoader, MissingOctomapFile) {
  auto r = load(replaced(kBase, "    wall: {along_x: 5, from: 0, to: 6, openings: [[2, 4]]}\n",
                         "    shapes: [{octomap: missing.bt}]\n"));
  ASSERT_FALSE(r.scene.isOk());
  EXPECT_TRUE(hasDiagnostic(r.diagnostics, 5, "obstacle 'wall' shape 0: octomap file 'missing.bt' not found"))
      << r.text();
}

TEST(SceneLoader, AbsentWhenMustBeAFact) {
  auto r = load(replaced(kBase, "  - name: wall\n", "  - name: wall\n    absent_when: door-open\n"));
  ASSERT_FALSE(r.scene.isOk());
  EXPECT_TRUE(hasDiagnostic(r.diagnostics, 5, "absent_when must be a ground fact")) << r.text();
}

TEST(SceneLoader, AngleExpressions) {
  auto r = load(replaced(kBase, "initial: [1, 1, pi/2]", "initial: {x: 2, y: 3, yaw: -3*pi/4}"));
  ASSERT_TRUE(r.scene.isOk()) << r.text();
  EXPECT_NEAR(r.scene->robot("r1")->initial.yaw, -3 * M_PI / 4, 1e-12);
}

// Regression guard for "never a crash": deterministic mutations of the B1 scene (lines dropped,
// values replaced by wrong types) either load or give diagnostics that all carry a line number.
TEST(SceneLoader, MutatedScenesNeverThrowAndAlwaysNameALine) {
  std::ifstream in(std::string(ASYMOV_PROBLEMS_DIR) + "/b1/scene.yaml");
  ASSERT_TRUE(in.good());
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  std::mt19937 rng(7);
  const char* junk[] = {"-1", "[", "{}", "abc", "[1, 2]", "{x: 1}", "~", "1e999", "\"(x\"", "pi/0"};
  int failed = 0;
  for (int round = 0; round < 150; ++round) {
    std::vector<std::string> mutated = lines;
    const int edits = 1 + static_cast<int>(rng() % 3);
    for (int e = 0; e < edits; ++e) {
      const std::size_t at = rng() % mutated.size();
      std::string& line = mutated[at];
      switch (rng() % 3) {
        case 0:
          mutated.erase(mutated.begin() + static_cast<long>(at));
          break;
        case 1: {  // replace the value after some ':' or ',' with junk
          const std::size_t colon = line.find_first_of(":,", rng() % (line.size() + 1));
          if (colon != std::string::npos)
            line = line.substr(0, colon + 1) + " " + junk[rng() % std::size(junk)];
          break;
        }
        default:
          line.insert(rng() % (line.size() + 1), junk[rng() % std::size(junk)]);
      }
    }
    std::string text;
    for (const auto& l : mutated) text += l + "\n";
    Diagnostics d;
    StatusOr<Scene> scene = invalidArgument("not run");
    ASSERT_NO_THROW(scene = loadSceneFromString(text, "mutated.yaml", d)) << text;
    if (scene.isOk()) continue;
    ++failed;
    ASSERT_FALSE(d.empty()) << text;
    for (const auto& item : d.items()) {
      EXPECT_EQ(item.file, "mutated.yaml");
      EXPECT_GT(item.line, 0) << item.toString() << "\n" << text;
    }
  }
  EXPECT_GT(failed, 50);  // most mutations break the scene
}

// Issue 17: numbers FCL squares (1e154 overflows), pi expressions that overflow and speeds the time
// parameterisation divides by are refused by the loader (file:line:col), before FCL sees them.
TEST(SceneLimits, WallThickness1e155IsAnInputError) {
  auto r = load(replaced(kBase, "bounds: {x: [0, 10], y: [0, 6]}\n",
                         "bounds: {x: [0, 10], y: [0, 6]}\ndefaults: {wall_thickness: 1e155}\n"));
  ASSERT_FALSE(r.scene.isOk());
  ASSERT_FALSE(r.diagnostics.empty());
  EXPECT_EQ(
      r.diagnostics.items()[0].toString(),
      "test.yaml:3:28: wall_thickness must be a finite number within ±1e6 (the scene format's limit), got "
      "1e155");
}

TEST(SceneLimits, HugeBoxSizeIsAnInputError) {
  auto r = load(replaced(kBase, "box: [0.6, 0.6, 0.5]", "box: [0.6, 1e154, 0.5]"));
  ASSERT_FALSE(r.scene.isOk());
  EXPECT_TRUE(hasDiagnostic(r.diagnostics, 19, "must be a finite number within ±1e6")) << r.text();
}

TEST(SceneLimits, WallEndOverflowingThroughPiIsAnInputError) {
  // The literal .inf was refused; 1e308*pi overflowed to infinity after parsing.
  auto r = load(replaced(kBase, "from: 0, to: 6,", "from: 0, to: 1e308*pi,"));
  ASSERT_FALSE(r.scene.isOk());
  EXPECT_TRUE(hasDiagnostic(r.diagnostics, 5, "wall to must be a finite number within ±1e6")) << r.text();
}

TEST(SceneLimits, CoordinatesBeyondTheLimitAreInputErrors) {
  auto r = load(replaced(kBase, "bounds: {x: [0, 10]", "bounds: {x: [-2e6, 10]"));
  ASSERT_FALSE(r.scene.isOk());
  EXPECT_TRUE(hasDiagnostic(r.diagnostics, 2, "bounds x must be a finite number within ±1e6")) << r.text();
}

TEST(SceneLimits, TurningRadiusTooSmallForTheBoundsIsAnInputError) {
  // The wire fuzzer's grow request with a 8e-96 m radius aborted in OMPL's Reeds-Shepp precision
  // asserts; a scene could ask for the same. The bounds are 11.66 m across: at least 1.166e-7 m.
  auto r = load(replaced(kBase, "    turning_radius: 1.5\n", "    turning_radius: 1e-8\n"));
  ASSERT_FALSE(r.scene.isOk());
  EXPECT_TRUE(hasDiagnostic(r.diagnostics, 9, "turning_radius 1e-8 is too small for bounds 11.66"))
      << r.text();
  EXPECT_TRUE(load(replaced(kBase, "    turning_radius: 1.5\n", "    turning_radius: 2e-7\n")).scene.isOk());
}

TEST(SceneLimits, MaxSpeedOutsideItsRangeIsAnInputError) {
  for (const char* speed : {"1000", "1e-300"}) {
    auto r = load(replaced(kBase, "    turning_radius: 1.5\n",
                           std::string("    turning_radius: 1.5\n    max_speed: ") + speed + "\n"));
    ASSERT_FALSE(r.scene.isOk()) << speed;
    EXPECT_TRUE(
        hasDiagnostic(r.diagnostics, 10, "max_speed must be in [0.001, 100], got " + std::string(speed)))
        << r.text();
  }
  // 1e9 (issue 17's exit 50) is beyond every number's limit already.
  auto huge =
      load(replaced(kBase, "    turning_radius: 1.5\n", "    turning_radius: 1.5\n    max_speed: 1e9\n"));
  EXPECT_TRUE(hasDiagnostic(huge.diagnostics, 10, "max_speed must be a finite number within ±1e6"))
      << huge.text();
  auto ok =
      load(replaced(kBase, "    turning_radius: 1.5\n", "    turning_radius: 1.5\n    max_speed: 100\n"));
  EXPECT_TRUE(ok.scene.isOk()) << ok.text();
}

TEST(SceneLimits, DeeplyNestedYamlIsASyntaxErrorNotACrash) {
  // yaml-cpp's own depth guard refuses it; the loader reports it with its position.
  auto r = load("format: 1\nbounds: " + std::string(100000, '[') + std::string(100000, ']') + "\n");
  ASSERT_FALSE(r.scene.isOk());
  ASSERT_FALSE(r.diagnostics.empty());
  EXPECT_EQ(r.diagnostics.items()[0].line, 2) << r.text();
  EXPECT_NE(r.text().find("YAML syntax error"), std::string::npos) << r.text();
}

TEST(SceneLimits, NumbersAtTheLimitLoad) {
  auto r = load(replaced(kBase, "bounds: {x: [0, 10], y: [0, 6]}", "bounds: {x: [-1e6, 1e6], y: [0, 6]}"));
  EXPECT_TRUE(r.scene.isOk()) << r.text();
}

}  // namespace
}  // namespace asymov::geometry
