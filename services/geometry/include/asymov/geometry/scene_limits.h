// The scene format's numeric limits (docs/scene-format.md, "Limits"), applied by the YAML loader to
// every number before anything reaches FCL or OMPL: FCL squares sizes and extents (1e154 overflows),
// the time parameterisation divides by speeds.
#pragma once

#include <cmath>

namespace asymov::geometry {

// Every number of a scene (coordinates, sizes, thicknesses, heights, angles, scales), after
// evaluating `pi` expressions, is finite and within [-kMaxSceneMagnitude, kMaxSceneMagnitude]
// (metres, radians).
constexpr double kMaxSceneMagnitude = 1e6;
// A robot's max_speed (m/s) and max_yaw_rate (rad/s) lie in [kMinSpeed, kMaxSpeed].
constexpr double kMinSpeed = 1e-3;
constexpr double kMaxSpeed = 100.0;
// A car-like (reeds_shepp) robot's turning radius is at least 1/kMaxExtentPerTurningRadius of the
// diagonal of the scene's bounds: OMPL's Reeds-Shepp curves work in units of the turning radius and
// assert their own precision (abort); poses 1e8 radii apart keep rounding errors near 1e-8, 100x below
// those checks' 1e-6.
constexpr double kMaxExtentPerTurningRadius = 1e8;

// The smallest turning radius allowed in bounds whose diagonal is `diagonal` metres.
inline double minTurningRadius(double diagonal) { return diagonal / kMaxExtentPerTurningRadius; }

}  // namespace asymov::geometry
