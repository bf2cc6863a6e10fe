// The count and log of refused samples (see guarded_type.h).
#include "asymov/transport/guarded_type.h"

#include <spdlog/spdlog.h>

#include <atomic>
#include <map>
#include <mutex>
#include <string>

namespace asymov::transport {

namespace {
std::atomic<std::uint64_t> g_malformed{0};
std::mutex g_mutex;
std::map<std::string, std::uint64_t>& perType() {
  static std::map<std::string, std::uint64_t> counts;
  return counts;
}
}  // namespace

std::uint64_t malformedSamples() { return g_malformed.load(); }

void noteMalformedSample(const char* type_name, const char* what) {
  ++g_malformed;
  std::uint64_t n = 0;
  {
    std::lock_guard lock(g_mutex);
    n = ++perType()[type_name];
  }
  if (n == 1 || n % 1000 == 0) {
    spdlog::warn("dds: refused a received {} sample that does not decode ({}); {} so far of this type",
                 type_name, what, n);
  }
}

}  // namespace asymov::transport
