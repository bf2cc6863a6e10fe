// Loading a YAML scene file (format: docs/scene-format.md) into a Scene, with all problems reported.
#pragma once

#include <string>

#include "asymov/core/diagnostics.h"
#include "asymov/core/status.h"
#include "asymov/geometry/scene.h"

namespace asymov::geometry {

// Loads and checks a YAML scene. ALL problems are reported at once in `diagnostics` as
// "file:line:col: message": syntax errors, unknown keys, missing fields, wrong types, negative sizes,
// unknown references (grasp robot/object, placement regions, overlap parts), duplicate names,
// unreadable mesh/OctoMap files, and bodies that start in collision (naming both bodies) or outside
// the bounds. Relative file paths (meshes, OctoMaps) are resolved against the scene file's folder.
// Returns INVALID_ARGUMENT (NOT_FOUND if the file cannot be read) when diagnostics gained any entry.
StatusOr<Scene> loadScene(const std::string& path, Diagnostics& diagnostics);

// Same, from YAML text; `file_name` is used in the diagnostics and to resolve relative paths.
StatusOr<Scene> loadSceneFromString(const std::string& yaml_text, const std::string& file_name,
                                    Diagnostics& diagnostics);

}  // namespace asymov::geometry
