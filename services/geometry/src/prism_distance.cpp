// Distances between z-extruded oriented rectangles: separating axes for overlap, vertex-to-edge
// distances otherwise (the closest points of two disjoint convex polygons include a vertex of one).
#include "prism_distance.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace asymov::geometry::internal {
namespace {

struct P {
  double x, y;
};

std::array<P, 4> corners(const Prism& r) {
  const double ax = r.c * r.hx, ay = r.s * r.hx;   // half x axis
  const double bx = -r.s * r.hy, by = r.c * r.hy;  // half y axis
  return {P{r.cx + ax + bx, r.cy + ay + by}, P{r.cx - ax + bx, r.cy - ay + by},
          P{r.cx - ax - bx, r.cy - ay - by}, P{r.cx + ax - bx, r.cy + ay - by}};
}

// Do the projections of the two rectangles on axis (ux, uy) overlap (touching counts)?
bool overlapOn(const std::array<P, 4>& a, const std::array<P, 4>& b, double ux, double uy) {
  double amin = 1e300, amax = -1e300, bmin = 1e300, bmax = -1e300;
  for (const P& p : a) {
    const double d = p.x * ux + p.y * uy;
    amin = std::min(amin, d);
    amax = std::max(amax, d);
  }
  for (const P& p : b) {
    const double d = p.x * ux + p.y * uy;
    bmin = std::min(bmin, d);
    bmax = std::max(bmax, d);
  }
  return amin <= bmax && bmin <= amax;
}

double pointSegment2(const P& p, const P& a, const P& b) {
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double len2 = dx * dx + dy * dy;
  double t = len2 > 0 ? ((p.x - a.x) * dx + (p.y - a.y) * dy) / len2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  const double ex = a.x + t * dx - p.x, ey = a.y + t * dy - p.y;
  return ex * ex + ey * ey;
}

double zGap(const Prism& a, const Prism& b) { return std::max({0.0, a.zmin - b.zmax, b.zmin - a.zmax}); }

}  // namespace

double Prism::xmin() const { return cx - (std::fabs(c) * hx + std::fabs(s) * hy); }
double Prism::xmax() const { return cx + (std::fabs(c) * hx + std::fabs(s) * hy); }
double Prism::ymin() const { return cy - (std::fabs(s) * hx + std::fabs(c) * hy); }
double Prism::ymax() const { return cy + (std::fabs(s) * hx + std::fabs(c) * hy); }

Prism placePrism(double fx, double fy, double fyaw, double x, double y, double z, double yaw, double hx,
                 double hy, double hz) {
  return placePrism(fx, fy, std::cos(fyaw), std::sin(fyaw), x, y, z, std::cos(yaw), std::sin(yaw), hx, hy,
                    hz);
}

Prism placePrism(double fx, double fy, double fc, double fs, double x, double y, double z, double c, double s,
                 double hx, double hy, double hz) {
  Prism p;
  p.cx = fx + fc * x - fs * y;
  p.cy = fy + fs * x + fc * y;
  p.c = fc * c - fs * s;
  p.s = fs * c + fc * s;
  p.hx = hx;
  p.hy = hy;
  p.zmin = z - hz;
  p.zmax = z + hz;
  return p;
}

bool prismsIntersect(const Prism& a, const Prism& b) {
  if (a.zmax < b.zmin || b.zmax < a.zmin) return false;
  const auto ca = corners(a), cb = corners(b);
  return overlapOn(ca, cb, a.c, a.s) && overlapOn(ca, cb, -a.s, a.c) && overlapOn(ca, cb, b.c, b.s) &&
         overlapOn(ca, cb, -b.s, b.c);
}

double prismBoundsDistance(const Prism& a, const Prism& b) {
  const double dx = std::max({0.0, a.xmin() - b.xmax(), b.xmin() - a.xmax()});
  const double dy = std::max({0.0, a.ymin() - b.ymax(), b.ymin() - a.ymax()});
  const double dz = zGap(a, b);
  return std::sqrt(dx * dx + dy * dy + dz * dz);
}

double prismDistance(const Prism& a, const Prism& b) {
  const auto ca = corners(a), cb = corners(b);
  const double dz = zGap(a, b);
  const bool overlap = overlapOn(ca, cb, a.c, a.s) && overlapOn(ca, cb, -a.s, a.c) &&
                       overlapOn(ca, cb, b.c, b.s) && overlapOn(ca, cb, -b.s, b.c);
  if (overlap) return dz;
  double d2 = 1e300;
  for (int i = 0; i < 4; ++i) {
    const P& a0 = ca[static_cast<std::size_t>(i)];
    const P& a1 = ca[static_cast<std::size_t>((i + 1) % 4)];
    const P& b0 = cb[static_cast<std::size_t>(i)];
    const P& b1 = cb[static_cast<std::size_t>((i + 1) % 4)];
    for (int k = 0; k < 4; ++k) {
      d2 = std::min(d2, pointSegment2(cb[static_cast<std::size_t>(k)], a0, a1));
      d2 = std::min(d2, pointSegment2(ca[static_cast<std::size_t>(k)], b0, b1));
    }
  }
  return std::sqrt(d2 + dz * dz);
}

}  // namespace asymov::geometry::internal
