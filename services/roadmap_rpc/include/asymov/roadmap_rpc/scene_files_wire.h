// geometry::SceneFile <-> common::SceneFile (idl/common.idl): the files a scene reads, as they travel
// with it in a PlanRequest (client -> coordinator) and a LoadSceneRequest (coordinator -> worker).
#pragma once

#include <asymov/idl/common.h>

#include <vector>

#include "asymov/geometry/scene_files.h"

namespace asymov::roadmap_rpc {

inline std::vector<common::SceneFile> sceneFilesToWire(const std::vector<geometry::SceneFile>& files) {
  std::vector<common::SceneFile> out;
  out.reserve(files.size());
  for (const auto& f : files) {
    common::SceneFile w;
    w.name(f.name);
    w.bytes(std::vector<std::uint8_t>(f.bytes.begin(), f.bytes.end()));
    out.push_back(std::move(w));
  }
  return out;
}

inline std::vector<geometry::SceneFile> sceneFilesFromWire(const std::vector<common::SceneFile>& files) {
  std::vector<geometry::SceneFile> out;
  out.reserve(files.size());
  for (const auto& f : files) out.push_back({f.name(), std::string(f.bytes().begin(), f.bytes().end())});
  return out;
}

}  // namespace asymov::roadmap_rpc
