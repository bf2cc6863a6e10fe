// The colours of a plan's bodies, shared by every picture of it (SVG, the HTML viewer, the ROS 2
// markers): robot k of the plan's bodies (in their order) gets kRobotColours[k % size].
#pragma once

#include <array>
#include <cstdio>
#include <string>

namespace asymov::plan {

struct Colour {
  float r, g, b;
  std::string hex() const {
    char buf[8];
    auto byte = [](float v) { return static_cast<unsigned>(v * 255.0F + 0.5F); };
    std::snprintf(buf, sizeof buf, "#%02x%02x%02x", byte(r), byte(g), byte(b));
    return buf;
  }
};

inline constexpr std::array<Colour, 7> kRobotColours{{{0.839F, 0.153F, 0.157F},    // #d62728
                                                      {0.122F, 0.467F, 0.706F},    // #1f77b4
                                                      {0.173F, 0.627F, 0.173F},    // #2ca02c
                                                      {0.580F, 0.404F, 0.741F},    // #9467bd
                                                      {1.000F, 0.498F, 0.055F},    // #ff7f0e
                                                      {0.090F, 0.745F, 0.812F},    // #17becf
                                                      {0.890F, 0.467F, 0.761F}}};  // #e377c2
inline constexpr Colour kObjectColour{0.549F, 0.427F, 0.192F};                     // #8c6d31
inline constexpr Colour kObstacleColour{0.620F, 0.620F, 0.620F};                   // #9e9e9e

inline const Colour& robotColour(std::size_t k) { return kRobotColours[k % kRobotColours.size()]; }

}  // namespace asymov::plan
