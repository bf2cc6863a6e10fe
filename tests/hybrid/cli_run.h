// Runs a real binary of the build for the CLI tests: its exit code, merged stdout+stderr, and the
// wall time it took (asymov_cli_test.cpp, hostile_input_cli_test.cpp).
#pragma once

#include <sys/wait.h>

#include <array>
#include <chrono>
#include <cstdio>
#include <string>

namespace asymov::testing {

struct CliRun {
  int code = -1;  // exit code; -1 for a signal (a crash)
  std::string output;
  double seconds = 0;
};

inline CliRun runBinary(const std::string& binary, const std::string& args) {
  const std::string cmd = binary + " " + args + " 2>&1";
  CliRun r;
  const auto t0 = std::chrono::steady_clock::now();
  FILE* pipe = popen(cmd.c_str(), "r");
  if (pipe == nullptr) return r;
  std::array<char, 4096> buf{};
  while (fgets(buf.data(), buf.size(), pipe) != nullptr) r.output += buf.data();
  const int status = pclose(pipe);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

}  // namespace asymov::testing
