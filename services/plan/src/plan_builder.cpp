// Building the static part of a plan from a scene, and final poses by replay.
#include "asymov/plan/plan_builder.h"

#include "world_timeline.h"

namespace asymov::plan {

PlanFile planSkeleton(const geometry::Scene& scene, const std::string& domain_file,
                      const std::string& problem_file) {
  PlanFile plan;
  plan.scene_file = scene.file;
  plan.domain_file = domain_file;
  plan.problem_file = problem_file;
  plan.xmin = scene.bounds.xmin, plan.xmax = scene.bounds.xmax;
  plan.ymin = scene.bounds.ymin, plan.ymax = scene.bounds.ymax;
  for (const auto& o : scene.obstacles) plan.obstacles.push_back({o.name, o.shapes, o.absent_when});
  for (const auto& r : scene.robots) {
    BodyInfo b{r.name, "robot", r.shapes, r.initial, r.initial};
    b.max_speed = r.max_speed;
    b.max_yaw_rate = r.max_yaw_rate;
    b.steering = r.steering == geometry::Steering::kReedsShepp ? "reeds_shepp" : "holonomic";
    if (r.steering == geometry::Steering::kReedsShepp) b.turning_radius = r.turning_radius;
    plan.bodies.push_back(std::move(b));
  }
  for (const auto& o : scene.objects)
    plan.bodies.push_back({o.name, "object", o.shapes, o.initial, o.initial});
  for (const auto& g : scene.grasps)
    plan.grasps.push_back({g.robot, g.object, g.object_in_robot, g.both_ends, g.overlap_parts});
  return plan;
}

void setFinalPoses(PlanFile& plan) {
  internal::WorldTimeline timeline(plan);
  internal::replayPlan(plan, timeline);
  for (std::size_t b = 0; b < plan.bodies.size(); ++b)
    plan.bodies[b].final_pose = timeline.poseAt(static_cast<int>(b), 1e300);
}

void addGoalRegion(PlanFile& plan, const std::string& body, const geometry::Region& region) {
  plan.goals.push_back({body, region.xmin, region.xmax, region.ymin, region.ymax});
}

}  // namespace asymov::plan
