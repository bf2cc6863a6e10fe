// SteeringSpace implementation over OMPL's SE2StateSpace and ReedsSheppStateSpace.
#include "asymov/roadmap/steering_space.h"

#include <ompl/base/ScopedState.h>
#include <ompl/base/spaces/ReedsSheppStateSpace.h>
#include <ompl/base/spaces/SE2StateSpace.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace asymov::roadmap {
namespace {

namespace ob = ompl::base;

// Steps are kept strictly below the resolution (by a relative 1e-6): a step of exactly 2 cm plus
// rounding made the independent validator (which samples at <= 2 cm / 1 degree) split every step
// and check the midpoints, where a fork corner sweeping past a crate can graze it by millimetres
// (B2 seed 16: f1's forks 3 mm into c14). With steps below its limits it checks the very poses the
// planner checked.
constexpr double kStepShrink = 1.0 - 1e-6;

// A pair of SE2 states allocated from the space, freed on scope exit.
class StatePair {
 public:
  explicit StatePair(const ob::StateSpace& space) : space_(space) {
    a_ = space.allocState();
    b_ = space.allocState();
    c_ = space.allocState();
  }
  ~StatePair() {
    space_.freeState(a_);
    space_.freeState(b_);
    space_.freeState(c_);
  }
  StatePair(const StatePair&) = delete;
  StatePair& operator=(const StatePair&) = delete;
  ob::SE2StateSpace::StateType* a() { return a_->as<ob::SE2StateSpace::StateType>(); }
  ob::SE2StateSpace::StateType* b() { return b_->as<ob::SE2StateSpace::StateType>(); }
  ob::SE2StateSpace::StateType* c() { return c_->as<ob::SE2StateSpace::StateType>(); }

 private:
  const ob::StateSpace& space_;
  ob::State* a_;
  ob::State* b_;
  ob::State* c_;
};

void setPose(ob::SE2StateSpace::StateType* s, const geometry::Pose2& p) {
  s->setXY(p.x, p.y);
  s->setYaw(geometry::normalizeAngle(p.yaw));
}

geometry::Pose2 getPose(const ob::SE2StateSpace::StateType* s) {
  return {s->getX(), s->getY(), geometry::normalizeAngle(s->getYaw())};
}

// Per-thread scratch states (SE2 layout, shared by SE2StateSpace and ReedsSheppStateSpace, which
// does not override allocState): distance and interpolate stay thread safe without allocating.
StatePair& scratchStates() {
  static const ob::SE2StateSpace kLayout;
  thread_local StatePair states(kLayout);
  return states;
}

}  // namespace

SteeringSpace::SteeringSpace(geometry::Steering steering, double turning_radius, double resolution,
                             double max_yaw_step)
    : steering_(steering),
      turning_radius_(turning_radius),
      resolution_(resolution),
      max_yaw_step_(max_yaw_step) {
  if (!(resolution > 0.0)) throw std::invalid_argument("SteeringSpace: resolution must be > 0");
  if (!(max_yaw_step > 0.0)) throw std::invalid_argument("SteeringSpace: max_yaw_step must be > 0");
  if (steering == geometry::Steering::kReedsShepp) {
    if (!(turning_radius > 0.0)) throw std::invalid_argument("SteeringSpace: turning_radius must be > 0");
    space_ = std::make_shared<ob::ReedsSheppStateSpace>(turning_radius);
  } else {
    space_ = std::make_shared<ob::SE2StateSpace>();
  }
}

SteeringSpace::~SteeringSpace() = default;

double SteeringSpace::distance(const geometry::Pose2& a, const geometry::Pose2& b) const {
  if (steering_ == geometry::Steering::kHolonomic) {
    // OMPL's SE2StateSpace metric evaluated in place, in the same floating-point order as OMPL
    // (CompoundStateSpace: 1.0 * RealVector(2) distance + 0.5 * SO2 distance): the hot path of every
    // nearest-neighbour query, which would otherwise allocate and free compound states per call.
    const double dx = a.x - b.x, dy = a.y - b.y;
    double translation = 0.0;
    translation += dx * dx;
    translation += dy * dy;
    const double d = std::fabs(geometry::normalizeAngle(a.yaw) - geometry::normalizeAngle(b.yaw));
    const double rotation = d > M_PI ? 2.0 * M_PI - d : d;
    double dist = 0.0;
    dist += 1.0 * std::sqrt(translation);
    dist += 0.5 * rotation;
    return dist;
  }
  StatePair& states = scratchStates();
  setPose(states.a(), a);
  setPose(states.b(), b);
  return space_->distance(states.a(), states.b());
}

void SteeringSpace::interpolate(const geometry::Pose2& a, const geometry::Pose2& b,
                                std::vector<geometry::Pose2>& out) const {
  if (steering_ == geometry::Steering::kReedsShepp) {
    const auto& rs = static_cast<const ob::ReedsSheppStateSpace&>(*space_);
    StatePair& states = scratchStates();
    setPose(states.a(), a);
    setPose(states.b(), b);
    ob::ReedsSheppStateSpace::ReedsSheppPath path = rs.reedsShepp(states.a(), states.b());
    // Along a Reeds–Shepp arc the yaw changes by ds / turning_radius. Each segment (arc or
    // straight, forwards or backwards) is sampled on its own so that cusps are waypoints. Straight
    // segments keep their yaw: their step is the arcs' one but never below half the resolution, so
    // that a tiny turning radius cannot make an edge millions of poses (the wire fuzzer's grow with a
    // 3e-5 m radius spent 12 s on one sample's edges); for radii >= 0.57 m (2 cm, 1 degree) nothing changes.
    const double arc_step = std::min(resolution_, turning_radius_ * max_yaw_step_);
    const double straight_step = std::min(resolution_, std::max(arc_step, 0.5 * resolution_));
    const double total = path.length();
    out.push_back(a);
    if (total > 0.0) {
      bool first_time = false;  // `path` is already computed
      double done = 0.0;        // in units of the turning radius
      for (int k = 0; k < 5; ++k) {
        const double len = std::fabs(path.length_[k]);
        if (len <= 0.0) continue;
        const bool straight = path.type_[k] == ob::ReedsSheppStateSpace::RS_STRAIGHT;
        const double step = straight ? straight_step : arc_step;
        const int n = std::max(
            1, static_cast<int>(std::min(1e9, std::ceil(len * turning_radius_ / (step * kStepShrink)))));
        for (int i = 1; i <= n; ++i) {
          const double t = (done + len * i / n) / total;
          if (t >= 1.0 - 1e-12) break;
          rs.interpolate(states.a(), states.b(), t, first_time, path, states.c());
          out.push_back(getPose(states.c()));
        }
        done += len;
      }
    }
    out.push_back(b);
    return;
  }
  // Holonomic: straight line in x, y and the shorter way round in yaw (SE2StateSpace::interpolate).
  const double translation = std::hypot(b.x - a.x, b.y - a.y);
  const double yaw_change = std::fabs(geometry::normalizeAngle(b.yaw - a.yaw));
  const int n = std::max({1, static_cast<int>(std::ceil(translation / (resolution_ * kStepShrink))),
                          static_cast<int>(std::ceil(yaw_change / (max_yaw_step_ * kStepShrink)))});
  out.push_back(a);
  const double dyaw = geometry::normalizeAngle(b.yaw - a.yaw);
  for (int i = 1; i < n; ++i) {
    const double t = static_cast<double>(i) / n;
    out.push_back({a.x + t * (b.x - a.x), a.y + t * (b.y - a.y), geometry::normalizeAngle(a.yaw + t * dyaw)});
  }
  out.push_back(b);
}

}  // namespace asymov::roadmap
