// Goal reachability of objects in regions, by a conservative flood fill of the static world.
#include "asymov/hybrid/goal_reachability.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <deque>
#include <optional>
#include <string>
#include <vector>

#include "asymov/geometry/collision_world.h"

namespace asymov::hybrid {

namespace {

constexpr double kCell = 0.1;  // m, grid of object centres

// A vertical disc (thin cylinder) inside the object's footprint at its base whatever its yaw: the
// largest inscribed in a box shape around the origin, shrunk by half a cell diagonal (a centre
// anywhere in a cell with a free disc leaves the disc at the cell centre free). nullopt: none.
std::optional<geometry::Shape> probeOf(const geometry::ObjectModel& object) {
  std::optional<geometry::Shape> best;
  for (const auto& s : object.shapes) {
    if (s.kind != geometry::Shape::Kind::kBox || s.size_z <= 0) continue;
    const double r =
        std::min(s.size_x, s.size_y) / 2 - std::hypot(s.offset.x, s.offset.y) - kCell * M_SQRT1_2;
    if (r < 0.02 || (best && best->size_x >= r)) continue;
    geometry::Shape probe;
    probe.kind = geometry::Shape::Kind::kCylinder;
    probe.size_x = r;
    probe.size_z = std::min(0.02, s.size_z);
    probe.offset.z = s.offset.z - s.size_z / 2 + probe.size_z / 2;
    best = probe;
  }
  return best;
}

struct Grid {
  int nx = 0, ny = 0;
  double x0 = 0, y0 = 0;
  double x(int i) const { return x0 + (i + 0.5) * kCell; }
  double y(int j) const { return y0 + (j + 0.5) * kCell; }
};

// The static obstacles a probe centred on each cell collides with (computed when first asked);
// a cell whose probe leaves the bounds is blocked by "" (nothing removes it).
class CellObstacles {
 public:
  CellObstacles(const geometry::CollisionWorld& world, geometry::BodyId probe, double radius,
                const geometry::Bounds2& bounds, const Grid& grid)
      : world_(world),
        probe_(probe),
        radius_(radius),
        bounds_(bounds),
        grid_(grid),
        cells_(static_cast<std::size_t>(grid.nx * grid.ny)) {}
  const std::vector<std::string>& at(int i, int j) {
    auto& c = cells_[static_cast<std::size_t>(j * grid_.nx + i)];
    if (!c) {
      const double x = grid_.x(i), y = grid_.y(j);
      if (x - radius_ < bounds_.xmin || x + radius_ > bounds_.xmax || y - radius_ < bounds_.ymin ||
          y + radius_ > bounds_.ymax) {
        c = std::vector<std::string>{""};
      } else {
        c = world_.staticCollisions(probe_, geometry::Pose2{x, y, 0.0});
      }
    }
    return *c;
  }

 private:
  const geometry::CollisionWorld& world_;
  geometry::BodyId probe_;
  double radius_;
  geometry::Bounds2 bounds_;
  Grid grid_;
  std::vector<std::optional<std::vector<std::string>>> cells_;
};

// Does the object's component (8-connected cells whose probe is clear of every static obstacle but
// `removed`, from the cell of `start`) reach a cell centre within a cell of `region`?
std::optional<bool> reaches(CellObstacles& cells, const Grid& grid, const geometry::Pose2& start,
                            const geometry::Region& region, const std::string* removed,
                            const Deadline& deadline) {
  auto free = [&](int i, int j) {
    const auto& hit = cells.at(i, j);
    return hit.empty() ||
           (removed != nullptr &&
            std::all_of(hit.begin(), hit.end(), [&](const std::string& o) { return o == *removed; }));
  };
  std::vector<char> seen(static_cast<std::size_t>(grid.nx * grid.ny), 0);
  const int si = std::clamp(static_cast<int>((start.x - grid.x0) / kCell), 0, grid.nx - 1);
  const int sj = std::clamp(static_cast<int>((start.y - grid.y0) / kCell), 0, grid.ny - 1);
  std::deque<std::pair<int, int>> queue{{si, sj}};
  seen[static_cast<std::size_t>(sj * grid.nx + si)] = 1;
  while (!queue.empty()) {
    if (deadline.expired()) return std::nullopt;
    const auto [i, j] = queue.front();
    queue.pop_front();
    if (grid.x(i) >= region.xmin - kCell && grid.x(i) <= region.xmax + kCell &&
        grid.y(j) >= region.ymin - kCell && grid.y(j) <= region.ymax + kCell)
      return true;
    for (int di = -1; di <= 1; ++di) {
      for (int dj = -1; dj <= 1; ++dj) {
        const int a = i + di, b = j + dj;
        if (a < 0 || b < 0 || a >= grid.nx || b >= grid.ny) continue;
        char& s = seen[static_cast<std::size_t>(b * grid.nx + a)];
        if (s != 0) continue;
        s = 1;
        if (free(a, b)) queue.emplace_back(a, b);
      }
    }
  }
  return false;
}

}  // namespace

Status checkGoalRegionsReachable(const geometry::Scene& scene, const symbolic::GroundTask& task,
                                 const DomainBinding& binding, const Deadline& deadline) {
  Grid grid;
  grid.x0 = scene.bounds.xmin;
  grid.y0 = scene.bounds.ymin;
  grid.nx = std::max(1, static_cast<int>(std::ceil((scene.bounds.xmax - scene.bounds.xmin) / kCell)));
  grid.ny = std::max(1, static_cast<int>(std::ceil((scene.bounds.ymax - scene.bounds.ymin) / kCell)));
  for (auto f : task.goalFacts()) {
    const auto& fact = task.facts()[static_cast<std::size_t>(f)];
    if (fact.predicate != binding.onPredicate() || fact.args.size() != 2) continue;
    const SymbolicBody* body = binding.body(fact.args[0]);
    const PositionMeaning* where = binding.position(fact.args[1]);
    if (body == nullptr || where == nullptr || body->kind != SymbolicBody::Kind::kObject ||
        where->region.empty())
      continue;
    const geometry::ObjectModel* object = scene.object(body->object.empty() ? body->name : body->object);
    const geometry::Region* region = scene.region(where->region);
    if (object == nullptr || region == nullptr) continue;
    auto probe = probeOf(*object);
    if (!probe) continue;
    // The static world only: conditional obstacles may open, robots and other objects may move.
    geometry::Scene probe_scene;
    probe_scene.bounds = scene.bounds;
    for (const auto& o : scene.obstacles) {
      if (o.absent_when.empty()) probe_scene.obstacles.push_back(o);
    }
    probe_scene.objects.push_back({"probe", {*probe}, object->initial, {}});
    auto world = geometry::CollisionWorld::create(probe_scene);
    if (!world.isOk()) continue;
    CellObstacles cells(**world, (*world)->objectBody("probe"), probe->size_x, scene.bounds, grid);
    auto reached = reaches(cells, grid, object->initial, *region, nullptr, deadline);
    if (!reached || *reached) continue;
    // Which obstacles, taken away alone, would open the way.
    std::vector<std::string> separating;
    for (const auto& o : probe_scene.obstacles) {
      auto opened = reaches(cells, grid, object->initial, *region, &o.name, deadline);
      if (!opened) break;
      if (*opened) separating.push_back(o.name);
    }
    char from[64];
    std::snprintf(from, sizeof from, "(%.2f, %.2f)", object->initial.x, object->initial.y);
    std::string why = "no plan exists: " + object->name + " cannot be brought from " + from +
                      " into region " + region->name + " (goal " + fact.toString() +
                      "): the static obstacles separate them";
    if (separating.empty()) {
      why += " (no single obstacle's removal would join them)";
    } else {
      why += "; the way is cut by ";
      for (std::size_t k = 0; k < separating.size(); ++k) why += (k == 0 ? "" : ", ") + separating[k];
    }
    return failedPrecondition(why);
  }
  return Status::ok();
}

}  // namespace asymov::hybrid
