// FclCollisionWorld: the FCL backend of CollisionWorld. Static obstacles live in a
// DynamicAABBTreeCollisionManager; body queries use per-thread scratch CollisionObjects, so every
// query is const and thread safe.
#pragma once

#include <fcl/fcl.h>

#include <memory>
#include <vector>

#include "asymov/geometry/collision_world.h"
#include "prism_distance.h"

namespace asymov::geometry::internal {

class FclCollisionWorld final : public CollisionWorld {
 public:
  static StatusOr<std::shared_ptr<const CollisionWorld>> build(const Scene& scene);

  bool isStaticValid(BodyId body, const Pose2& pose) const override;
  bool collide(BodyId a, const Pose2& pa, BodyId b, const Pose2& pb, bool allow_grasp_overlap) const override;
  double staticClearance(BodyId body, const Pose2& pose) const override;
  double bodyDistance(BodyId a, const Pose2& pa, BodyId b, const Pose2& pb) const override;
  bool insideBounds(BodyId body, const Pose2& pose) const override;
  std::vector<std::string> staticCollisions(BodyId body, const Pose2& pose) const override;

 private:
  struct ShapeGeometry {
    std::shared_ptr<fcl::CollisionGeometryd> geometry;
    fcl::Transform3d local;           // shape frame in the body frame
    double cx = 0, cy = 0;            // body-frame xy AABB centre
    double hx = 0, hy = 0;            // body-frame xy AABB half extents
    double bx = 0, by = 0;            // the same without the contact padding (the bounds test)
    double zmin = 0, zmax = 0;        // z range
    BodyId robot = kNoBody;           // the robot this shape belongs to (robots, robot part of composed)
    std::vector<BodyId> may_overlap;  // objects this shape may overlap under allow_grasp_overlap
    // A box (padded): centre, yaw and half extents in the body frame (the exact clearance).
    bool box = false;
    double ox = 0, oy = 0, oz = 0, ocos = 1, osin = 0, lx = 0, ly = 0, lz = 0;
  };
  struct BodyGeometry {
    std::vector<ShapeGeometry> shapes;
    double radius = 0;  // xy bounding circle about the body origin
    double zmin = 0, zmax = 0;
    bool all_boxes = false;
  };
  // A static box with its xy bounds (pruning of the exact clearance).
  struct StaticPrism {
    Prism prism;
    double xmin, xmax, ymin, ymax;
  };
  struct WorldBox {  // a shape's world-frame AABB
    double xmin, xmax, ymin, ymax, zmin, zmax;
  };
  struct Scratch;

  FclCollisionWorld() = default;
  Scratch& scratch() const;
  static WorldBox worldBox(const ShapeGeometry& s, double c, double sn, const Pose2& pose,
                           bool padded = true);
  bool staticQuery(BodyId body, const Pose2& pose, std::vector<std::string>* names) const;

  std::vector<BodyGeometry> geometries_;
  std::vector<std::unique_ptr<fcl::CollisionObjectd>> static_objects_;
  std::vector<std::size_t> static_owner_;  // static object -> index in static_obstacle_names_
  std::unique_ptr<fcl::DynamicAABBTreeCollisionManagerd> static_manager_;
  // Every static shape as a box (none of mesh, cylinder, sphere) and not too many of them: clearances
  // of all-box bodies are computed exactly (prism_distance.h) instead of by FCL's GJK.
  std::vector<StaticPrism> static_prisms_;
  bool exact_clearance_ = false;
  static constexpr std::size_t kMaxExactClearanceBoxes = 2048;
  // A box shape (s.box) placed at pose, whose yaw has cosine c and sine sn.
  static Prism worldPrism(const ShapeGeometry& s, const Pose2& pose, double c, double sn);
  double exactStaticClearance(const BodyGeometry& body, const Pose2& pose) const;
  bool exactStaticCollides(const BodyGeometry& body, const Pose2& pose) const;
  std::uint64_t uid_ = 0;
};

}  // namespace asymov::geometry::internal
