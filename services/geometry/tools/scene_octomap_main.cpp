// asymov-scene-octomap: samples the obstacle surfaces of a scene file into an OctoMap (.bt or .ot),
// e.g. for benchmark B7: asymov-scene-octomap problems/b1/scene.yaml b7.bt --resolution 0.05
#include <CLI/CLI.hpp>
#include <cstdio>

#include "asymov/core/exit_codes.h"
#include "asymov/core/version.h"
#include "asymov/geometry/octomap_builder.h"
#include "asymov/geometry/scene_loader.h"

int main(int argc, char** argv) {
  CLI::App app("Write the OctoMap of a scene's obstacles (points sampled on their surfaces)");
  app.set_version_flag("--version", std::string("asymov-scene-octomap ") + asymov::kVersion);
  std::string scene_file, output;
  asymov::geometry::OctoMapOptions options;
  app.add_option("scene", scene_file, "scene YAML file")->required();
  app.add_option("output", output, "output OctoMap file (.bt binary, .ot full)")->required();
  app.add_option("--resolution", options.resolution, "voxel size in metres")->check(CLI::PositiveNumber);
  app.add_flag("--include-conditional", options.include_conditional, "also obstacles with absent_when");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    return rc == 0 ? 0 : asymov::kExitInputError;
  }

  asymov::Diagnostics diagnostics;
  auto scene = asymov::geometry::loadScene(scene_file, diagnostics);
  if (!scene.isOk()) {
    std::fprintf(stderr, "%s", diagnostics.toString().c_str());
    return asymov::kExitInputError;
  }
  auto tree = asymov::geometry::buildOctoMap(*scene, options);
  if (!tree.isOk()) {
    std::fprintf(stderr, "%s: %s\n", scene_file.c_str(), tree.status().message().c_str());
    return asymov::kExitInputError;
  }
  if (auto s = asymov::geometry::writeOctoMap(**tree, output); !s.isOk()) {
    std::fprintf(stderr, "%s\n", s.message().c_str());
    return asymov::kExitInputError;
  }
  std::printf("%s: %zu leaf voxels of %.3f m\n", output.c_str(), (*tree)->getNumLeafNodes(),
              options.resolution);
  return asymov::kExitSolved;
}
