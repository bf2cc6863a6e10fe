// asymov-roadmap implementation: argument parsing (CLI11), scene loading, roadmap growth, statistics.
#include "roadmap_cli.h"

#include <CLI/CLI.hpp>
#include <chrono>
#include <climits>
#include <fstream>
#include <iomanip>
#include <sstream>

#include "asymov/core/exit_codes.h"
#include "asymov/core/version.h"
#include "asymov/geometry/collision_world.h"
#include "asymov/geometry/scene_loader.h"
#include "asymov/roadmap/path_processing.h"
#include "asymov/roadmap/roadmap.h"
#include "asymov/roadmap/svg.h"

namespace asymov::roadmap_cli {
namespace {

using roadmap::Roadmap;

struct Options {
  std::string scene;
  std::string robot;
  std::string carry;
  bool reversed = false;
  int nodes = 500;
  double time = 10.0;
  std::uint64_t seed = 1;
  double radius = 3.0;
  double cycle_factor = 2.0;
  std::string svg;
  std::string save;
  std::string load;
  std::vector<double> from, to;  // query
  int shortcut_iterations = 100;
};

bool parsePose(const std::vector<double>& v, geometry::Pose2& out) {
  if (v.size() != 3) return false;
  out = {v[0], v[1], v[2]};
  return true;
}

int run(const Options& o, bool query, std::ostream& out, std::ostream& err) {
  Diagnostics diagnostics;
  auto scene = geometry::loadScene(o.scene, diagnostics);
  if (!scene.isOk()) {
    err << (diagnostics.empty() ? scene.status().toString() : diagnostics.toString()) << "\n";
    return kExitInputError;
  }
  const geometry::RobotModel* robot = scene->robot(o.robot);
  if (!robot) {
    err << o.scene << ": no robot named '" << o.robot << "'\n";
    return kExitInputError;
  }
  auto world_or = geometry::CollisionWorld::create(*scene);
  if (!world_or.isOk()) {
    err << o.scene << ": " << world_or.status().toString() << "\n";
    return kExitInputError;
  }
  auto world = *world_or;
  geometry::BodyId body = world->robotBody(o.robot);
  auto type = roadmap::RoadmapType::kTransit;
  if (!o.carry.empty()) {
    if (!scene->object(o.carry)) {
      err << o.scene << ": no object named '" << o.carry << "'\n";
      return kExitInputError;
    }
    body = world->composedBody(o.robot, o.carry, o.reversed);
    if (body == geometry::kNoBody) {
      err << o.scene << ": robot '" << o.robot << "' has no grasp for object '" << o.carry << "'"
          << (o.reversed ? " from the other end" : "") << "\n";
      return kExitInputError;
    }
    type = roadmap::RoadmapType::kTransfer;
  }
  roadmap::RoadmapSettings settings;
  settings.seed = o.seed;
  settings.steering = robot->steering;
  settings.turning_radius = robot->turning_radius > 0 ? robot->turning_radius : 1.0;
  settings.connection_radius = o.radius;
  settings.cycle_factor = o.cycle_factor;

  std::unique_ptr<Roadmap> rm;
  if (!o.load.empty()) {
    auto loaded = Roadmap::load(o.load, world, body, type, settings);
    if (loaded.isOk()) {
      rm = std::move(*loaded);
      out << "loaded " << o.load << ": " << rm->numNodes() << " nodes, " << rm->numEdges() << " edges\n";
    } else {
      err << "warning: ignoring roadmap file: " << loaded.status().toString() << "\n";
    }
  }
  if (!rm) rm = std::make_unique<Roadmap>(world, body, type, settings);

  const auto t0 = std::chrono::steady_clock::now();
  const std::size_t edges_before = rm->numEdges();
  const std::uint64_t samples_before = rm->samplesDrawn();
  const int added = rm->extend(o.nodes, Deadline::in(std::chrono::duration<double>(o.time)));
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const double edges_added = static_cast<double>(rm->numEdges() - edges_before);

  out << std::fixed << std::setprecision(1);
  out << "roadmap " << world->bodyName(body) << " " << roadmap::roadmapTypeName(type) << " ("
      << (settings.steering == geometry::Steering::kReedsShepp ? "reeds-shepp" : "holonomic") << ", seed "
      << o.seed << ")\n";
  out << "  nodes:            " << rm->numNodes() << " (+" << added << ")\n";
  out << "  edges:            " << rm->numEdges() << " (+" << static_cast<long>(edges_added) << ")\n";
  out << "  components:       " << rm->numComponents() << "\n";
  out << "  cycle rank:       "
      << static_cast<long>(rm->numEdges()) - static_cast<long>(rm->numNodes()) + rm->numComponents() << "\n";
  out << "  samples:          " << rm->samplesDrawn() - samples_before << "\n";
  out << std::setprecision(3) << "  growth time:      " << seconds << " s\n" << std::setprecision(1);
  out << "  nodes/s:          " << (seconds > 0 ? added / seconds : 0.0) << "\n";
  out << "  edges/s:          " << (seconds > 0 ? edges_added / seconds : 0.0) << "\n";
  out << "  memory/node:      "
      << (rm->numNodes() ? static_cast<double>(rm->memoryBytes()) / static_cast<double>(rm->numNodes()) : 0.0)
      << " bytes\n";

  roadmap::SvgOptions svg_options;
  int code = kExitSolved;
  if (query) {
    geometry::Pose2 from, to;
    if (!parsePose(o.from, from) || !parsePose(o.to, to)) {
      err << "--from and --to take three numbers: x y yaw\n";
      return kExitInputError;
    }
    const auto a = rm->addNode(from);
    const auto b = rm->addNode(to);
    if (!a || !b) {
      err << "the " << (!a ? "start" : "goal") << " configuration is in collision or outside the bounds\n";
      return kExitInputError;
    }
    const roadmap::NodeId targets[] = {*b};
    roadmap::QueryStats stats;
    const auto path =
        rm->shortestPathToAny(*a, targets, {}, Deadline::in(std::chrono::duration<double>(o.time)), &stats);
    if (!path) {
      out << "no path (" << (stats.deadline_hit ? "time limit" : "not connected") << ")\n";
      code = stats.deadline_hit ? kExitTimeLimit : kExitGeometricFailure;
    } else {
      const auto smooth = roadmap::shortcut(*rm, *path, {}, o.shortcut_iterations, o.seed);
      const auto timed = roadmap::timeParameterize(smooth, robot->max_speed, robot->max_yaw_rate, 0.0);
      out << std::setprecision(3) << "path: " << path->nodes.size() << " nodes, length " << path->length
          << " m; after shortcut " << smooth.length << " m, " << smooth.waypoints.size()
          << " waypoints, duration " << (timed.empty() ? 0.0 : timed.back().t) << " s\n";
      svg_options.paths.push_back(smooth);
    }
  }
  if (!o.svg.empty()) {
    std::ofstream f(o.svg);
    f << roadmap::renderSvg(*scene, *rm, svg_options);
    if (!f) {
      err << "cannot write " << o.svg << "\n";
      return kExitInputError;
    }
    out << "svg: " << o.svg << "\n";
  }
  if (!o.save.empty()) {
    const Status s = rm->save(o.save);
    if (!s.isOk()) {
      err << s.toString() << "\n";
      return kExitInputError;
    }
    out << "saved: " << o.save << "\n";
  }
  return code;
}

void addCommon(CLI::App* cmd, Options& o) {
  cmd->add_option("scene", o.scene, "scene YAML file")->required();
  cmd->add_option("--robot", o.robot, "robot name")->required();
  cmd->add_option("--carry", o.carry, "object carried (transfer roadmap of the composed body)");
  cmd->add_flag("--reversed", o.reversed, "carry the object from its other end (yaw + pi)");
  cmd->add_option("--nodes", o.nodes, "nodes to add (growth stops earlier when the space is covered)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--time", o.time, "time limit in seconds")->check(CLI::PositiveNumber);
  cmd->add_option("--seed", o.seed, "random seed");
  cmd->add_option("--radius", o.radius, "connection radius (m)")->check(CLI::PositiveNumber);
  cmd->add_option("--cycle-factor", o.cycle_factor,
                  "useful-cycle factor (>= 1; large = sparse visibility roadmap)")
      ->check(CLI::Range(1.0, 1e9));
  cmd->add_option("--svg", o.svg, "write a top-view SVG");
  cmd->add_option("--save", o.save, "save the roadmap");
  cmd->add_option("--load", o.load, "load (then extend) a saved roadmap; stale or corrupt files are ignored");
}

}  // namespace

int runRoadmapCli(int argc, const char* const* argv, std::ostream& out, std::ostream& err) {
  CLI::App app{"asymov-roadmap: build, inspect and query aSyMov roadmaps"};
  app.set_version_flag("--version", std::string("asymov-roadmap ") + kVersion);
  app.require_subcommand(1);
  Options o;
  CLI::App* build = app.add_subcommand("build", "grow a roadmap and print statistics");
  addCommon(build, o);
  CLI::App* query = app.add_subcommand("query", "grow a roadmap and plan a path between two configurations");
  addCommon(query, o);
  query->add_option("--from", o.from, "start x y yaw")->expected(3)->required();
  query->add_option("--to", o.to, "goal x y yaw")->expected(3)->required();
  query->add_option("--shortcut", o.shortcut_iterations, "shortcut iterations")
      ->check(CLI::NonNegativeNumber);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    std::ostringstream help_out, help_err;
    const int rc = app.exit(e, help_out, help_err);
    out << help_out.str();
    err << help_err.str();
    return rc == 0 ? kExitSolved : kExitInputError;
  }
  try {
    return run(o, query->parsed(), out, err);
  } catch (const std::exception& e) {
    err << "internal error: " << e.what() << "\n";
    return kExitInternalError;
  }
}

}  // namespace asymov::roadmap_cli
