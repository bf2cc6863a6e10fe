// DomainBinding: the geometric meaning of the symbolic interface (aSyMov §2.2). From the static facts
// compose / belongs-to / is-specific-pos / connection of a ground task and from the scene, it derives
// which body each symbolic robot is (robot alone, object, or composed robot+object), and what each
// symbolic position means geometrically. Nothing about goto/grasp/ungrasp is built in: an action's
// geometric role is read from how it changes `on` facts (see ActionMeaning).
#pragma once

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "asymov/core/diagnostics.h"
#include "asymov/core/status.h"
#include "asymov/geometry/collision_world.h"
#include "asymov/geometry/scene.h"
#include "asymov/symbolic/task.h"

namespace asymov::hybrid {

// A symbolic robot (PDDL object of type robot) and its geometric counterpart.
struct SymbolicBody {
  enum class Kind { kRobot, kObject, kComposed };
  std::string name;
  Kind kind = Kind::kRobot;
  std::string robot, object;  // composed: its parts; robot: itself; object: itself
  geometry::BodyId body = geometry::kNoBody;
  const geometry::GraspModel* grasp = nullptr;  // composed only
};

// What a symbolic position stands for geometrically (§3 "Geometric Positions").
enum class PositionKind {
  kInitial,        // (is-specific-pos p init): the body's initial configuration
  kInRegion,       // (is-specific-pos p REGION) of a robot: base inside the named scene region
  kGraspApproach,  // robot alone, connected to a composed position: configurations to grasp `object`
  kAfterRelease,   // robot alone, reached from a composed position: where it released `object`
  kAfterGrasp,     // composed robot, right after composition (same configuration as the robot)
  kRelease,        // composed robot, where it can put `object` down (inside `region` if set)
  kPlaced,         // object: where it was put down (inside `region` if set)
};

std::string_view positionKindName(PositionKind kind);

struct PositionMeaning {
  std::string name;
  std::string body;          // the symbolic body it belongs to
  std::string roadmap_type;  // "ti", "ta", "pl"...
  PositionKind kind = PositionKind::kInitial;
  std::string object;  // grasp approach / after release / release: the object concerned
  std::string region;  // in region / release / placed: a scene region, or empty
};

class DomainBinding {
 public:
  // Checks that every symbolic body has a geometric counterpart in the scene and every position a
  // meaning; mismatches are reported naming both files.
  static StatusOr<std::shared_ptr<const DomainBinding>> create(const symbolic::GroundTask& task,
                                                               const geometry::Scene& scene,
                                                               const geometry::CollisionWorld& world,
                                                               const std::string& problem_file,
                                                               Diagnostics& diagnostics);

  const SymbolicBody* body(const std::string& name) const;
  const PositionMeaning* position(const std::string& name) const;
  const std::map<std::string, SymbolicBody>& bodies() const { return bodies_; }
  const std::map<std::string, PositionMeaning>& positions() const { return positions_; }
  const std::string& onPredicate() const { return on_predicate_; }

 private:
  std::map<std::string, SymbolicBody> bodies_;
  std::map<std::string, PositionMeaning> positions_;
  std::string on_predicate_ = "on";
};

}  // namespace asymov::hybrid
