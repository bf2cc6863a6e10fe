// asymov-roadmap: entry point of the roadmap CLI (see roadmap_cli.h).
#include <iostream>

#include "roadmap_cli.h"

int main(int argc, char** argv) {
  return asymov::roadmap_cli::runRoadmapCli(argc, argv, std::cout, std::cerr);
}
