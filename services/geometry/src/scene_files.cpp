// sceneFilesOf / writeSceneFiles: the files a scene needs, carried with it to another process.
#include "asymov/geometry/scene_files.h"

#include <fstream>
#include <set>
#include <sstream>

namespace asymov::geometry {
namespace fs = std::filesystem;

namespace {

void addShapeFiles(const std::vector<Shape>& shapes, std::set<std::string>& out) {
  for (const auto& shape : shapes) {
    if (!shape.file.empty()) out.insert(shape.file);
  }
}

}  // namespace

StatusOr<std::vector<SceneFile>> sceneFilesOf(const Scene& scene) {
  std::set<std::string> files(scene.urdf_files.begin(), scene.urdf_files.end());
  for (const auto& o : scene.obstacles) addShapeFiles(o.shapes, files);
  for (const auto& r : scene.robots) addShapeFiles(r.shapes, files);
  for (const auto& o : scene.objects) addShapeFiles(o.shapes, files);
  const fs::path parent = fs::path(scene.file).parent_path();
  const fs::path folder = fs::absolute(parent.empty() ? fs::path(".") : parent).lexically_normal();
  std::vector<SceneFile> out;
  for (const auto& file : files) {
    const std::string name = nameInFolder(file, folder);
    if (name.empty()) continue;
    std::ifstream in(file, std::ios::binary);
    if (!in) return notFound(scene.file + ": cannot read '" + file + "', a file the scene names");
    std::ostringstream bytes;
    bytes << in.rdbuf();
    out.push_back({name, bytes.str()});
  }
  return out;
}

std::string nameInFolder(const fs::path& file, const fs::path& folder) {
  const std::string name =
      file.lexically_normal().lexically_relative(folder.lexically_normal()).generic_string();
  return !name.empty() && checkSceneFileName(name).isOk() ? name : std::string();
}

Status checkSceneFileName(const std::string& name) {
  const fs::path path(name);
  bool ok = !name.empty() && path.is_relative() && name.find('\0') == std::string::npos;
  for (const auto& part : path) {
    if (part == "." || part == ".." || part.empty()) ok = false;
  }
  if (!ok)
    return invalidArgument("scene file name '" + name +
                           "' must be a relative path inside the scene's folder");
  return Status::ok();
}

Status writeSceneFiles(const fs::path& folder, const std::vector<SceneFile>& files) {
  for (const auto& file : files) {
    if (Status st = checkSceneFileName(file.name); !st.isOk()) return st;
    const fs::path path = folder / file.name;
    std::error_code error;
    fs::create_directories(path.parent_path(), error);
    std::ofstream out(path, std::ios::binary);
    out.write(file.bytes.data(), static_cast<std::streamsize>(file.bytes.size()));
    if (!out) return unavailable("cannot write " + path.string());
  }
  return Status::ok();
}

}  // namespace asymov::geometry
