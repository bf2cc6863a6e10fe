// Roadmap service wire helpers: conversions, snapshots through the persistence format, history hash.
#include "asymov/roadmap_rpc/roadmap_codec.h"

#include <unistd.h>

#include <atomic>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>

namespace asymov::roadmap_rpc {

namespace {

std::uint64_t fnvMix(std::uint64_t h, const void* data, std::size_t n) {
  const auto* bytes = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < n; ++i) {
    h ^= bytes[i];
    h *= 0x100000001b3ULL;
  }
  return h;
}

// A file name no other thread or process uses.
std::filesystem::path scratchFile() {
  static std::atomic<std::uint64_t> counter{0};
  return std::filesystem::temp_directory_path() /
         ("asymov-roadmap-snapshot-" + std::to_string(::getpid()) + "-" + std::to_string(counter++) + ".bin");
}

}  // namespace

geometry::Pose2 poseFromWire(const Pose& pose) { return {pose.x(), pose.y(), pose.yaw()}; }

Pose poseToWire(const geometry::Pose2& pose) {
  Pose out;
  out.x(pose.x);
  out.y(pose.y);
  out.yaw(pose.yaw);
  return out;
}

roadmap::RoadmapSettings settingsFromWire(const RoadmapSettings& wire) {
  roadmap::RoadmapSettings s;
  s.seed = wire.seed();
  s.steering = wire.reeds_shepp() ? geometry::Steering::kReedsShepp : geometry::Steering::kHolonomic;
  s.turning_radius = wire.turning_radius();
  s.resolution = wire.resolution();
  s.connection_radius = wire.connection_radius();
  s.max_neighbours = wire.max_neighbours();
  s.cycle_factor = wire.cycle_factor();
  s.min_cycle_length = wire.min_cycle_length();
  s.max_consecutive_failures = wire.max_consecutive_failures();
  return s;
}

RoadmapSettings settingsToWire(const roadmap::RoadmapSettings& s) {
  RoadmapSettings wire;
  wire.seed(s.seed);
  wire.reeds_shepp(s.steering == geometry::Steering::kReedsShepp);
  wire.turning_radius(s.turning_radius);
  wire.resolution(s.resolution);
  wire.connection_radius(s.connection_radius);
  wire.max_neighbours(s.max_neighbours);
  wire.cycle_factor(s.cycle_factor);
  wire.min_cycle_length(s.min_cycle_length);
  wire.max_consecutive_failures(s.max_consecutive_failures);
  return wire;
}

Status checkSettings(const roadmap::RoadmapSettings& s) {
  auto positive = [](double v) { return std::isfinite(v) && v > 0; };
  if (!positive(s.turning_radius)) return invalidArgument("settings.turning_radius must be > 0");
  if (!positive(s.resolution) || s.resolution < 1e-4)
    return invalidArgument("settings.resolution must be >= 1e-4");
  if (!positive(s.connection_radius)) return invalidArgument("settings.connection_radius must be > 0");
  if (s.max_neighbours < 1 || s.max_neighbours > 1000)
    return invalidArgument("settings.max_neighbours must be in 1..1000");
  if (!std::isfinite(s.cycle_factor) || s.cycle_factor < 0)
    return invalidArgument("settings.cycle_factor must be >= 0");
  if (!std::isfinite(s.min_cycle_length) || s.min_cycle_length < 0)
    return invalidArgument("settings.min_cycle_length must be >= 0");
  if (s.max_consecutive_failures < 1)
    return invalidArgument("settings.max_consecutive_failures must be >= 1");
  return Status::ok();
}

StatusOr<Bytes> snapshotBytes(const roadmap::Roadmap& map) {
  const auto path = scratchFile();
  if (Status st = map.save(path.string()); !st.isOk()) return st;
  std::ifstream in(path, std::ios::binary);
  Bytes bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const bool ok = static_cast<bool>(in) || in.eof();
  in.close();
  std::error_code ignored;
  std::filesystem::remove(path, ignored);
  if (!ok || bytes.empty())
    return unavailable("cannot read back the roadmap snapshot '" + path.string() + "'");
  return bytes;
}

StatusOr<std::unique_ptr<roadmap::Roadmap>> roadmapFromSnapshot(
    const Bytes& snapshot, std::shared_ptr<const geometry::CollisionWorld> world, geometry::BodyId body,
    roadmap::RoadmapType type, const roadmap::RoadmapSettings& settings) {
  const auto path = scratchFile();
  {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(snapshot.data()), static_cast<std::streamsize>(snapshot.size()));
    if (!out) return unavailable("cannot write the roadmap snapshot '" + path.string() + "'");
  }
  auto map = roadmap::Roadmap::load(path.string(), std::move(world), body, type, settings);
  std::error_code ignored;
  std::filesystem::remove(path, ignored);
  return map;
}

std::uint64_t nextHistoryHash(std::uint64_t base, std::span<const geometry::Pose2> inserted,
                              std::uint32_t n_nodes) {
  std::uint64_t h = fnvMix(0xcbf29ce484222325ULL, &base, sizeof base);
  const std::uint64_t count = inserted.size();
  h = fnvMix(h, &count, sizeof count);
  for (const auto& p : inserted) {
    h = fnvMix(h, &p.x, sizeof p.x);
    h = fnvMix(h, &p.y, sizeof p.y);
    h = fnvMix(h, &p.yaw, sizeof p.yaw);
  }
  h = fnvMix(h, &n_nodes, sizeof n_nodes);
  return h == 0 ? 1 : h;  // 0 means "new roadmap" on the wire
}

}  // namespace asymov::roadmap_rpc
