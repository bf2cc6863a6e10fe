// Scene look-ups by name.
#include "asymov/geometry/scene.h"

#include <algorithm>

namespace asymov::geometry {
namespace {
template <typename T>
const T* findNamed(const std::vector<T>& items, std::string_view name) {
  auto it = std::find_if(items.begin(), items.end(), [&](const T& t) { return t.name == name; });
  return it == items.end() ? nullptr : &*it;
}
}  // namespace

const RobotModel* Scene::robot(std::string_view name) const { return findNamed(robots, name); }
const ObjectModel* Scene::object(std::string_view name) const { return findNamed(objects, name); }
const ObstacleModel* Scene::obstacle(std::string_view name) const { return findNamed(obstacles, name); }
const Region* Scene::region(std::string_view name) const { return findNamed(regions, name); }

const GraspModel* Scene::grasp(std::string_view r, std::string_view o) const {
  auto it = std::find_if(grasps.begin(), grasps.end(),
                         [&](const GraspModel& g) { return g.robot == r && g.object == o; });
  return it == grasps.end() ? nullptr : &*it;
}

const Pose2* Scene::namedConfiguration(std::string_view name) const {
  auto it = named_configurations.find(std::string(name));
  return it == named_configurations.end() ? nullptr : &it->second;
}

}  // namespace asymov::geometry
