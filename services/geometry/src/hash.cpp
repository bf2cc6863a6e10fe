// FNV-1a hashing of shapes and files.
#include "hash.h"

#include <fstream>
#include <vector>

namespace asymov::geometry::internal {

void Hasher::shape(const Shape& s) {
  integer(static_cast<std::uint64_t>(s.kind));
  number(s.size_x);
  number(s.size_y);
  number(s.size_z);
  number(s.offset.x);
  number(s.offset.y);
  number(s.offset.z);
  number(s.offset.yaw);
  text(s.part);
  if (!s.file.empty()) integer(hashFile(s.file));
}

std::uint64_t hashFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return 0;
  Hasher h;
  std::vector<char> buffer(1 << 16);
  while (in) {
    in.read(buffer.data(), static_cast<std::streamsize>(buffer.size()));
    h.bytes(buffer.data(), static_cast<std::size_t>(in.gcount()));
  }
  return h.value();
}

}  // namespace asymov::geometry::internal
