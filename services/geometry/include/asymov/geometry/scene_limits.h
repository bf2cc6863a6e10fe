// The scene format's numeric limits (docs/scene-format.md, "Limits"), applied by the YAML loader to
// every number before anything reaches FCL or OMPL: FCL squares sizes and extents (1e154 overflows),
// the time parameterisation divides by speeds.
#pragma once

namespace asymov::geometry {

// Every number of a scene (coordinates, sizes, thicknesses, heights, angles, scales), after
// evaluating `pi` expressions, is finite and within [-kMaxSceneMagnitude, kMaxSceneMagnitude]
// (metres, radians).
constexpr double kMaxSceneMagnitude = 1e6;
// A robot's max_speed (m/s) and max_yaw_rate (rad/s) lie in [kMinSpeed, kMaxSpeed].
constexpr double kMinSpeed = 1e-3;
constexpr double kMaxSpeed = 100.0;

}  // namespace asymov::geometry
