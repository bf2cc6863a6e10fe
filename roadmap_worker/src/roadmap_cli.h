// The asymov-roadmap command line: `build` grows (or loads and extends) a roadmap for a scene and a
// robot (optionally carrying an object), prints statistics and renders an SVG; `query` also plans a
// path between two configurations. Returns a process exit code (asymov/core/exit_codes.h).
#pragma once

#include <ostream>

namespace asymov::roadmap_cli {

int runRoadmapCli(int argc, const char* const* argv, std::ostream& out, std::ostream& err);

}  // namespace asymov::roadmap_cli
