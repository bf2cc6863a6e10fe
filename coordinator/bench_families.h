// Generated problem families of `asymov bench-gen --family F` and `asymov bench --suite random`
// (docs/benchmarks.md "Generated families"): crate-wall, relay, clutter and warehouse (B6), each
// instance drawn from a seed (same seed -> byte-identical files), mirrored/rotated at random and with
// holonomic or car-like robots.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "asymov/core/status.h"
#include "bench_gen.h"

namespace asymov::coordinator {

inline const std::vector<std::string> kFamilies = {"crate-wall", "relay", "clutter", "warehouse"};

struct FamilySpec {
  std::string family;
  std::uint64_t seed = 1;
  // Sizes; 0 = drawn from the seed within the suite's range. Which apply depends on the family:
  // crate-wall: columns, rows, payloads, robots; relay: rooms, payloads, robots; clutter: boxes
  // (clutter), payloads (goal boxes), robots; warehouse: rooms, boxes, robots.
  int columns = 0, rows = 0, payloads = 0, robots = 0, rooms = 0, boxes = 0;
  std::string steering = "random";  // holonomic | carlike | random (drawn from the seed)
  // -1 = drawn from the seed; else bit 0 mirror x, bit 1 mirror y, bits 2-3 quarter turns (0..15).
  // The warehouse family is never turned (its B6 generator writes the scene directly).
  int orientation = -1;
};

// INVALID_ARGUMENT naming the unknown family, the size out of range (crate-wall columns 1..4, rows
// 1..6; relay rooms 2..4; clutter boxes 0..8; payloads 1..3; robots 1..3; warehouse as
// generateWarehouse), a bad steering or orientation.
StatusOr<WarehouseInstance> generateFamily(const FamilySpec& spec);

// The first line of the instance's problem.pddl without its "; ": the bench-gen command that writes it.
std::string instanceCommand(const WarehouseInstance& instance);

// Instance I of the random suite of SEED: family I mod 4, sizes, steering and orientation drawn
// from a stream of (SEED, I) within the suite's ranges (up to 4 columns x 6 rows, 3 payloads,
// 3 robots, 3 rooms).
FamilySpec randomSuiteSpec(std::uint64_t seed, int index);

}  // namespace asymov::coordinator
