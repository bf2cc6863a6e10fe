// Lowercase hex of raw bytes (GUID prefixes, goal ids).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

namespace asymov::ros2::internal {

inline std::string hexOf(const std::uint8_t* bytes, std::size_t count) {
  static constexpr char kDigits[] = "0123456789abcdef";
  std::string out;
  out.reserve(2 * count);
  for (std::size_t i = 0; i < count; ++i) {
    out += kDigits[bytes[i] >> 4];
    out += kDigits[bytes[i] & 0xf];
  }
  return out;
}

}  // namespace asymov::ros2::internal
