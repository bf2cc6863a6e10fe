// Where a scheduled action's body is over time, for overlapping the actions of different robots in
// the team schedule (team_schedule.cpp): a body and its poses at times relative to the action's start,
// held before the first and after the last (the body rests there).
#pragma once

#include <vector>

#include "asymov/geometry/collision_world.h"

namespace asymov::hybrid {

struct TimedTrack {
  geometry::BodyId body = geometry::kNoBody;
  std::vector<double> times;  // relative to the action's start, increasing
  std::vector<geometry::Pose2> poses;

  // The pose at relative time `r` (linear between samples, held outside them).
  geometry::Pose2 at(double r) const;
};

// The interval of absolute times during which a track stands for its body: from the end of the
// previous action of that body to the start of the next one already scheduled.
struct TrackWindow {
  double from = -1e300;
  double until = 1e300;
};

// Are two tracks free of collision at every sample time of either (and at their ends) inside both
// windows, `a` starting at `start_a` and `b` at `start_b`? Samples at most `max_samples` per track.
bool tracksFree(const geometry::CollisionWorld& world, const TimedTrack& a, double start_a,
                const TrackWindow& window_a, const TimedTrack& b, double start_b, const TrackWindow& window_b,
                std::size_t max_samples = 240);

}  // namespace asymov::hybrid
