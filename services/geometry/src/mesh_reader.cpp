// STL (ASCII/binary) and OBJ readers producing a TriangleMesh.
#include "mesh_reader.h"

#ifdef ASYMOV_HAVE_ASSIMP
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <assimp/Importer.hpp>
#endif

#include <cstdint>
#include <cstring>
#include <fstream>
#include <sstream>

namespace asymov::geometry::internal {
namespace {

#ifndef ASYMOV_HAVE_ASSIMP
std::string lower(std::string s) {
  for (auto& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

StatusOr<TriangleMesh> readBinaryStl(const std::string& path, const std::string& data) {
  if (data.size() < 84) return invalidArgument(path + ": STL file too short");
  std::uint32_t count = 0;
  std::memcpy(&count, data.data() + 80, 4);
  if (data.size() < 84 + static_cast<std::size_t>(count) * 50) {
    return invalidArgument(path + ": binary STL announces " + std::to_string(count) +
                           " triangles but is truncated");
  }
  TriangleMesh mesh;
  for (std::uint32_t i = 0; i < count; ++i) {
    const char* rec = data.data() + 84 + static_cast<std::size_t>(i) * 50 + 12;
    std::array<int, 3> tri{};
    for (int k = 0; k < 3; ++k) {
      float v[3];
      std::memcpy(v, rec + 12 * k, 12);
      mesh.vertices.push_back({v[0], v[1], v[2]});
      tri[k] = static_cast<int>(mesh.vertices.size() - 1);
    }
    mesh.triangles.push_back(tri);
  }
  return mesh;
}

StatusOr<TriangleMesh> readAsciiStl(const std::string& path, const std::string& data) {
  std::istringstream in(data);
  TriangleMesh mesh;
  std::string word;
  std::vector<int> facet;
  while (in >> word) {
    if (word == "vertex") {
      std::array<double, 3> v{};
      if (!(in >> v[0] >> v[1] >> v[2])) return invalidArgument(path + ": bad vertex in ASCII STL");
      mesh.vertices.push_back(v);
      facet.push_back(static_cast<int>(mesh.vertices.size() - 1));
    } else if (word == "endfacet") {
      if (facet.size() != 3) return invalidArgument(path + ": ASCII STL facet without 3 vertices");
      mesh.triangles.push_back({facet[0], facet[1], facet[2]});
      facet.clear();
    }
  }
  return mesh;
}

StatusOr<TriangleMesh> readObj(const std::string& path, const std::string& data) {
  std::istringstream in(data);
  TriangleMesh mesh;
  std::string line;
  int line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    std::istringstream ls(line);
    std::string tag;
    ls >> tag;
    if (tag == "v") {
      std::array<double, 3> v{};
      if (!(ls >> v[0] >> v[1] >> v[2]))
        return invalidArgument(path + ":" + std::to_string(line_no) + ": bad vertex");
      mesh.vertices.push_back(v);
    } else if (tag == "f") {
      std::vector<int> idx;
      std::string item;
      while (ls >> item) {
        int i = 0;
        try {
          i = std::stoi(item.substr(0, item.find('/')));
        } catch (const std::exception&) {
          return invalidArgument(path + ":" + std::to_string(line_no) + ": bad face index '" + item + "'");
        }
        i = i < 0 ? static_cast<int>(mesh.vertices.size()) + i : i - 1;
        if (i < 0 || i >= static_cast<int>(mesh.vertices.size())) {
          return invalidArgument(path + ":" + std::to_string(line_no) + ": face index out of range");
        }
        idx.push_back(i);
      }
      if (idx.size() < 3)
        return invalidArgument(path + ":" + std::to_string(line_no) + ": face with < 3 vertices");
      for (std::size_t k = 1; k + 1 < idx.size(); ++k) mesh.triangles.push_back({idx[0], idx[k], idx[k + 1]});
    }
  }
  return mesh;
}

#endif  // !ASYMOV_HAVE_ASSIMP

#ifdef ASYMOV_HAVE_ASSIMP
// Any format assimp reads (STL, OBJ, DAE, PLY...), all meshes of the file with their node transforms.
StatusOr<TriangleMesh> readWithAssimp(const std::string& path) {
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(
      path, aiProcess_Triangulate | aiProcess_JoinIdenticalVertices | aiProcess_SortByPType);
  if (scene == nullptr || scene->mRootNode == nullptr) {
    return invalidArgument("cannot read mesh file '" + path + "': " + importer.GetErrorString());
  }
  TriangleMesh mesh;
  std::vector<std::pair<const aiNode*, aiMatrix4x4>> stack{
      {scene->mRootNode, scene->mRootNode->mTransformation}};
  while (!stack.empty()) {
    auto [node, transform] = stack.back();
    stack.pop_back();
    for (unsigned m = 0; m < node->mNumMeshes; ++m) {
      const aiMesh* part = scene->mMeshes[node->mMeshes[m]];
      const int base = static_cast<int>(mesh.vertices.size());
      for (unsigned v = 0; v < part->mNumVertices; ++v) {
        const aiVector3D p = transform * part->mVertices[v];
        mesh.vertices.push_back({p.x, p.y, p.z});
      }
      for (unsigned f = 0; f < part->mNumFaces; ++f) {
        const aiFace& face = part->mFaces[f];
        if (face.mNumIndices != 3) continue;  // points and lines carry no volume
        mesh.triangles.push_back({base + static_cast<int>(face.mIndices[0]),
                                  base + static_cast<int>(face.mIndices[1]),
                                  base + static_cast<int>(face.mIndices[2])});
      }
    }
    for (unsigned c = 0; c < node->mNumChildren; ++c) {
      stack.emplace_back(node->mChildren[c], transform * node->mChildren[c]->mTransformation);
    }
  }
  return mesh;
}
#endif

}  // namespace

StatusOr<TriangleMesh> readMesh(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return notFound("mesh file '" + path + "' cannot be read");
#ifdef ASYMOV_HAVE_ASSIMP
  in.close();
  StatusOr<TriangleMesh> mesh = readWithAssimp(path);
#else
  std::string data((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string name = lower(path);
  StatusOr<TriangleMesh> mesh = invalidArgument("mesh file '" + path + "' must end in .stl or .obj");
  if (name.ends_with(".stl")) {
    const bool ascii = data.rfind("solid", 0) == 0 && data.find("facet") != std::string::npos;
    mesh = ascii ? readAsciiStl(path, data) : readBinaryStl(path, data);
  } else if (name.ends_with(".obj")) {
    mesh = readObj(path, data);
  }
#endif
  if (mesh.isOk() && mesh->triangles.empty())
    return invalidArgument("mesh file '" + path + "' has no triangles");
  return mesh;
}

}  // namespace asymov::geometry::internal
