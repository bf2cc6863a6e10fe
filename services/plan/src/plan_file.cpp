// Look-ups on the plan model.
#include "asymov/plan/plan_file.h"

#include <algorithm>

namespace asymov::plan {

const BodyInfo* PlanFile::body(std::string_view name) const {
  for (const auto& b : bodies)
    if (b.name == name) return &b;
  return nullptr;
}

const GraspInfo* PlanFile::grasp(std::string_view robot, std::string_view object) const {
  for (const auto& g : grasps)
    if (g.robot == robot && g.object == object) return &g;
  return nullptr;
}

double PlanFile::makespan() const {
  double m = 0.0;
  for (const auto& a : actions) m = std::max(m, a.end);
  return m;
}

}  // namespace asymov::plan
