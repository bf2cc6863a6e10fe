// SVG rendering of a roadmap over its scene (top view: bounds, obstacles, objects, robots, edges,
// nodes, optional paths), for the asymov-roadmap CLI and for eyeballing tests.
#pragma once

#include <string>
#include <vector>

#include "asymov/geometry/scene.h"
#include "asymov/roadmap/roadmap.h"

namespace asymov::roadmap {

struct SvgOptions {
  double pixels_per_metre = 40.0;
  bool draw_edges = true;
  bool draw_nodes = true;
  std::vector<Path> paths;  // drawn on top, in red
};

std::string renderSvg(const geometry::Scene& scene, const Roadmap& roadmap, const SvgOptions& options = {});

}  // namespace asymov::roadmap
