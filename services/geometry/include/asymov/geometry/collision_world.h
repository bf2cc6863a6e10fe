// CollisionWorld: the collision checking interface of the geometric planner (aSyMov §2.1, Move3D's
// role): bodies (robots, objects, conditional obstacles, composed robot+carried object) checked
// against the static environment and against each other. Backend: FCL (collision_world.cpp).
#pragma once

#include <atomic>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "asymov/core/status.h"
#include "asymov/geometry/scene.h"

namespace asymov::geometry {

using BodyId = int;
inline constexpr BodyId kNoBody = -1;

struct PlacedBody {
  BodyId body = kNoBody;
  Pose2 pose;
};

enum class BodyKind { kRobot, kObject, kObstacle, kComposed };

// Collision world built from a Scene. The static (unconditional) obstacles form the static
// environment; bodies are robots, objects, conditional obstacles (placed at identity = their world
// pose) and composed bodies robot+object (object at the grasp transform, checked as ONE body; the
// robot's overlap parts never collide with its own carried object, since a body is never checked
// against itself). Body ids: robots, then objects, then conditional obstacles, then composed bodies.
// ALL query methods are const and thread safe (the backend keeps per-thread scratch objects).
class CollisionWorld {
 public:
  // Robots and objects (primitives; meshes as they are) are checked grown by this much in x and y,
  // not in z (a carried object sits on its forks): the planner never accepts a pose where two bodies
  // merely touch. Touching is contact (docs/benchmarks.md), and at an exact touch two FCL queries
  // that differ only in rounding -- the planner's and the independent validator's -- can disagree.
  // Collisions, clearances and distances are those of the grown shapes; the bounds test is not.
  // 1 mm is far below every clearance the scenes rely on (a grasp leaves 5 cm).
  static constexpr double kContactPadding = 1e-3;

  virtual ~CollisionWorld() = default;

  // Builds the FCL backend. Fails (INVALID_ARGUMENT) on unusable geometry (unreadable files, grasps
  // naming unknown robots/objects).
  static StatusOr<std::shared_ptr<const CollisionWorld>> create(const Scene& scene);

  BodyId robotBody(std::string_view robot) const;        // kNoBody if unknown
  BodyId objectBody(std::string_view object) const;      // kNoBody if unknown
  BodyId obstacleBody(std::string_view obstacle) const;  // conditional obstacles only; kNoBody if unknown
  // Robot carrying object; reversed: held from the other end (yaw + pi). kNoBody if no such grasp
  // (or reversed and the grasp is not both_ends).
  BodyId composedBody(std::string_view robot, std::string_view object, bool reversed = false) const;

  int bodyCount() const { return static_cast<int>(bodies_.size()); }
  std::string bodyName(BodyId body) const;  // "f1", "bb", "f1-bb", "f1-bb~" (reversed); "" if unknown
  BodyKind bodyKind(BodyId body) const;
  // Shapes in the body frame (composed: robot shapes, then object shapes at the grasp transform).
  const std::vector<Shape>& bodyShapes(BodyId body) const;
  // For composed bodies: the robot / object body it is made of (kNoBody otherwise); the object's pose
  // in the robot frame (identity otherwise).
  BodyId composedRobot(BodyId body) const;
  BodyId composedObject(BodyId body) const;
  Pose2 composedGrasp(BodyId body) const;
  const Bounds2& bounds() const { return bounds_; }
  // Absent-when fact of a conditional obstacle body ("" otherwise).
  const std::string& obstacleCondition(BodyId body) const;

  // Body at pose inside the bounds (its whole footprint) and collision-free against the static
  // unconditional obstacles. Touching counts as contact.
  virtual bool isStaticValid(BodyId body, const Pose2& pose) const = 0;
  // Do the two bodies collide? With allow_grasp_overlap, the parts of a robot (or of the robot in a
  // composed body) listed in a grasp (robot, b) may overlap object b, and vice versa.
  virtual bool collide(BodyId a, const Pose2& pa, BodyId b, const Pose2& pb,
                       bool allow_grasp_overlap = false) const = 0;
  // isStaticValid && no collision with any of `others` (entries equal to `body` are skipped).
  bool isValid(BodyId body, const Pose2& pose, std::span<const PlacedBody> others,
               bool allow_grasp_overlap = false) const;
  // Distance from the body to the nearest static obstacle (0 when in contact; a large value when
  // there are no static obstacles).
  virtual double staticClearance(BodyId body, const Pose2& pose) const = 0;
  // Distance between two bodies (0 when in contact; grasp overlap is not taken into account).
  virtual double bodyDistance(BodyId a, const Pose2& pa, BodyId b, const Pose2& pb) const = 0;
  // Is the body's whole footprint (xy bounding box of every shape) inside the bounds?
  virtual bool insideBounds(BodyId body, const Pose2& pose) const = 0;
  // Names of the static obstacles the body collides with at pose (empty if none); for diagnostics.
  virtual std::vector<std::string> staticCollisions(BodyId body, const Pose2& pose) const = 0;

  std::uint64_t geometryHash() const { return geometry_hash_; }  // static environment + bounds
  std::uint64_t bodyHash(BodyId body) const;                     // shapes of the body (0 if unknown)
  // Number of narrow-phase checks done so far by all threads.
  std::uint64_t checksPerformed() const { return checks_.load(std::memory_order_relaxed); }

 protected:
  struct BodyInfo {
    std::string name;
    BodyKind kind = BodyKind::kRobot;
    std::vector<Shape> shapes;
    std::string condition;    // obstacles
    BodyId robot = kNoBody;   // composed
    BodyId object = kNoBody;  // composed
    Pose2 grasp;              // composed
    std::uint64_t hash = 0;
  };
  CollisionWorld() = default;
  // Fills the body table (robots, objects, conditional obstacles, composed bodies) and hashes.
  Status buildBodies(const Scene& scene);
  void addChecks(std::uint64_t n) const { checks_.fetch_add(n, std::memory_order_relaxed); }
  bool validId(BodyId body) const { return body >= 0 && body < bodyCount(); }

  Bounds2 bounds_;
  std::vector<BodyInfo> bodies_;
  std::vector<std::string> static_obstacle_names_;  // unconditional obstacles, in scene order
  BodyId first_object_ = 0, first_obstacle_ = 0, first_composed_ = 0;
  std::uint64_t geometry_hash_ = 0;

 private:
  mutable std::atomic<std::uint64_t> checks_{0};
};

}  // namespace asymov::geometry
