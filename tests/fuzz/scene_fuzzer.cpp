// libFuzzer harness: the YAML scene loader, then the FCL collision world of every scene it accepts
// (the loader's limits must keep FCL from ever seeing an overflowing size).
#include <cstddef>
#include <cstdint>
#include <string>

#include "asymov/geometry/collision_world.h"
#include "asymov/geometry/scene_loader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  asymov::Diagnostics diagnostics;
  auto scene = asymov::geometry::loadSceneFromString(text, "scene.yaml", diagnostics);
  if (!scene.isOk()) return 0;
  auto world = asymov::geometry::CollisionWorld::create(*scene);
  (void)world.isOk();
  return 0;
}
