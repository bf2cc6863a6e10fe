// The places a symbolic action must name: its parameters that are a robot's specific positions.
#include <map>
#include <set>

#include "task_checks.h"

namespace asymov::plan::internal {

void checkSymbolicPlaceNames(const PlanFile& plan, const symbolic::GroundTask& task,
                             const std::vector<symbolic::ActionId>& steps, const ErrorSink& error) {
  if (plan.version < 2) return;                          // version-1 files record no places
  std::map<std::string, std::set<std::string>> regions;  // position -> regions (not init)
  std::map<std::string, std::string> owner;              // position -> body (belongs-to)
  for (const auto& f : task.staticFacts()) {
    if (f.predicate == "is-specific-pos" && f.args.size() == 2 && f.args[1] != "init" &&
        f.args[1] != "initial")
      regions[f.args[0]].insert(f.args[1]);
    if (f.predicate == "belongs-to" && f.args.size() == 3) owner[f.args[0]] = f.args[1];
  }
  for (std::size_t i = 0; i < steps.size(); ++i) {
    const PlanAction& a = plan.actions[i];
    if (a.kind != "symbolic") continue;
    const std::string label = actionLabel(plan, i);
    std::set<std::pair<std::string, std::string>> expected;  // (position, region)
    std::set<std::string> robots;
    for (const auto& arg : task.actions()[static_cast<std::size_t>(steps[i])].args) {
      auto r = regions.find(arg);
      auto o = owner.find(arg);
      if (r == regions.end() || o == owner.end()) continue;
      const BodyInfo* body = plan.body(o->second);
      if (body == nullptr || body->kind != "robot") continue;
      robots.insert(body->name);
      for (const auto& region : r->second) expected.insert({arg, region});
    }
    std::set<std::pair<std::string, std::string>> said;
    for (const auto& p : a.places) said.insert({p.position, p.region});
    for (const auto& [position, region] : expected)
      if (!said.count({position, region}))
        error(label + ": its parameter " + position + " is a specific position of " + owner[position] +
              " in region " + region + " but the plan records no place " + position + " / " + region);
    for (const auto& [position, region] : said)
      if (!expected.count({position, region}))
        error(label + ": place " + position + " / " + region +
              " is no specific position in a region among its parameters");
    if (robots.size() > 1) {
      error(label + ": its specific positions belong to several robots");
    } else if (robots.size() == 1 && a.robot != *robots.begin()) {
      error(label + ": the robot is '" + a.robot + "' but its specific positions are " + *robots.begin() +
            "'s");
    }
  }
}

}  // namespace asymov::plan::internal
