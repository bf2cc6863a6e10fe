// Meshes (binary/ASCII STL, OBJ) as obstacles, and robots given as URDF files: shapes placed through
// the kinematic tree, part names from links, and the errors for what a planar base cannot hold.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "asymov/geometry/collision_world.h"
#include "asymov/geometry/scene_loader.h"

namespace asymov::geometry {
namespace {

namespace fs = std::filesystem;

// The 12 triangles of the cube [-0.5, 0.5]^3 (outward normals).
std::vector<std::array<std::array<float, 3>, 3>> cubeTriangles() {
  const float v[8][3] = {{-.5f, -.5f, -.5f}, {.5f, -.5f, -.5f}, {.5f, .5f, -.5f}, {-.5f, .5f, -.5f},
                         {-.5f, -.5f, .5f},  {.5f, -.5f, .5f},  {.5f, .5f, .5f},  {-.5f, .5f, .5f}};
  const int f[12][3] = {{0, 2, 1}, {0, 3, 2}, {4, 5, 6}, {4, 6, 7}, {0, 1, 5}, {0, 5, 4},
                        {1, 2, 6}, {1, 6, 5}, {2, 3, 7}, {2, 7, 6}, {3, 0, 4}, {3, 4, 7}};
  std::vector<std::array<std::array<float, 3>, 3>> out;
  for (const auto& t : f)
    out.push_back({{{v[t[0]][0], v[t[0]][1], v[t[0]][2]},
                    {v[t[1]][0], v[t[1]][1], v[t[1]][2]},
                    {v[t[2]][0], v[t[2]][1], v[t[2]][2]}}});
  return out;
}

class MeshUrdfTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("asymov_mesh_test_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
    const auto tris = cubeTriangles();
    {  // binary STL
      std::ofstream out(dir_ / "cube.stl", std::ios::binary);
      char header[80] = {};
      out.write(header, 80);
      const std::uint32_t n = static_cast<std::uint32_t>(tris.size());
      out.write(reinterpret_cast<const char*>(&n), 4);
      for (const auto& t : tris) {
        const float normal[3] = {0, 0, 0};
        out.write(reinterpret_cast<const char*>(normal), 12);
        for (const auto& p : t) out.write(reinterpret_cast<const char*>(p.data()), 12);
        const std::uint16_t attributes = 0;
        out.write(reinterpret_cast<const char*>(&attributes), 2);
      }
    }
    {  // ASCII STL
      std::ofstream out(dir_ / "cube_ascii.stl");
      out << "solid cube\n";
      for (const auto& t : tris) {
        out << " facet normal 0 0 0\n  outer loop\n";
        for (const auto& p : t) out << "   vertex " << p[0] << " " << p[1] << " " << p[2] << "\n";
        out << "  endloop\n endfacet\n";
      }
      out << "endsolid cube\n";
    }
    {  // OBJ with quad faces
      std::ofstream out(dir_ / "cube.obj");
      out << "v -0.5 -0.5 -0.5\nv 0.5 -0.5 -0.5\nv 0.5 0.5 -0.5\nv -0.5 0.5 -0.5\n"
             "v -0.5 -0.5 0.5\nv 0.5 -0.5 0.5\nv 0.5 0.5 0.5\nv -0.5 0.5 0.5\n"
             "f 1 4 3 2\nf 5 6 7 8\nf 1 2 6 5\nf 2 3 7 6\nf 3 4 8 7\nf 4 1 5 8\n";
    }
  }
  void TearDown() override { fs::remove_all(dir_); }

  StatusOr<Scene> loadText(const std::string& yaml, Diagnostics& d) {
    const fs::path file = dir_ / "scene.yaml";
    std::ofstream(file) << yaml;
    return loadScene(file.string(), d);
  }

  std::shared_ptr<const CollisionWorld> meshWorld(const std::string& mesh_line) {
    Diagnostics d;
    auto scene = loadText(
        "bounds: {x: [0, 10], y: [0, 10]}\n"
        "obstacles:\n  - name: cube\n    shapes: [" +
            mesh_line +
            "]\n"
            "robots:\n  - name: r\n    initial: [1, 1, 0]\n    shapes: [{box: [1, 1, 1]}]\n",
        d);
    EXPECT_TRUE(scene.isOk()) << d.toString();
    if (!scene.isOk()) return nullptr;
    return *CollisionWorld::create(*scene);
  }

  fs::path dir_;
};

TEST_F(MeshUrdfTest, MeshObstaclesCollideLikeTheCube) {
  for (const char* file : {"cube.stl", "cube_ascii.stl", "cube.obj"}) {
    auto world = meshWorld(std::string("{mesh: ") + file + ", at: [5, 5, 0.5]}");
    ASSERT_NE(world, nullptr) << file;
    const BodyId r = world->robotBody("r");
    EXPECT_TRUE(world->isStaticValid(r, {3.99, 5, 0})) << file;
    EXPECT_FALSE(world->isStaticValid(r, {4.03, 5, 0})) << file;
    EXPECT_FALSE(world->isStaticValid(r, {5.2, 5.9, 0})) << file;
    EXPECT_TRUE(world->isStaticValid(r, {5.0, 6.02, 0})) << file;
    EXPECT_NEAR(world->staticClearance(r, {3.0, 5, 0}), 1.0 - CollisionWorld::kContactPadding, 1e-3) << file;
  }
}

TEST_F(MeshUrdfTest, MeshScaleAndYaw) {
  auto world = meshWorld("{mesh: cube.stl, at: [5, 5, 1.0], scale: 2}");
  ASSERT_NE(world, nullptr);
  const BodyId r = world->robotBody("r");
  EXPECT_TRUE(world->isStaticValid(r, {3.49, 5, 0}));
  EXPECT_FALSE(world->isStaticValid(r, {3.53, 5, 0}));
  auto turned = meshWorld("{mesh: cube.obj, at: [5, 5, 0.5], yaw: pi/4}");
  ASSERT_NE(turned, nullptr);
  EXPECT_TRUE(turned->isStaticValid(r, {5 - 0.7071 - 0.51, 5, 0}));
  EXPECT_FALSE(turned->isStaticValid(r, {5 - 0.7071 - 0.47, 5, 0}));
}

TEST_F(MeshUrdfTest, UnreadableMeshIsReportedWithItsLine) {
  std::ofstream(dir_ / "broken.obj") << "v 0 0 0\nf 1 2 3\n";
  Diagnostics d;
  auto scene = loadText(
      "bounds: {x: [0, 10], y: [0, 10]}\nobstacles:\n  - name: junk\n    shapes: [{mesh: broken.obj}]\n"
      "robots:\n  - name: r\n    initial: [1, 1, 0]\n    shapes: [{box: [1, 1, 1]}]\n",
      d);
  ASSERT_FALSE(scene.isOk());
  ASSERT_EQ(d.size(), 1u) << d.toString();
  EXPECT_EQ(d.items()[0].line, 4);
  EXPECT_NE(d.items()[0].message.find("obstacle 'junk' shape 0"), std::string::npos) << d.toString();
}

const char* kUrdf = R"(<?xml version="1.0"?>
<robot name="lifter">
  <link name="base">
    <collision><origin xyz="0 0 0.5"/><geometry><box size="1.0 0.6 1.0"/></geometry></collision>
  </link>
  <link name="forks">
    <collision><geometry><box size="0.8 0.4 0.1"/></geometry></collision>
  </link>
  <link name="mast">
    <collision><origin xyz="0 0 1.0"/><geometry><cylinder radius="0.1" length="2.0"/></geometry></collision>
  </link>
  <link name="sensor">
    <collision><origin rpy="1.5707963267948966 0 0"/><geometry><box size="0.2 0.4 0.1"/></geometry></collision>
  </link>
  <link name="side">
    <collision><geometry><mesh filename="cube.stl" scale="0.2 0.2 0.2"/></geometry></collision>
  </link>
  <joint name="forks_joint" type="fixed"><parent link="base"/><child link="forks"/><origin xyz="0.9 0 0.05"/></joint>
  <joint name="mast_joint" type="prismatic"><parent link="base"/><child link="mast"/><origin xyz="0.4 0 0"/>
    <axis xyz="0 0 1"/><limit lower="0" upper="1" effort="1" velocity="1"/></joint>
  <joint name="sensor_joint" type="fixed"><parent link="mast"/><child link="sensor"/><origin xyz="0 0 2.1"/></joint>
  <joint name="side_joint" type="fixed"><parent link="base"/><child link="side"/><origin xyz="0 0.4 0.5" rpy="0 0 1.5707963267948966"/></joint>
</robot>
)";

TEST_F(MeshUrdfTest, UrdfRobotShapesFollowTheKinematicTree) {
  std::ofstream(dir_ / "lifter.urdf") << kUrdf;
  Diagnostics d;
  auto scene = loadText(
      "bounds: {x: [0, 10], y: [0, 10]}\n"
      "robots:\n  - name: r\n    urdf: lifter.urdf\n    initial: [2, 2, 0]\n"
      "objects:\n  - {name: crate, initial: [6, 6, 0], shapes: [{box: [0.6, 0.6, 0.5]}]}\n"
      "grasps:\n  - {robot: r, object: crate, object_in_robot: [0.85, 0, 0], overlap_parts: [forks]}\n",
      d);
  if (!scene.isOk() && d.toString().find("built without urdfdom") != std::string::npos)
    GTEST_SKIP() << d.toString();
  ASSERT_TRUE(scene.isOk()) << d.toString();
  const auto& shapes = scene->robot("r")->shapes;
  ASSERT_EQ(shapes.size(), 5u);
  std::map<std::string, Shape> by_part;
  for (const auto& s : shapes) by_part[s.part] = s;
  EXPECT_EQ(by_part["base"].kind, Shape::Kind::kBox);
  EXPECT_DOUBLE_EQ(by_part["base"].offset.z, 0.5);
  EXPECT_NEAR(by_part["forks"].offset.x, 0.9, 1e-12);
  EXPECT_NEAR(by_part["forks"].offset.z, 0.05, 1e-12);
  EXPECT_EQ(by_part["mast"].kind, Shape::Kind::kCylinder);
  EXPECT_NEAR(by_part["mast"].offset.x, 0.4, 1e-12);
  EXPECT_NEAR(by_part["mast"].offset.z, 1.0, 1e-12);
  EXPECT_DOUBLE_EQ(by_part["mast"].size_z, 2.0);
  // The sensor box is turned about x by 90 degrees: its 0.4 side stands vertical.
  EXPECT_NEAR(by_part["sensor"].offset.z, 2.1, 1e-12);
  EXPECT_DOUBLE_EQ(by_part["sensor"].size_z, 0.4);
  EXPECT_DOUBLE_EQ(by_part["sensor"].size_x, 0.2);
  EXPECT_DOUBLE_EQ(by_part["sensor"].size_y, 0.1);
  EXPECT_NEAR(by_part["side"].offset.yaw, M_PI / 2, 1e-9);
  EXPECT_NEAR(by_part["side"].offset.y, 0.4, 1e-12);
  EXPECT_EQ(by_part["side"].kind, Shape::Kind::kMesh);
  EXPECT_DOUBLE_EQ(by_part["side"].size_x, 0.2);

  auto world = *CollisionWorld::create(*scene);
  const BodyId r = world->robotBody("r"), crate = world->objectBody("crate");
  const Pose2 at{2, 2, 0};
  EXPECT_FALSE(world->collide(r, at, crate, at.compose({0.85, 0, 0}), true));  // forks may go under
  EXPECT_TRUE(world->collide(r, at, crate, at.compose({0.85, 0, 0}), false));
  EXPECT_TRUE(
      world->collide(r, at, crate, at.compose({0, 0.75, 0})));  // the side mesh (y 0.3..0.5) reaches it
  EXPECT_FALSE(world->collide(r, at, crate, at.compose({0, 0.82, 0})));
}

TEST_F(MeshUrdfTest, UrdfErrorsNameTheLink) {
  std::string tilted = kUrdf;
  tilted.replace(tilted.find("<origin xyz=\"0 0 1.0\"/>"), 23, "<origin xyz=\"0 0 1.0\" rpy=\"0.3 0 0\"/>");
  std::ofstream(dir_ / "tilted.urdf") << tilted;
  std::string package = kUrdf;
  package.replace(package.find("filename=\"cube.stl\""), 19, "filename=\"package://lifter/cube.stl\"");
  std::ofstream(dir_ / "package.urdf") << package;
  std::ofstream(dir_ / "junk.urdf") << "<robot name='x'><link name='a'>";
  for (auto [file, fragment] :
       {std::pair{"tilted.urdf", "link 'mast': cylinder axis is not vertical"},
        {"package.urdf", "link 'side': mesh 'package://lifter/cube.stl': package:// URLs"},
        {"junk.urdf", "not a valid URDF robot"},
        {"none.urdf", "cannot be read"}}) {
    Diagnostics d;
    auto scene = loadText(std::string("bounds: {x: [0, 10], y: [0, 10]}\nrobots:\n  - name: r\n    urdf: ") +
                              file + "\n    initial: [2, 2, 0]\n",
                          d);
    ASSERT_FALSE(scene.isOk()) << file;
    if (d.toString().find("built without urdfdom") != std::string::npos) GTEST_SKIP() << d.toString();
    ASSERT_GE(d.size(), 1u);
    EXPECT_EQ(d.items()[0].line, 4) << d.toString();
    EXPECT_NE(d.items()[0].message.find(fragment), std::string::npos) << d.toString();
  }
}

}  // namespace
}  // namespace asymov::geometry
