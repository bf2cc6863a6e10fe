// Timed tracks of scheduled actions and their pairwise collision check (see timed_track.h).
#include "timed_track.h"

#include <algorithm>

namespace asymov::hybrid {

geometry::Pose2 TimedTrack::at(double r) const {
  if (poses.empty()) return {};
  if (r <= times.front()) return poses.front();
  if (r >= times.back()) return poses.back();
  const auto k = static_cast<std::size_t>(std::upper_bound(times.begin(), times.end(), r) - times.begin());
  const double t0 = times[k - 1], t1 = times[k];
  const double f = t1 > t0 ? (r - t0) / (t1 - t0) : 1.0;
  const auto& p = poses[k - 1];
  const auto& q = poses[k];
  return {p.x + f * (q.x - p.x), p.y + f * (q.y - p.y),
          geometry::normalizeAngle(p.yaw + f * geometry::normalizeAngle(q.yaw - p.yaw))};
}

namespace {

void addSamples(const TimedTrack& track, double start, std::size_t max_samples, std::vector<double>& out) {
  const std::size_t n = track.times.size();
  if (n == 0) return;
  const std::size_t stride = std::max<std::size_t>(1, n / std::max<std::size_t>(1, max_samples));
  for (std::size_t k = 0; k < n; k += stride) out.push_back(start + track.times[k]);
  out.push_back(start + track.times.back());
}

}  // namespace

bool tracksFree(const geometry::CollisionWorld& world, const TimedTrack& a, double start_a,
                const TrackWindow& window_a, const TimedTrack& b, double start_b, const TrackWindow& window_b,
                std::size_t max_samples) {
  if (a.body == geometry::kNoBody || b.body == geometry::kNoBody) return false;
  std::vector<double> times;
  addSamples(a, start_a, max_samples, times);
  addSamples(b, start_b, max_samples, times);
  const double from = std::max(window_a.from, window_b.from);
  const double until = std::min(window_a.until, window_b.until);
  for (double t : times) {
    if (t < from || t >= until) continue;
    if (world.collide(a.body, a.at(t - start_a), b.body, b.at(t - start_b), true)) return false;
  }
  return true;
}

}  // namespace asymov::hybrid
