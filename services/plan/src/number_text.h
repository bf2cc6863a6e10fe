// The validator's number format in its messages: three decimals.
#pragma once

#include <cstdio>
#include <string>

namespace asymov::plan::internal {

inline std::string num(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.3f", v);
  return buf;
}

}  // namespace asymov::plan::internal
