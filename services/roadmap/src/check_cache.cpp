// CheckCache implementation: a shared-mutex protected hash map.
#include "asymov/roadmap/check_cache.h"

#include <cmath>
#include <mutex>

namespace asymov::roadmap {
namespace {
std::uint64_t mix(std::uint64_t h, std::uint64_t v) {
  h ^= v + 0x9e3779b97f4a7c15ULL + (h << 6) + (h >> 2);
  return h;
}
std::int64_t quantise(double v) { return static_cast<std::int64_t>(std::llround(v / kCacheQuantum)); }
}  // namespace

CheckKey makeCheckKey(std::int64_t element, int body, const geometry::Pose2& pose, bool allow_overlap) {
  return {
      element,      body, quantise(pose.x), quantise(pose.y), quantise(geometry::normalizeAngle(pose.yaw)),
      allow_overlap};
}

std::size_t CheckKeyHash::operator()(const CheckKey& k) const noexcept {
  std::uint64_t h = static_cast<std::uint64_t>(k.element);
  h = mix(h, static_cast<std::uint64_t>(k.body));
  h = mix(h, static_cast<std::uint64_t>(k.qx));
  h = mix(h, static_cast<std::uint64_t>(k.qy));
  h = mix(h, static_cast<std::uint64_t>(k.qyaw));
  h = mix(h, k.allow_overlap ? 1u : 0u);
  // Final avalanche (splitmix64): the combine alone leaves nearby poses in nearby buckets.
  h ^= h >> 30;
  h *= 0xbf58476d1ce4e5b9ULL;
  h ^= h >> 27;
  h *= 0x94d049bb133111ebULL;
  h ^= h >> 31;
  return static_cast<std::size_t>(h);
}

std::optional<bool> CheckCache::find(const CheckKey& key) const {
  std::shared_lock lock(mutex_);
  auto it = map_.find(key);
  if (it == map_.end()) return std::nullopt;
  return it->second;
}

void CheckCache::insert(const CheckKey& key, bool free) {
  std::unique_lock lock(mutex_);
  if (map_.size() >= max_entries_) map_.clear();
  map_.emplace(key, free);
}

std::size_t CheckCache::size() const {
  std::shared_lock lock(mutex_);
  return map_.size();
}

void CheckCache::clear() {
  std::unique_lock lock(mutex_);
  map_.clear();
}

std::size_t CheckCache::memoryBytes() const {
  std::shared_lock lock(mutex_);
  return map_.size() * (sizeof(CheckKey) + sizeof(bool) + 2 * sizeof(void*)) +
         map_.bucket_count() * sizeof(void*);
}

}  // namespace asymov::roadmap
