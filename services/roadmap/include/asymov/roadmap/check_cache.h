// CheckCache: thread-safe memo of lazy validity checks of roadmap elements (edges, nodes) against one
// other body at one pose — the cache keyed by (edge, body, body configuration) of aSyMov §2.1.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <shared_mutex>
#include <unordered_map>

#include "asymov/geometry/pose2.h"

namespace asymov::roadmap {

struct CheckKey {
  std::int64_t element = 0;               // edge id (>= 0) or -1 - node id (< 0)
  int body = 0;                           // the other body
  std::int64_t qx = 0, qy = 0, qyaw = 0;  // its pose, quantised (1 micrometre / 1 microradian)
  bool allow_overlap = false;
  bool operator==(const CheckKey&) const = default;
};

inline constexpr double kCacheQuantum = 1e-6;

CheckKey makeCheckKey(std::int64_t element, int body, const geometry::Pose2& pose, bool allow_overlap);

struct CheckKeyHash {
  std::size_t operator()(const CheckKey& k) const noexcept;
};

class CheckCache {
 public:
  explicit CheckCache(std::size_t max_entries = 1u << 20) : max_entries_(max_entries) {}
  std::optional<bool> find(const CheckKey& key) const;
  // Stores a result; when full, the cache is emptied first (results are cheap to recompute).
  void insert(const CheckKey& key, bool free);
  std::size_t size() const;
  void clear();
  std::size_t memoryBytes() const;

 private:
  std::size_t max_entries_;
  mutable std::shared_mutex mutex_;
  std::unordered_map<CheckKey, bool, CheckKeyHash> map_;
};

}  // namespace asymov::roadmap
