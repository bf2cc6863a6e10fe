// Scene files: what a scene YAML reads besides itself (meshes, OctoMaps, URDF files and the meshes
// they name), so that a scene can be sent to another process or host (the coordinator, a roadmap
// worker) with the files it needs, and written out there under the same relative names.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "asymov/core/status.h"
#include "asymov/geometry/scene.h"

namespace asymov::geometry {

struct SceneFile {
  std::string name;   // relative to the scene's folder ("maps/floor.bt"); never absolute, no ".."
  std::string bytes;  // the file's contents (binary: OctoMaps, STL)
};

// The files `scene` (as loaded from its file) reads that lie in its folder or below, with their
// bytes. Files elsewhere (an absolute path outside the folder) are not included: a copy of the scene
// finds them under the same absolute path, or says it cannot.
StatusOr<std::vector<SceneFile>> sceneFilesOf(const Scene& scene);

// `file`'s name relative to `folder` when it lies in it or below ("maps/floor.bt"); empty otherwise.
std::string nameInFolder(const std::filesystem::path& file, const std::filesystem::path& folder);

// INVALID_ARGUMENT unless `name` is a relative path without "." / ".." parts.
Status checkSceneFileName(const std::string& name);

// Writes `files` under `folder` (creating sub-folders), each name checked first.
Status writeSceneFiles(const std::filesystem::path& folder, const std::vector<SceneFile>& files);

}  // namespace asymov::geometry
