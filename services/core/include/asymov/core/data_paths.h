// Where a process finds the files it ships with (QoS profiles, benchmark problems): beside its own
// executable in an installed tree (<prefix>/bin/X -> <prefix>/share/asymov/...), else in the source
// tree it was built from (a build tree's binaries are never installed).
#pragma once

#include <string>

namespace asymov {

// The directory of the running executable (/proc/self/exe), empty if it cannot be read.
std::string executableDirectory();

// <prefix>/share/asymov/<relative> when the running executable is <prefix>/bin/... and that folder
// exists; otherwise `build_tree_fallback`.
std::string installedDataDirectory(const std::string& relative, const std::string& build_tree_fallback);

}  // namespace asymov
