// Footprints for drawing a plan (SVG picture, HTML viewer): shapes reduced to their xy outline.
#pragma once

#include <vector>

#include "asymov/geometry/shape.h"
#include "fcl_body.h"

namespace asymov::plan::internal {

// Only what drawing needs: box corners, the radius of round shapes, mesh/OctoMap files through
// their FCL bounding box when readable.
FclShape footprintShape(const geometry::Shape& shape);

// Occupied OctoMap cells projected to xy (at most 50,000, duplicates merged), in the shape's frame
// composed with its offset.
std::vector<Rect> octreeFootprint(const geometry::Shape& shape);

}  // namespace asymov::plan::internal
