// residentMegabytes() and physicalMegabytes() (process_memory.h).
#include "asymov/core/process_memory.h"

#include <unistd.h>

#include <cstdio>

namespace asymov {

std::size_t residentMegabytes() {
  std::FILE* f = std::fopen("/proc/self/statm", "r");
  if (!f) return 0;
  unsigned long size = 0, resident = 0;
  const int n = std::fscanf(f, "%lu %lu", &size, &resident);
  std::fclose(f);
  if (n != 2) return 0;
  const long page = sysconf(_SC_PAGESIZE);
  return page > 0 ? static_cast<std::size_t>(resident) * static_cast<std::size_t>(page) / (1024 * 1024) : 0;
}

std::size_t physicalMegabytes() {
  const long pages = sysconf(_SC_PHYS_PAGES), page = sysconf(_SC_PAGESIZE);
  if (pages <= 0 || page <= 0) return 0;
  return static_cast<std::size_t>(pages) / 1024 * static_cast<std::size_t>(page) / 1024;
}

}  // namespace asymov
