// The `bench` sub-command: runs every problem of an IPC benchmark tree, one child process each
// (for isolation and a per-problem peak-memory figure), and prints a table.
#pragma once

#include <string>

namespace asymov::task {

struct BenchOptions {
  std::string directory;
  std::string search = "ehc";
  double time_limit = 60;
  std::string filter;  // substring of "domain/problem" to select problems
};

int runBench(const BenchOptions& options);

}  // namespace asymov::task
