// This process's resident memory and the machine's physical memory (Linux /proc, sysconf), for
// searches that stop with a clear error at a memory limit instead of being killed by the kernel.
#pragma once

#include <cstddef>

namespace asymov {

// Resident set size of this process in MiB (/proc/self/statm); 0 when it cannot be read.
std::size_t residentMegabytes();
// Physical memory of the machine in MiB; 0 when unknown.
std::size_t physicalMegabytes();

}  // namespace asymov
