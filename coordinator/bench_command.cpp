// `asymov bench` / `bench-gen` / `bench-octomap` (see bench_command.h).
#include "bench_command.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <thread>

#include "asymov/core/diagnostics.h"
#include "asymov/core/exit_codes.h"
#include "asymov/geometry/scene_loader.h"
#include "asymov/plan/plan_builder.h"
#include "asymov/plan/plan_json.h"
#include "asymov/plan/plan_validator.h"

namespace asymov::coordinator {
namespace fs = std::filesystem;
namespace {

// The B6 series of docs/benchmarks.md: (K robots, M boxes, rooms).
constexpr int kB6Series[][3] = {{1, 2, 2}, {2, 4, 2}, {2, 8, 4}, {4, 12, 4}, {4, 16, 6}, {8, 32, 9}};

struct ProblemFiles {
  std::string scene, domain, problem;
  std::string exact_scene;  // B7: the primitives the plan must also be valid against
};

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

std::string findProblemsDir(const std::string& exe) {
  std::vector<fs::path> starts = {fs::current_path(), fs::path(exe).parent_path()};
  for (auto dir : starts) {
    for (int up = 0; up < 6 && !dir.empty(); ++up, dir = dir.parent_path()) {
      if (fs::exists(dir / "problems" / "b1" / "scene.yaml")) return (dir / "problems").string();
      if (dir == dir.parent_path()) break;
    }
  }
  return "problems";
}

bool parseB6(const std::string& name, WarehouseSpec& spec) {
  int k = 0, m = 0, r = 0;
  char tail = 0;
  if (std::sscanf(name.c_str(), "b6-%d-%d-%d%c", &k, &m, &r, &tail) != 3) return false;
  spec.robots = k;
  spec.boxes = m;
  spec.rooms = r;
  return true;
}

// Resolves a problem name for one seed (B6 instances are generated per seed into the work dir).
StatusOr<ProblemFiles> resolveProblem(const std::string& name, std::uint64_t seed, const BenchOptions& o) {
  const fs::path dir(o.problems_dir);
  auto triple = [](const fs::path& d, const std::string& scene) {
    return ProblemFiles{
        (d / scene).string(), (d / "domain.pddl").string(), (d / "problem.pddl").string(), {}};
  };
  WarehouseSpec spec;
  if (parseB6(name, spec)) {
    spec.seed = seed;
    const fs::path out = fs::path(o.work_dir) / (name + "-s" + std::to_string(seed));
    if (auto st = writeWarehouse(spec, out.string()); !st.isOk()) return st;
    return triple(out, "scene.yaml");
  }
  ProblemFiles files;
  if (name == "b1-carlike") {
    files = triple(dir / "b1", "scene-carlike.yaml");
  } else if (name.find('/') != std::string::npos) {
    files = triple(fs::path(name), "scene.yaml");
  } else {
    files = triple(dir / name, "scene.yaml");
  }
  if (name == "b7") files.exact_scene = (dir / "b1" / "scene.yaml").string();
  for (const auto* f : {&files.scene, &files.domain, &files.problem}) {
    if (!fs::exists(*f)) return notFound("bench: problem '" + name + "': " + *f + " does not exist");
  }
  return files;
}

// Runs ARGS as a child in its own process group; stdout/stderr to files; killed after `kill_after`.
BenchRun runChild(const std::vector<std::string>& args, const std::string& out_file,
                  const std::string& err_file, double kill_after) {
  BenchRun run;
  const auto start = std::chrono::steady_clock::now();
  const pid_t pid = fork();
  if (pid < 0) {
    run.note = "fork failed";
    return run;
  }
  if (pid == 0) {
    setpgid(0, 0);
    const int out = open(out_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int err = open(err_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (out >= 0) dup2(out, 1);
    if (err >= 0) dup2(err, 2);
    std::vector<char*> argv;
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    execv(argv[0], argv.data());
    _exit(127);
  }
  setpgid(pid, pid);
  int status = 0;
  rusage usage{};
  for (;;) {
    const pid_t r = wait4(pid, &status, WNOHANG, &usage);
    if (r == pid) break;
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (elapsed > kill_after && !run.killed) {
      run.killed = true;
      kill(-pid, SIGKILL);
      kill(pid, SIGKILL);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(run.killed ? 1 : 10));
  }
  run.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  run.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  run.peak_rss_kb = usage.ru_maxrss;
  return run;
}

// The last JSON object line the child printed (its --json-stats).
nlohmann::json lastJsonLine(const std::string& file) {
  std::ifstream in(file);
  std::string line;
  nlohmann::json found = nlohmann::json::object();
  while (std::getline(in, line)) {
    if (line.empty() || line.front() != '{') continue;
    auto j = nlohmann::json::parse(line, nullptr, false);
    if (!j.is_discarded() && j.is_object()) found = j;
  }
  return found;
}

double number(const nlohmann::json& j, const char* key) {
  auto it = j.find(key);
  return it != j.end() && it->is_number() ? it->get<double>() : 0.0;
}

// B7: the plan must also be valid against the exact primitives of `exact_scene`.
std::string checkAgainstPrimitives(const std::string& plan_file, const std::string& exact_scene,
                                   bool& valid) {
  valid = false;
  Diagnostics diagnostics;
  auto plan = plan::readPlanJson(plan_file, diagnostics);
  if (!plan.isOk()) return "exact check: cannot read the plan: " + diagnostics.toString();
  auto scene = geometry::loadScene(exact_scene, diagnostics);
  if (!scene.isOk()) return "exact check: " + diagnostics.toString();
  plan->obstacles = plan::planSkeleton(*scene).obstacles;
  plan->scene_file = scene->file;  // the plan of that scene now (the validator matches the two)
  const auto report = plan::validatePlan(*plan);
  valid = report.valid;
  return valid ? "valid against the exact primitives"
               : "INVALID against the exact primitives: " + report.toString();
}

// Runs `asymov plan` on FILES (outputs STEM.json/.out/.err) and reads its figures.
BenchRun runFiles(const ProblemFiles& files, const std::string& name, const std::string& stem,
                  std::uint64_t seed, const BenchOptions& o, const std::string& variant) {
  std::vector<std::string> args = {o.asymov_exe,
                                   "plan",
                                   files.scene,
                                   files.domain,
                                   files.problem,
                                   "-o",
                                   stem + ".json",
                                   "--seed",
                                   std::to_string(seed),
                                   "--time-limit",
                                   std::to_string(o.time_limit),
                                   "--quiet",
                                   "--json-stats"};
  args.insert(args.end(), o.plan_args.begin(), o.plan_args.end());
  if (!variant.empty()) args.push_back(variant);
  std::error_code ec;
  fs::remove(stem + ".json", ec);
  BenchRun run = runChild(args, stem + ".out", stem + ".err", o.time_limit + o.kill_grace);
  run.problem = variant.empty() ? name : name + " " + variant;
  run.seed = seed;
  const auto stats = lastJsonLine(stem + ".out");
  run.planning_seconds =
      stats.contains("planning_seconds") ? number(stats, "planning_seconds") : run.wall_seconds;
  run.actions = number(stats, "actions");
  run.roadmap_nodes = number(stats, "roadmap_nodes");
  run.back_propagations = number(stats, "back_propagations");
  run.learning_actions = number(stats, "learning_actions");
  run.duration = number(stats, "sequential_duration");
  const auto improvement = stats.contains("improvement") ? stats["improvement"] : nlohmann::json::object();
  run.actions_before_improvement =
      improvement.contains("actions_before") ? number(improvement, "actions_before") : run.actions;
  run.duration_before_improvement = improvement.contains("sequential_duration_before")
                                        ? number(improvement, "sequential_duration_before")
                                        : run.duration;
  if (run.exit_code == kExitSolved && fs::exists(stem + ".json")) {
    std::ifstream in(stem + ".json");
    auto plan = nlohmann::json::parse(in, nullptr, false);
    if (!plan.is_discarded()) {
      run.solved = true;
      run.path_length = planPathLength(plan);
      const auto& s = plan.contains("statistics") ? plan["statistics"] : nlohmann::json::object();
      run.makespan = number(s, "makespan");
      if (run.makespan == 0 && plan.contains("actions")) {
        for (const auto& a : plan["actions"]) run.makespan = std::max(run.makespan, a.value("end", 0.0));
      }
    }
    if (run.solved && !files.exact_scene.empty()) {
      bool valid = false;
      run.note = checkAgainstPrimitives(stem + ".json", files.exact_scene, valid);
      run.solved = valid;
    }
  }
  return run;
}

BenchRun runOne(const std::string& name, std::uint64_t seed, const BenchOptions& o,
                const std::string& variant) {
  BenchRun run;
  auto files = resolveProblem(name, seed, o);
  if (!files.isOk()) {
    run.problem = name;
    run.seed = seed;
    run.note = files.status().toString();
    return run;
  }
  std::string tag = variant;
  std::replace(tag.begin(), tag.end(), ' ', '_');
  const std::string stem = (fs::path(o.work_dir) / (name + tag + "-seed" + std::to_string(seed))).string();
  return runFiles(*files, name, stem, seed, o, variant);
}

// The last non-empty line of FILE (why a child stopped), or "".
std::string lastLine(const std::string& file) {
  std::ifstream in(file);
  std::string line, last;
  while (std::getline(in, line)) {
    if (!line.empty()) last = line;
  }
  return last;
}

// The random suite of generated families (BenchOptions::suite == "random").
int runSuite(const BenchOptions& o) {
  if (o.suite != "random") {
    std::cerr << "error: bench: --suite must be 'random' (got '" << o.suite << "')\n";
    return kExitInputError;
  }
  if (o.instances < 1) {
    std::cerr << "error: bench: --instances must be >= 1\n";
    return kExitInputError;
  }
  const fs::path base =
      o.instances_dir.empty() ? fs::path(o.work_dir) / "instances" : fs::path(o.instances_dir);
  if (!o.quiet)
    std::cout << "bench: random suite, " << o.instances << " instances (suite seed " << o.suite_seed
              << "), time limit " << o.time_limit << " s; instances in " << base.string()
              << ", plans and logs in " << o.work_dir << "\n";
  std::vector<std::pair<std::string, BenchRun>> runs;
  std::vector<std::string> failures;
  for (int i = 0; i < o.instances; ++i) {
    const FamilySpec spec = randomSuiteSpec(o.suite_seed, i);
    char tag[16];
    std::snprintf(tag, sizeof tag, "%03d", i);
    const std::string id = std::string(tag) + "-" + spec.family;
    const fs::path dir = base / id;
    BenchRun r;
    std::string what;
    auto instance = generateFamily(spec);
    if (!instance.isOk()) {
      r.note = "not generated: " + instance.status().message();
    } else {
      what = instanceCommand(*instance);
      if (auto st = writeInstance(*instance, dir.string()); !st.isOk()) {
        std::cerr << "error: " << st.message() << "\n";
        return kExitInputError;
      }
      const ProblemFiles files{
          (dir / "scene.yaml").string(), (dir / "domain.pddl").string(), (dir / "problem.pddl").string(), {}};
      const std::string stem =
          (fs::path(o.work_dir) / (id + "-seed" + std::to_string(o.first_seed))).string();
      r = runFiles(files, id, stem, o.first_seed, o, "");
      if (r.solved) {  // the independent validator against the written scene and problem
        Diagnostics diagnostics;
        auto plan = plan::readPlanJson(stem + ".json", diagnostics);
        if (!plan.isOk()) {
          r.solved = false;
          r.note = "validator: cannot read the plan: " + diagnostics.toString();
        } else {
          plan::ValidationOptions v;
          v.scene_file = files.scene;
          v.domain_file = files.domain;
          v.problem_file = files.problem;
          const auto report = plan::validatePlan(*plan, v);
          r.solved = report.valid;
          r.note = report.valid ? "validator: valid" : "validator: INVALID: " + report.toString();
        }
      } else {
        r.note = r.killed ? "killed at the time limit" : lastLine(stem + ".err");
      }
    }
    if (!r.solved) failures.push_back(id + ": " + r.note + (what.empty() ? "" : "\n      " + what));
    if (!o.quiet) {
      std::cout << "  " << id << ": " << (r.solved ? "solved" : "not solved") << " (exit " << r.exit_code
                << (r.killed ? ", killed" : "") << ") " << r.planning_seconds << " s, " << r.actions
                << " actions"
                << (r.actions_before_improvement > r.actions
                        ? " (" + std::to_string(static_cast<int>(r.actions_before_improvement)) +
                              " before improvement)"
                        : std::string())
                << "; " << r.note << (what.empty() ? "" : "\n      " + what) << std::endl;
    }
    runs.emplace_back(spec.family, r);
  }
  std::cout << formatSuiteTable(summarizeSuite(runs));
  if (!failures.empty()) {
    std::cout << "not solved (instance folders under " << base.string() << "):\n";
    for (const auto& f : failures) std::cout << "  " << f << "\n";
  }
  return kExitSolved;
}

}  // namespace

std::vector<SuiteRow> summarizeSuite(const std::vector<std::pair<std::string, BenchRun>>& runs) {
  std::vector<SuiteRow> rows;
  for (const auto& family : kFamilies) {
    SuiteRow row;
    row.family = family;
    std::vector<double> time, actions, before;
    for (const auto& [f, r] : runs) {
      if (f != family) continue;
      ++row.instances;
      if (!r.solved) continue;
      ++row.solved;
      time.push_back(r.planning_seconds);
      actions.push_back(r.actions);
      before.push_back(r.actions_before_improvement);
      if (r.actions_before_improvement > r.actions) ++row.improved;
    }
    if (row.instances == 0) continue;
    row.median_time = median(time);
    row.max_time = time.empty() ? 0 : *std::max_element(time.begin(), time.end());
    row.median_actions = median(actions);
    row.median_actions_before = median(before);
    rows.push_back(row);
  }
  return rows;
}

std::string formatSuiteTable(const std::vector<SuiteRow>& rows) {
  std::ostringstream out;
  char line[256];
  std::snprintf(line, sizeof line, "%-12s %9s %7s %9s %9s %11s %10s %8s\n", "family", "instances", "solved",
                "med_t[s]", "max_t[s]", "med_actions", "med_before", "improved");
  out << line;
  for (const auto& r : rows) {
    std::snprintf(line, sizeof line, "%-12s %9d %7d %9.2f %9.2f %11.1f %10.1f %8d\n", r.family.c_str(),
                  r.instances, r.solved, r.median_time, r.max_time, r.median_actions, r.median_actions_before,
                  r.improved);
    out << line;
  }
  out << "(times: planning_seconds of `asymov plan` over the solved instances; every plan re-checked by the "
         "validator; med_before: actions of the first plans, before the improvement phase; improved: "
         "plans it shortened)\n";
  return out.str();
}

double planPathLength(const nlohmann::json& plan) {
  double total = 0;
  if (!plan.contains("actions") || !plan["actions"].is_array()) return 0;
  for (const auto& action : plan["actions"]) {
    if (!action.contains("motions")) continue;
    for (const auto& motion : action["motions"]) {
      if (!motion.contains("waypoints")) continue;
      const auto& w = motion["waypoints"];
      for (std::size_t i = 1; i < w.size(); ++i) {
        total += std::hypot(w[i][1].get<double>() - w[i - 1][1].get<double>(),
                            w[i][2].get<double>() - w[i - 1][2].get<double>());
      }
    }
  }
  return total;
}

BenchRow summarize(const std::string& problem, const std::vector<BenchRun>& runs) {
  BenchRow row;
  row.problem = problem;
  std::vector<double> time, actions, length, makespan, nodes, backprops, learning;
  for (const auto& r : runs) {
    if (r.problem != problem) continue;
    ++row.total;
    row.peak_rss_kb = std::max(row.peak_rss_kb, r.peak_rss_kb);
    if (!r.solved) continue;
    ++row.solved;
    time.push_back(r.planning_seconds);
    actions.push_back(r.actions);
    length.push_back(r.path_length);
    makespan.push_back(r.makespan);
    nodes.push_back(r.roadmap_nodes);
    backprops.push_back(r.back_propagations);
    learning.push_back(r.learning_actions);
  }
  row.median_time = median(time);
  row.max_time = time.empty() ? 0 : *std::max_element(time.begin(), time.end());
  row.actions = median(actions);
  row.path_length = median(length);
  row.makespan = median(makespan);
  row.roadmap_nodes = median(nodes);
  row.back_propagations = median(backprops);
  row.learning_actions = median(learning);
  return row;
}

std::string formatTable(const std::vector<BenchRow>& rows) {
  std::ostringstream out;
  char line[512];
  std::snprintf(line, sizeof line, "%-28s %7s %9s %9s %7s %9s %9s %8s %8s %6s %8s\n", "problem", "solved",
                "med_t[s]", "max_t[s]", "actions", "path[m]", "mkspan[s]", "nodes", "backprop", "learn",
                "mem[MB]");
  out << line;
  for (const auto& r : rows) {
    const std::string solved = std::to_string(r.solved) + "/" + std::to_string(r.total);
    std::snprintf(line, sizeof line, "%-28s %7s %9.2f %9.2f %7.1f %9.1f %9.1f %8.0f %8.1f %6.1f %8.1f\n",
                  r.problem.c_str(), solved.c_str(), r.median_time, r.max_time, r.actions, r.path_length,
                  r.makespan, r.roadmap_nodes, r.back_propagations, r.learning_actions,
                  static_cast<double>(r.peak_rss_kb) / 1024.0);
    out << line;
  }
  out << "(figures: medians over solved runs; time = planning_seconds of `asymov plan`; mem = peak RSS of "
         "the child)\n";
  return out.str();
}

std::string formatGrowth(const std::vector<BenchRow>& rows) {
  // B6 rows grouped by (robots, rooms); a group with two box counts or more gets the exponent of
  // M in median time: the least-squares slope of log(median time) against log(M).
  std::map<std::pair<int, int>, std::vector<std::pair<int, const BenchRow*>>> groups;
  for (const auto& r : rows) {
    WarehouseSpec s;
    if (parseB6(r.problem, s)) groups[{s.robots, s.rooms}].emplace_back(s.boxes, &r);
  }
  std::ostringstream out;
  for (auto& [key, points] : groups) {
    std::sort(points.begin(), points.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    if (points.size() < 2 || points.front().first == points.back().first) continue;
    double sx = 0, sy = 0, sxx = 0, sxy = 0;
    int unsolved = 0;
    bool usable = true;
    for (const auto& [m, row] : points) {
      unsolved += row->total - row->solved;
      if (row->solved == 0 || !(row->median_time > 0)) usable = false;
      const double x = std::log(static_cast<double>(m)), y = std::log(std::max(row->median_time, 1e-9));
      sx += x, sy += y, sxx += x * x, sxy += x * y;
    }
    const double n = static_cast<double>(points.size());
    char line[256];
    if (!usable) {
      std::snprintf(line, sizeof line, "B6 growth in boxes (%d robots, %d rooms): a size was never solved\n",
                    key.first, key.second);
    } else {
      const double slope = (n * sxy - sx * sy) / (n * sxx - sx * sx);
      std::snprintf(line, sizeof line,
                    "B6 growth in boxes (%d robots, %d rooms): median time ~ M^%.2f over M = %d..%d (%d runs "
                    "unsolved)\n",
                    key.first, key.second, slope, points.front().first, points.back().first, unsolved);
    }
    out << line;
  }
  return out.str();
}

std::string renderScalingSvg(const std::vector<BenchRow>& rows, double time_limit) {
  struct Point {
    WarehouseSpec spec;
    const BenchRow* row;
  };
  std::vector<Point> points;
  for (const auto& r : rows) {
    WarehouseSpec s;
    if (parseB6(r.problem, s)) points.push_back({s, &r});
  }
  std::sort(points.begin(), points.end(),
            [](const Point& a, const Point& b) { return a.spec.boxes < b.spec.boxes; });
  const double w = 640, h = 400, left = 70, right = 20, top = 40, bottom = 60;
  double max_m = 1, max_t = 1;
  for (const auto& p : points) {
    max_m = std::max(max_m, static_cast<double>(p.spec.boxes));
    max_t = std::max(max_t, std::max(p.row->max_time, p.row->solved < p.row->total ? time_limit : 0.0));
  }
  auto sx = [&](double m) { return left + (w - left - right) * m / (1.1 * max_m); };
  auto sy = [&](double t) { return h - bottom - (h - top - bottom) * t / max_t; };
  std::ostringstream svg;
  char buf[512];
  svg << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << w << "\" height=\"" << h
      << "\" font-family=\"sans-serif\" font-size=\"12\">\n";
  svg << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  svg << "<text x=\"" << w / 2
      << "\" y=\"20\" text-anchor=\"middle\" font-size=\"14\">B6 warehouse: planning time against "
         "size</text>\n";
  std::snprintf(buf, sizeof buf,
                "<line x1=\"%g\" y1=\"%g\" x2=\"%g\" y2=\"%g\" stroke=\"black\"/>\n<line x1=\"%g\" y1=\"%g\" "
                "x2=\"%g\" y2=\"%g\" stroke=\"black\"/>\n",
                left, h - bottom, w - right, h - bottom, left, h - bottom, left, top);
  svg << buf;
  for (int i = 0; i <= 4; ++i) {
    const double t = max_t * i / 4;
    std::snprintf(buf, sizeof buf, "<text x=\"%g\" y=\"%g\" text-anchor=\"end\">%.1f</text>\n", left - 6,
                  sy(t) + 4, t);
    svg << buf;
  }
  svg << "<text x=\"" << w / 2 << "\" y=\"" << h - 12
      << "\" text-anchor=\"middle\">boxes M (labels: K robots, M boxes, rooms; solved/total)</text>\n";
  svg << "<text x=\"16\" y=\"" << h / 2 << "\" transform=\"rotate(-90 16 " << h / 2
      << ")\" text-anchor=\"middle\">planning time [s]</text>\n";
  std::string poly;
  for (const auto& p : points) {
    const double x = sx(p.spec.boxes), y = sy(p.row->median_time);
    if (p.row->solved > 0) poly += std::to_string(x) + "," + std::to_string(y) + " ";
    std::snprintf(buf, sizeof buf,
                  "<line x1=\"%g\" y1=\"%g\" x2=\"%g\" y2=\"%g\" stroke=\"#888\"/>\n<circle cx=\"%g\" "
                  "cy=\"%g\" r=\"4\" fill=\"%s\"/>\n"
                  "<text x=\"%g\" y=\"%g\" text-anchor=\"middle\" font-size=\"10\">(%d,%d,%d) %d/%d</text>\n",
                  x, sy(p.row->max_time), x, y, x, y, p.row->solved == p.row->total ? "#1f77b4" : "#d62728",
                  x, h - bottom + 16, p.spec.robots, p.spec.boxes, p.spec.rooms, p.row->solved, p.row->total);
    svg << buf;
  }
  if (!poly.empty()) svg << "<polyline points=\"" << poly << "\" fill=\"none\" stroke=\"#1f77b4\"/>\n";
  svg << "</svg>\n";
  return svg.str();
}

int runBench(const BenchOptions& options) {
  BenchOptions o = options;
  if (o.asymov_exe.empty()) o.asymov_exe = fs::read_symlink("/proc/self/exe").string();
  if (o.problems_dir.empty()) o.problems_dir = findProblemsDir(o.asymov_exe);
  if (o.work_dir.empty()) {
    std::string tmpl = (fs::temp_directory_path() / "asymov-bench-XXXXXX").string();
    if (mkdtemp(tmpl.data()) == nullptr) {
      std::cerr << "error: bench: cannot create a work folder under " << fs::temp_directory_path() << "\n";
      return kExitInputError;
    }
    o.work_dir = tmpl;
  }
  std::error_code ec;
  fs::create_directories(o.work_dir, ec);
  if (!(o.time_limit > 0)) {
    std::cerr << "error: bench: --time-limit must be > 0\n";
    return kExitInputError;
  }
  if (!o.suite.empty()) return runSuite(o);
  if (o.seeds < 1 || !(o.time_limit > 0)) {
    std::cerr << "error: bench: --seeds must be >= 1 and --time-limit > 0\n";
    return kExitInputError;
  }
  std::vector<std::string> names;
  std::stringstream list(o.problems);
  for (std::string item; std::getline(list, item, ',');) {
    if (item.empty()) continue;
    if (item == "b6-series") {
      for (const auto& s : kB6Series)
        names.push_back("b6-" + std::to_string(s[0]) + "-" + std::to_string(s[1]) + "-" +
                        std::to_string(s[2]));
    } else {
      names.push_back(item);
    }
  }
  for (const auto& n : names) {  // bad names are input errors before anything runs
    WarehouseSpec spec;
    if (parseB6(n, spec)) continue;
    if (auto f = resolveProblem(n, o.first_seed, o); !f.isOk()) {
      std::cerr << "error: " << f.status().message() << "\n";
      return kExitInputError;
    }
  }
  std::ofstream csv;
  if (!o.csv.empty()) {
    csv.open(o.csv);
    if (!csv) {
      std::cerr << "error: bench: cannot write " << o.csv << "\n";
      return kExitInputError;
    }
    csv << "problem,seed,exit_code,killed,solved,planning_seconds,wall_seconds,actions,path_length,makespan,"
           "roadmap_nodes,"
           "back_propagations,learning_actions,peak_rss_kb,actions_before_improvement,sequential_duration,"
           "sequential_duration_before_improvement\n";
  }
  if (!o.quiet)
    std::cout << "bench: " << names.size() << " problems x " << o.seeds << " seeds, time limit "
              << o.time_limit << " s; plans and logs in " << o.work_dir << "\n";
  std::vector<BenchRun> runs;
  std::vector<BenchRow> rows;
  std::vector<std::string> variants{""};
  if (o.ablations) variants.insert(variants.end(), kAblations.begin(), kAblations.end());
  for (const auto& problem : names) {
    for (const auto& variant : variants) {
      const std::string n = variant.empty() ? problem : problem + " " + variant;
      for (int i = 0; i < o.seeds; ++i) {
        const std::uint64_t seed = o.first_seed + static_cast<std::uint64_t>(i);
        BenchRun r = runOne(problem, seed, o, variant);
        if (!o.quiet) {
          std::cout << "  " << n << " seed " << seed << ": " << (r.solved ? "solved" : "not solved")
                    << " (exit " << r.exit_code << (r.killed ? ", killed" : "") << ") " << r.planning_seconds
                    << " s" << (r.note.empty() ? "" : "; " + r.note) << std::endl;
        }
        if (csv) {
          csv << r.problem << "," << r.seed << "," << r.exit_code << "," << r.killed << "," << r.solved << ","
              << r.planning_seconds << "," << r.wall_seconds << "," << r.actions << "," << r.path_length
              << "," << r.makespan << "," << r.roadmap_nodes << "," << r.back_propagations << ","
              << r.learning_actions << "," << r.peak_rss_kb << "," << r.actions_before_improvement << ","
              << r.duration << "," << r.duration_before_improvement << "\n";
        }
        runs.push_back(r);
      }
      rows.push_back(summarize(n, runs));
    }
  }
  std::cout << formatTable(rows) << formatGrowth(rows);
  if (!o.svg.empty()) {
    std::ofstream svg(o.svg);
    svg << renderScalingSvg(rows, o.time_limit);
    if (!svg) {
      std::cerr << "error: bench: cannot write " << o.svg << "\n";
      return kExitInputError;
    }
    std::cout << "B6 curve written to " << o.svg << "\n";
  }
  return kExitSolved;
}

std::optional<int> BenchCommands::dispatch() const {
  if (bench_ != nullptr && bench_->parsed()) return runBench(bench_options_);
  if (gen_ != nullptr && gen_->parsed() && !family_spec_.family.empty()) {
    FamilySpec spec = family_spec_;
    spec.seed = gen_spec_.seed;
    if (gen_rooms_->count() > 0) spec.rooms = gen_spec_.rooms;
    if (gen_robots_->count() > 0) spec.robots = gen_spec_.robots;
    if (gen_boxes_->count() > 0) spec.boxes = gen_spec_.boxes;
    for (const auto& [given, value] :
         {std::pair{gen_rooms_->count() > 0, spec.rooms}, std::pair{gen_robots_->count() > 0, spec.robots},
          std::pair{gen_boxes_->count() > 0, spec.boxes}}) {
      if (given && value < 1) {  // 0 means "drawn from the seed" inside FamilySpec only
        std::cerr << "error: bench-gen: --rooms, --robots and --boxes must be >= 1 when given\n";
        return kExitInputError;
      }
    }
    auto instance = generateFamily(spec);
    if (!instance.isOk()) {
      std::cerr << "error: " << instance.status().message() << "\n";
      return kExitInputError;
    }
    if (auto st = writeInstance(*instance, gen_dir_); !st.isOk()) {
      std::cerr << "error: " << st.message() << "\n";
      return kExitInputError;
    }
    std::cout << instanceCommand(*instance) << "\nwrote " << gen_dir_
              << "/{scene.yaml,domain.pddl,problem.pddl}\n";
    return kExitSolved;
  }
  if (gen_ != nullptr && gen_->parsed()) {
    if (family_spec_.columns != 0 || family_spec_.rows != 0 || family_spec_.payloads != 0) {
      std::cerr << "error: bench-gen: --columns, --rows and --payloads need --family\n";
      return kExitInputError;
    }
    if (auto st = writeWarehouse(gen_spec_, gen_dir_); !st.isOk()) {
      std::cerr << "error: " << st.message() << "\n";
      return kExitInputError;
    }
    std::cout << "wrote " << gen_dir_ << "/{scene.yaml,domain.pddl,problem.pddl}\n";
    return kExitSolved;
  }
  if (octomap_ != nullptr && octomap_->parsed()) {
    std::size_t voxels = 0;
    if (auto st = writeSceneOctomap(octomap_scene_, octomap_out_, octomap_resolution_, &voxels); !st.isOk()) {
      std::cerr << "error: " << st.message() << "\n";
      return kExitInputError;
    }
    std::cout << "wrote " << octomap_out_ << " (" << voxels << " occupied voxels of " << octomap_resolution_
              << " m)\n";
    return kExitSolved;
  }
  return std::nullopt;
}

std::unique_ptr<BenchCommands> addBenchCommands(CLI::App& app) {
  auto c = std::unique_ptr<BenchCommands>(new BenchCommands());
  BenchOptions& b = c->bench_options_;
  c->bench_ = app.add_subcommand(
      "bench",
      "run TAMP benchmark problems over seeds, or a random suite of generated instances (each run a "
      "subprocess), and print a table");
  c->bench_->add_option("--seeds", b.seeds, "runs per problem (seeds first-seed, first-seed+1, ...)");
  c->bench_->add_option("--first-seed", b.first_seed, "first seed");
  c->bench_->add_option("--time-limit", b.time_limit, "seconds per run (the child is killed 5 s later)");
  c->bench_->add_option("--problems", b.problems,
                        "comma-separated: b1,b1-carlike,b2,b3,b4,b5,b7,b6-K-M-R,b6-series or folders");
  c->bench_->add_option("--problems-dir", b.problems_dir,
                        "folder holding b1/ b2/ ... (default: found above cwd or binary)");
  c->bench_->add_option("--work-dir", b.work_dir, "where plans and logs go (default: a new folder in /tmp)");
  c->bench_->add_option("--csv", b.csv, "write one row per run");
  c->bench_->add_option("--svg", b.svg, "write the B6 curve (time against size) as SVG");
  c->bench_->add_option("--plan-arg", b.plan_args,
                        "extra argument for `asymov plan`, e.g. --plan-arg=--no-backprop (repeatable)");
  c->bench_->add_flag(
      "--ablations", b.ablations,
      "also run each problem with --no-backprop, --no-learning, --no-lazy, --no-distance-tiebreak, "
      "--no-blocker-subgoals, --no-helpful-actions, --no-shared-roadmaps, --no-portfolio");
  c->bench_->add_flag("--quiet", b.quiet, "only the table");
  c->bench_->add_option("--suite", b.suite,
                        "'random': generated instances of every family (bench-gen --family), one plan each");
  c->bench_->add_option("--instances", b.instances, "--suite random: number of instances (default 20)");
  c->bench_->add_option("--seed", b.suite_seed, "--suite random: seed of the instance stream (default 1)");
  c->bench_->add_option(
      "--instances-dir", b.instances_dir,
      "--suite random: write the instances here (default: the work dir) to replay failures");
  c->gen_ =
      app.add_subcommand("bench-gen",
                         "write a B6 warehouse instance, or one of a --family (scene.yaml, domain.pddl, "
                         "problem.pddl)");
  c->gen_rooms_ = c->gen_->add_option("--rooms", c->gen_spec_.rooms,
                                      "rooms (B6: 8 x 8 m, in a grid, 2 m doors; relay: rooms in a row)");
  c->gen_robots_ = c->gen_->add_option("--robots", c->gen_spec_.robots, "fork-lifts K (F1/F2 alternating)");
  c->gen_boxes_ = c->gen_->add_option("--boxes", c->gen_spec_.boxes, "boxes M (clutter: clutter boxes)");
  FamilySpec& f = c->family_spec_;
  c->gen_->add_option("--family", f.family,
                      "crate-wall, relay, clutter or warehouse; sizes not given are drawn from the seed");
  c->gen_->add_option("--columns", f.columns, "crate-wall: crate columns (1..4)");
  c->gen_->add_option("--rows", f.rows, "crate-wall: crate rows (1..6)");
  c->gen_->add_option("--payloads", f.payloads, "crate-wall, relay: payloads; clutter: goal boxes (1..3)");
  c->gen_->add_option("--steering", f.steering, "--family: holonomic, carlike or random (default)");
  c->gen_->add_option("--orientation", f.orientation,
                      "--family: 0..15 (bit 0 mirror x, bit 1 mirror y, bits 2-3 quarter turns), -1 random");
  c->gen_->add_option("--seed", c->gen_spec_.seed, "random seed");
  c->gen_->add_option("-o,--output", c->gen_dir_, "output folder")->required();
  c->octomap_ = app.add_subcommand(
      "bench-octomap", "write the static primitives of SCENE as an OctoMap (.bt) of surface voxels");
  c->octomap_->add_option("scene", c->octomap_scene_, "scene YAML")->required()->check(CLI::ExistingFile);
  c->octomap_->add_option("-o,--output", c->octomap_out_, "OctoMap file (.bt)")->required();
  c->octomap_->add_option("--resolution", c->octomap_resolution_, "voxel size in metres (default 0.05)");
  return c;
}

}  // namespace asymov::coordinator
