// Generation of the basic problem and the domain skeleton from a scene.
#include "asymov/hybrid/basic_problem.h"

#include <set>
#include <sstream>

namespace asymov::hybrid {

namespace {

const char* kDomainSkeleton = R"((define (domain %DOMAIN%)
  (:requirements :strips :typing :negative-preconditions :equality)
  (:types robot position roadmap-type pos-type)
  (:constants ti ta pl - roadmap-type init%REGIONS% - pos-type)
  (:predicates
    (compose ?r1 ?r2 ?r3 - robot)
    (belongs-to ?p - position ?r - robot ?t - roadmap-type)
    (is-specific-pos ?p - position ?t - pos-type)
    (connection ?p1 ?p2 - position)
    (on ?r - robot ?p - position))

  (:action goto
    :parameters (?r - robot ?p1 ?p2 - position ?t - roadmap-type)
    :precondition (and (on ?r ?p1) (belongs-to ?p1 ?r ?t) (belongs-to ?p2 ?r ?t)
                       (not (= ?p1 ?p2)) (not (= ?t pl)))
    :effect (and (not (on ?r ?p1)) (on ?r ?p2)))

  (:action grasp
    :parameters (?r ?o ?newr - robot ?p1 ?p2 ?p3 - position)
    :precondition (and (on ?r ?p1) (on ?o ?p2) (compose ?r ?o ?newr)
                       (connection ?p1 ?p3) (connection ?p2 ?p3))
    :effect (and (not (on ?r ?p1)) (not (on ?o ?p2)) (on ?newr ?p3)))

  (:action ungrasp
    :parameters (?r ?o ?newr - robot ?p1 ?p2 ?p3 - position)
    :precondition (and (on ?newr ?p1) (compose ?r ?o ?newr)
                       (connection ?p1 ?p2) (connection ?p1 ?p3)
                       (belongs-to ?p2 ?o pl) (belongs-to ?p3 ?r ti))
    :effect (and (not (on ?newr ?p1)) (on ?o ?p2) (on ?r ?p3)))

  ; Add purely symbolic actions here, e.g. an open-door needing (have-magnetic-key ?r) and a robot
  ; at a position (is-specific-pos ?p door_area).
)
)";

std::string replaceAll(std::string s, const std::string& from, const std::string& to) {
  for (std::size_t pos = s.find(from); pos != std::string::npos; pos = s.find(from, pos + to.size())) {
    s.replace(pos, from.size(), to);
  }
  return s;
}

}  // namespace

StatusOr<BasicProblem> makeBasicProblem(const geometry::Scene& scene, const BasicProblemRequest& request) {
  std::set<std::string> regions;
  for (const auto& [object, region] : request.goals) {
    if (scene.object(object) == nullptr)
      return invalidArgument("--goal: the scene has no object '" + object + "'");
    if (scene.region(region) == nullptr)
      return invalidArgument("--goal: the scene has no region '" + region + "'");
    regions.insert(region);
  }
  for (const auto& [robot, region] : request.areas) {
    if (scene.robot(robot) == nullptr)
      return invalidArgument("--area: the scene has no robot '" + robot + "'");
    if (scene.region(region) == nullptr)
      return invalidArgument("--area: the scene has no region '" + region + "'");
    regions.insert(region);
  }
  std::vector<std::string> robots, positions;
  std::ostringstream facts;
  auto fact = [&](const std::string& text) { facts << "    " << text << "\n"; };
  auto position = [&](const std::string& p, const std::string& body, const std::string& type) {
    positions.push_back(p);
    fact("(belongs-to " + p + " " + body + " " + type + ")");
  };
  for (const auto& r : scene.robots) {
    robots.push_back(r.name);
    position("p_init_" + r.name, r.name, "ti");
    fact("(is-specific-pos p_init_" + r.name + " init)");
  }
  for (const auto& [robot, region] : request.areas) {
    position("p_" + region + "_" + robot, robot, "ti");
    fact("(is-specific-pos p_" + region + "_" + robot + " " + region + ")");
  }
  for (const auto& o : scene.objects) {
    robots.push_back(o.name);
    position("p_init_" + o.name, o.name, "pl");
    fact("(is-specific-pos p_init_" + o.name + " init)");
    position("p_placed_" + o.name, o.name, "pl");
    for (const auto& [object, region] : request.goals) {
      if (object != o.name) continue;
      position("p_" + region + "_" + o.name, o.name, "pl");
      fact("(is-specific-pos p_" + region + "_" + o.name + " " + region + ")");
    }
  }
  for (const auto& g : scene.grasps) {
    const std::string r = g.robot, o = g.object, ro = g.robot + "-" + g.object;
    robots.push_back(ro);
    fact("(compose " + r + " " + o + " " + ro + ")");
    position("p_ti_ta_" + o + "_" + r, r, "ti");  // where r can grasp o
    position("p_ta_ti_" + o + "_" + r, r, "ti");  // where r released o
    position("p_ti_ta_" + ro, ro, "ta");          // r-o right after the grasp
    position("p_ta_ti_" + ro, ro, "ta");          // where r-o can put o down
    fact("(connection p_ti_ta_" + o + "_" + r + " p_ti_ta_" + ro + ")");
    std::vector<std::string> object_positions{"p_init_" + o, "p_placed_" + o};
    for (const auto& [object, region] : request.goals) {
      if (object == o) object_positions.push_back("p_" + region + "_" + o);
    }
    for (const auto& op : object_positions) fact("(connection " + op + " p_ti_ta_" + ro + ")");
    fact("(connection p_ta_ti_" + ro + " p_placed_" + o + ")");
    fact("(connection p_ta_ti_" + ro + " p_ta_ti_" + o + "_" + r + ")");
    for (const auto& [object, region] : request.goals) {
      if (object != o) continue;
      const std::string release = "p_ta_ti_" + ro + "_" + region;
      position(release, ro, "ta");
      fact("(is-specific-pos " + release + " " + region + ")");
      fact("(connection " + release + " p_" + region + "_" + o + ")");
      fact("(connection " + release + " p_ta_ti_" + o + "_" + r + ")");
    }
  }
  for (const auto& r : scene.robots) fact("(on " + r.name + " p_init_" + r.name + ")");
  for (const auto& o : scene.objects) fact("(on " + o.name + " p_init_" + o.name + ")");

  BasicProblem out;
  std::string region_constants;
  for (const auto& r : regions) region_constants += " " + r;
  out.domain =
      replaceAll(replaceAll(kDomainSkeleton, "%DOMAIN%", request.domain_name), "%REGIONS%", region_constants);
  out.domain = "; Domain skeleton written by `asymov init` for " + scene.file + ".\n" + out.domain;
  std::ostringstream p;
  p << "; Basic problem written by `asymov init` for " << scene.file << ".\n"
    << "(define (problem " << request.problem_name << ")\n  (:domain " << request.domain_name
    << ")\n  (:objects\n   ";
  for (const auto& r : robots) p << " " << r;
  p << " - robot\n   ";
  for (const auto& pos : positions) p << " " << pos;
  p << " - position)\n  (:init\n" << facts.str() << "  )\n  (:goal (and";
  for (const auto& [object, region] : request.goals)
    p << " (on " << object << " p_" << region << "_" << object << ")";
  p << ")))\n";
  out.problem = p.str();
  return out;
}

}  // namespace asymov::hybrid
