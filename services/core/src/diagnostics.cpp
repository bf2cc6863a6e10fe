// Formatting of input diagnostics.
#include "asymov/core/diagnostics.h"

namespace asymov {

std::string Diagnostic::toString() const {
  std::string s = file;
  if (line > 0) {
    s.append(":").append(std::to_string(line));
    if (column > 0) s.append(":").append(std::to_string(column));
  }
  s.append(": ").append(message);
  return s;
}

std::string Diagnostics::toString() const {
  std::string s;
  for (const auto& d : items_) s += d.toString() + "\n";
  return s;
}

}  // namespace asymov
