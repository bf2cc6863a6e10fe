// libFuzzer harness: PDDL reader, parser, normaliser and grounder. The input is a domain and a
// problem separated by a NUL byte (no NUL: the same text is both). Grounding runs under a 1 s
// deadline so that legal but huge tasks end as DEADLINE_EXCEEDED, not as fuzzer timeouts.
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <string>

#include "asymov/symbolic/task.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string input(reinterpret_cast<const char*>(data), size);
  const auto split = input.find('\0');
  const std::string domain = split == std::string::npos ? input : input.substr(0, split);
  const std::string problem = split == std::string::npos ? input : input.substr(split + 1);
  asymov::Diagnostics diagnostics;
  auto task = asymov::symbolic::loadTaskFromText(domain, "domain.pddl", problem, "problem.pddl", diagnostics,
                                                 asymov::Deadline::in(std::chrono::seconds(1)));
  if (task.isOk()) (void)(*task)->numActions();
  return 0;
}
