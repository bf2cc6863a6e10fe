// The "basic problem" of a scene (aSyMov §2.2): the position objects and the compose / belongs-to /
// connection / is-specific-pos / initial `on` facts that give a scene its symbolic counterpart, plus a
// domain skeleton with goto / grasp / ungrasp written as ordinary actions. `asymov init` writes them so
// that a user only adds goals and extra symbolic actions.
#pragma once

#include <string>
#include <vector>

#include "asymov/core/status.h"
#include "asymov/geometry/scene.h"

namespace asymov::hybrid {

struct BasicProblemRequest {
  std::string domain_name = "asymov-generated";
  std::string problem_name = "basic-problem";
  // Objects to bring into regions: (object, region). Each adds the goal (on OBJECT p_REGION_OBJECT).
  std::vector<std::pair<std::string, std::string>> goals;
  // Specific areas for robots (for purely symbolic actions): (robot, region) adds p_REGION_ROBOT.
  std::vector<std::pair<std::string, std::string>> areas;
};

struct BasicProblem {
  std::string domain;
  std::string problem;
};

// INVALID_ARGUMENT naming the unknown object/robot/region.
StatusOr<BasicProblem> makeBasicProblem(const geometry::Scene& scene, const BasicProblemRequest& request);

}  // namespace asymov::hybrid
