// ActionValidator: the "validate action" module of aSyMov (§2.3 Fig. 1, §4): can a symbolic action,
// assumed applicable by the task planner, be applied in the 3D world from a given geometric state?
// Motions search the body's roadmap for a collision-free path to ANY element of the target's
// accessibility list, against the other bodies as placed in the geometric state; the choice is lazy
// and least-commitment (the nearest reachable element, i.e. the fewest collision checks; staying put
// when that is allowed). Grasp/ungrasp switch roadmaps at the same configuration without new
// collision tests.
#pragma once

#include <optional>
#include <string>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "asymov/core/deadline.h"
#include "asymov/hybrid/action_meaning.h"
#include "asymov/hybrid/geometric_state.h"
#include "asymov/hybrid/world_model.h"

namespace asymov::hybrid {

// The poses a blocked motion needs free (its path once the blockers are gone): back-propagation keeps
// re-instantiated bodies out of it — "where can the box be put down so that it no longer blocks".
struct Corridor {
  geometry::BodyId body = geometry::kNoBody;
  std::vector<geometry::Pose2> poses;
};

// Why an action could not be applied (drives learning actions and the blocker hint).
struct ValidationFailure {
  enum class Reason {
    kNone,
    kNoCandidates,
    kNoStaticPath,
    kBlocked,
    kGraspMismatch,
    kBadPlacement,
    kUnsupported
  };
  Reason reason = Reason::kNone;
  std::string roadmap_body;           // roadmap whose growth may help (no candidates / no path)
  std::vector<std::string> blockers;  // bodies whose removal would free the path
  std::vector<geometry::BodyId> blocking_obstacles;  // conditional obstacles in the way (a closed door)
  Corridor corridor;                                 // the path that would be free without the blockers
  // An approach of `robot` to `object` found no grasp configuration where the object lies (under a
  // beam the robot is too tall for), or none its roadmap reaches from where it stands (`unreachable`:
  // the object lies in a room behind a door too narrow for the robot): back-propagation puts it down
  // elsewhere, where the robot can grasp it (and, when `unreachable`, reach it from `from`).
  struct Ungraspable {
    std::string robot, object;
    bool unreachable = false;
    geometry::Pose2 from;
  };
  std::optional<Ungraspable> ungraspable;
  std::string message;
};

struct ValidatorStats {
  std::uint64_t motion_queries = 0;
  std::uint64_t collision_checks = 0;
  std::uint64_t corridor_searches = 0;  // minimum-removal lattice searches (Roadmap::addRemovalCorridor)
  std::uint64_t densified_nodes =
      0;  // roadmap nodes added around robots whose put-down places were out of reach
};

class ActionValidator {
 public:
  ActionValidator(WorldModel& model, const std::vector<ActionMeaning>& meanings)
      : model_(model), meanings_(meanings), delivery_zones_(deliveryZones(model)) {}

  // New geometric states (at most max_results, most lazy first) for the child of `sym` by `action`,
  // from geometric state `gs`; motions avoid the targets listed in `excluded` (back-propagation asks
  // for other elements of the accessibility list). Empty on failure (then `failure` says why).
  std::vector<GeometricState> apply(const symbolic::State& sym, symbolic::ActionId action,
                                    const GeometricState& gs, const std::vector<geometry::Pose2>& excluded,
                                    int max_results, const Deadline& deadline, ValidationFailure* failure,
                                    const Corridor* keep_clear = nullptr);

  // Replays a motion to a given end configuration (plan shortening keeps the choices it found).
  // With allow_target_overlap false, a motion to a grasp approach may not slide the forks under the
  // object (used for stand-off poses, which no grasp follows).
  std::vector<GeometricState> applyTo(const symbolic::State& sym, symbolic::ActionId action,
                                      const GeometricState& gs, const geometry::Pose2& target,
                                      const Deadline& deadline, bool allow_target_overlap = true);
  // A stand-off pose for a robot at a grasp configuration `pose` of `object` (at object_pose): backed
  // off along the robot's heading until its forks no longer touch the object, statically valid;
  // nullopt if there is none within 1.5 m.
  std::optional<geometry::Pose2> standOff(const std::string& robot, const geometry::Pose2& pose,
                                          const std::string& object,
                                          const geometry::Pose2& object_pose) const;

  const ValidatorStats& stats() const { return stats_; }
  const std::vector<ActionMeaning>& meanings() const { return meanings_; }
  // Corridors that blocked goal motions needed (the search's memory): objects are put down clear of
  // them when there is such a place (soft: anywhere, when there is none). Not owned.
  void setCorridorsToKeepClear(const std::vector<Corridor>* corridors) { soft_corridors_ = corridors; }
  // Are all motion validations lazy (least commitment)? Off: the target is picked at random.
  void setLeastCommitment(bool on) { least_commitment_ = on; }
  // While set, put-downs of `object` only go where `robot` has a statically valid grasp
  // configuration of it (back-propagation of an approach that found none). Not owned; nullptr: off.
  void setPutDownsGraspableBy(const ValidationFailure::Ungraspable* wish) { graspable_by_ = wish; }
  // Bottom-left packing of `object` into `region` around what stands there: from each corner, for
  // the two axis-aligned yaws and both scan orders (rows along x, rows along y), the first free
  // valid placement on a 5 cm grid. What leaves the most room to the objects still to come (B3:
  // three boxes fill a zone only side by side). Memoised per object, region and nearby bodies.
  const std::vector<geometry::Pose2>& packedPlacements(const std::string& object,
                                                       geometry::BodyId object_body,
                                                       const geometry::Region& region,
                                                       const std::vector<geometry::PlacedBody>& others);
  // Has `robot` a statically valid grasp configuration (either end, where allowed) of `object` at `pose`?
  bool graspableAt(const std::string& robot, const std::string& object, const geometry::Pose2& pose) const;
  // ... and one near the part of its static roadmap connected to `from` (within 0.5 m of a node of
  // that component: bodies are at least that far from a wall, so a node across one does not count).
  bool reachableGraspAt(const std::string& robot, const geometry::Pose2& from, const std::string& object,
                        const geometry::Pose2& pose);

 private:
  // Which put-down places a motion may end at: those the soft preferences want (clear of the
  // corridors to keep clear, outside other objects' delivery zones, packed into a region), or any.
  enum class Placement { kPreferred, kAnywhere };
  // What applyMotion does after one attempt: return its result; repeat it (a free corridor was
  // inserted into the roadmap); or, the preferred places being out of reach, densify / place anywhere.
  enum class AttemptNext { kDone, kAgain, kPreferredUnreached };
  // The motion's attempts, in order (see applyMotion in the .cpp).
  std::vector<GeometricState> applyMotion(const symbolic::State& sym, const ActionMeaning& m,
                                          const GeometricState& gs,
                                          const std::vector<geometry::Pose2>& excluded, int max_results,
                                          const Deadline& deadline, ValidationFailure* failure,
                                          const Corridor* keep_clear,
                                          const geometry::Pose2* forced_target = nullptr,
                                          bool allow_target_overlap = true);
  std::vector<GeometricState> attemptMotion(const symbolic::State& sym, const ActionMeaning& m,
                                            const GeometricState& gs,
                                            const std::vector<geometry::Pose2>& excluded, int max_results,
                                            const Deadline& deadline, ValidationFailure* failure,
                                            const Corridor* keep_clear, const geometry::Pose2* forced_target,
                                            bool allow_target_overlap, Placement placement,
                                            AttemptNext* next);
  // Accessibility list of the motion target: roadmap nodes (inserted if needed). `packed_only`, if
  // given, is set when a region put-down's list was narrowed to its packed places (a soft preference).
  std::vector<roadmap::NodeId> accessibility(const ActionMeaning& m, const PositionMeaning& target,
                                             roadmap::Roadmap& map, const GeometricState& gs,
                                             const std::vector<geometry::PlacedBody>& others,
                                             const std::vector<geometry::BodyId>& allow,
                                             const Corridor* keep_clear, Placement placement,
                                             bool* packed_only = nullptr);
  bool checkConditionalObstacles(const symbolic::State& child, const GeometricState& gs) const;

  WorldModel& model_;
  const std::vector<ActionMeaning>& meanings_;
  ValidatorStats stats_;
  std::unordered_set<std::uint64_t> corridor_searches_;  // situations whose corridor was searched
  bool least_commitment_ = true;
  const std::vector<Corridor>* soft_corridors_ = nullptr;
  const ValidationFailure::Ungraspable* graspable_by_ = nullptr;
  // reachableGraspAt's cells (0.25 m) near the component of (robot, from), rebuilt when the roadmap grew.
  struct ReachCells {
    std::string robot;
    geometry::Pose2 from;
    std::size_t nodes = 0;
    std::unordered_set<std::int64_t> cells;
  };
  ReachCells reach_cells_;
  std::unordered_map<std::uint64_t, std::vector<geometry::Pose2>> packed_cache_;
  // (object, region) for every region an object must be put down in (its placed / release
  // positions with a region), once per pair: where other objects are not parked.
  struct DeliveryZone {
    std::string object;
    const geometry::Region* region;
  };
  static std::vector<DeliveryZone> deliveryZones(const WorldModel& model);
  std::vector<DeliveryZone> delivery_zones_;
  // Adds roadmap nodes around q (a put-down whose preferred places were out of reach); false if
  // the neighbourhood was dense already.
  bool densifyAround(roadmap::Roadmap& map, const geometry::Pose2& q);
};

}  // namespace asymov::hybrid
