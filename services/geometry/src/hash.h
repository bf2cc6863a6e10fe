// FNV-1a hashing of plain values, shapes and files, for geometry/body hashes (roadmap persistence).
#pragma once

#include <cstdint>
#include <cstring>
#include <string_view>

#include "asymov/geometry/shape.h"

namespace asymov::geometry::internal {

class Hasher {
 public:
  void bytes(const void* data, std::size_t n) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < n; ++i) {
      value_ ^= p[i];
      value_ *= 1099511628211ULL;
    }
  }
  void number(double v) {
    if (v == 0.0) v = 0.0;  // -0 == +0
    bytes(&v, sizeof v);
  }
  void integer(std::uint64_t v) { bytes(&v, sizeof v); }
  void text(std::string_view s) {
    integer(s.size());
    bytes(s.data(), s.size());
  }
  // Kind, sizes, offset, part and (for files) the file's contents.
  void shape(const Shape& s);
  std::uint64_t value() const { return value_; }

 private:
  std::uint64_t value_ = 14695981039346656037ULL;
};

// FNV-1a of a file's bytes (0 if it cannot be read).
std::uint64_t hashFile(const std::string& path);

}  // namespace asymov::geometry::internal
