// bench sub-command: fork per problem, wait4() for the child's peak RSS, tabulate.
#include "bench_command.h"

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <vector>

#include "asymov/core/exit_codes.h"
#include "plan_command.h"

namespace asymov::task {
namespace fs = std::filesystem;
namespace {

struct Problem {
  std::string name, domain, problem;
};

std::vector<Problem> findProblems(const std::string& root) {
  std::vector<Problem> out;
  std::vector<fs::path> dirs;
  for (const auto& e : fs::directory_iterator(root))
    if (e.is_directory()) dirs.push_back(e.path());
  std::sort(dirs.begin(), dirs.end());
  for (const auto& d : dirs) {
    std::vector<fs::path> files;
    for (const auto& e : fs::directory_iterator(d))
      if (e.path().extension() == ".pddl" && e.path().filename().string().find("domain") == std::string::npos)
        files.push_back(e.path());
    std::sort(files.begin(), files.end(), [](const fs::path& a, const fs::path& b) {
      auto na = a.stem().string(), nb = b.stem().string();
      return na.size() != nb.size() ? na.size() < nb.size() : na < nb;
    });
    for (const auto& f : files) {
      fs::path dom = d / "domain.pddl";
      fs::path specific = d / (f.stem().string() + "-domain.pddl");
      if (fs::exists(specific)) dom = specific;
      out.push_back({d.filename().string() + "/" + f.filename().string(), dom.string(), f.string()});
    }
  }
  return out;
}

}  // namespace

int runBench(const BenchOptions& options) {
  if (!fs::is_directory(options.directory)) {
    std::fprintf(stderr, "error: benchmark directory %s does not exist\n", options.directory.c_str());
    return kExitInputError;
  }
  auto problems = findProblems(options.directory);
  std::printf("%-44s %-7s %6s %8s %10s %10s %9s %9s\n", "problem", "solved", "length", "cost", "expansions",
              "evals/s", "time[s]", "peak[MB]");
  int solved = 0, total = 0;
  double total_time = 0;
  std::uint64_t total_evals = 0;
  double total_search = 0;
  for (const auto& p : problems) {
    if (!options.filter.empty() && p.name.find(options.filter) == std::string::npos) continue;
    ++total;
    int fds[2];
    if (pipe(fds) != 0) return kExitInternalError;
    std::fflush(stdout);
    pid_t pid = fork();
    if (pid == 0) {
      close(fds[0]);
      PlanOptions po;
      po.domain = p.domain;
      po.problem = p.problem;
      po.search = options.search;
      po.time_limit = options.time_limit;
      po.print_plan = false;
      SolveReport r = solve(po);
      char buf[512];
      int n =
          std::snprintf(buf, sizeof buf, "%d %zu %.17g %llu %llu %.17g %.17g\n", r.exit_code, r.length,
                        r.cost, static_cast<unsigned long long>(r.expansions),
                        static_cast<unsigned long long>(r.evaluations), r.search_seconds, r.total_seconds);
      ssize_t written = write(fds[1], buf, static_cast<std::size_t>(n));
      (void)written;
      close(fds[1]);
      _exit(0);
    }
    close(fds[1]);
    std::string line;
    char buf[512];
    ssize_t n;
    while ((n = read(fds[0], buf, sizeof buf)) > 0) line.append(buf, static_cast<std::size_t>(n));
    close(fds[0]);
    int status = 0;
    struct rusage usage;
    std::memset(&usage, 0, sizeof usage);
    wait4(pid, &status, 0, &usage);
    int code = -1;
    std::size_t length = 0;
    double cost = 0, search_s = 0, total_s = 0;
    unsigned long long exp = 0, evals = 0;
    bool parsed = std::sscanf(line.c_str(), "%d %zu %lg %llu %llu %lg %lg", &code, &length, &cost, &exp,
                              &evals, &search_s, &total_s) == 7;
    const char* verdict = !parsed                   ? "crash"
                          : code == kExitSolved     ? "yes"
                          : code == kExitTimeLimit  ? "timeout"
                          : code == kExitUnsolvable ? "unsolv"
                                                    : "error";
    if (parsed && code == kExitSolved) ++solved;
    total_time += total_s;
    total_evals += evals;
    total_search += search_s;
    std::printf("%-44s %-7s %6zu %8.0f %10llu %10.0f %9.2f %9.1f\n", p.name.c_str(), verdict, length, cost,
                exp, search_s > 0 ? static_cast<double>(evals) / search_s : 0.0, total_s,
                static_cast<double>(usage.ru_maxrss) / 1024.0);
    std::fflush(stdout);
  }
  std::printf("solved %d/%d, total time %.2f s, mean evaluations/s %.0f\n", solved, total, total_time,
              total_search > 0 ? static_cast<double>(total_evals) / total_search : 0.0);
  return solved == total ? kExitSolved : kExitUnsolvable;
}

}  // namespace asymov::task
