// Exact distance between boxes that are only rotated about z (every box of the scenes: walls, crates,
// robot parts, merged OctoMap voxels): an oriented rectangle in xy extruded over a z interval. The
// static clearance of the roadmap's clearance march is a minimum of these (FCL's GJK on box pairs was
// half of B1's planning time).
#pragma once

#include <vector>

namespace asymov::geometry::internal {

struct Prism {
  double cx = 0, cy = 0;      // centre in xy
  double c = 1, s = 0;        // cos, sin of the rectangle's yaw
  double hx = 0, hy = 0;      // half extents along its own axes
  double zmin = 0, zmax = 0;  // z interval
  // xy axis-aligned bounds (for pruning)
  double xmin() const;
  double xmax() const;
  double ymin() const;
  double ymax() const;
};

// A box of half extents (hx, hy, hz) centred at (x, y, z) in a frame, yawed by `yaw` in that frame,
// the frame at (fx, fy) yawed by `fyaw`.
Prism placePrism(double fx, double fy, double fyaw, double x, double y, double z, double yaw, double hx,
                 double hy, double hz);

// The same with the frame's and the box's yaw given by their cosines and sines (no trigonometry).
Prism placePrism(double fx, double fy, double fc, double fs, double x, double y, double z, double c, double s,
                 double hx, double hy, double hz);

// Euclidean distance between the two solids (0 when they touch or overlap).
double prismDistance(const Prism& a, const Prism& b);

// Do the two solids touch or overlap?
bool prismsIntersect(const Prism& a, const Prism& b);

// A lower bound of prismDistance from the xy bounds and z intervals (exact for axis-aligned boxes).
double prismBoundsDistance(const Prism& a, const Prism& b);

}  // namespace asymov::geometry::internal
