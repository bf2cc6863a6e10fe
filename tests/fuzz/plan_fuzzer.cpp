// libFuzzer harness: the plan file reader (limits pre-scan, JSON, schema) and, for every plan it
// accepts, the independent validator without its symbolic part (no PDDL files are named).
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <fstream>
#include <string>

#include "asymov/plan/plan_json.h"
#include "asymov/plan/plan_validator.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string path = "/tmp/asymov-plan-fuzz-" + std::to_string(::getpid()) + ".json";
  {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  asymov::Diagnostics diagnostics;
  auto plan = asymov::plan::readPlanJson(path, diagnostics);
  if (!plan.isOk()) return 0;
  asymov::plan::ValidationOptions options;
  options.check_symbolic = false;
  (void)asymov::plan::validatePlan(*plan, options).valid;
  return 0;
}
