// Triangle mesh reader for collision geometry: through assimp when built with it (ASYMOV_HAVE_ASSIMP),
// otherwise a built-in reader for STL (ASCII and binary) and Wavefront OBJ.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "asymov/core/status.h"

namespace asymov::geometry::internal {

struct TriangleMesh {
  std::vector<std::array<double, 3>> vertices;
  std::vector<std::array<int, 3>> triangles;
};

// Reads a mesh file (without assimp: .stl or .obj only; OBJ polygons are fanned into triangles).
StatusOr<TriangleMesh> readMesh(const std::string& path);

}  // namespace asymov::geometry::internal
