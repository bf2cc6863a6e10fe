// Bench figures: path length from plan waypoints, medians over solved runs, the table and the B6 SVG;
// `asymov bench` on B5 over 2 seeds (real subprocesses) prints a table with 2/2; bad names refused.
#include "bench_command.h"

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <string>

namespace asymov::coordinator {
namespace {

TEST(BenchFigures, PathLengthSumsEveryMotion) {
  const auto plan = nlohmann::json::parse(R"({"actions": [
    {"kind": "goto", "motions": [{"waypoints": [[0, 0, 0, 0], [1, 3, 4, 0], [2, 3, 5, 1]]}]},
    {"kind": "grasp"},
    {"kind": "goto", "motions": [{"waypoints": [[3, 1, 1, 0], [4, 1, 3, 0]]}, {"waypoints": [[3, 0, 0, 0], [4, 1, 0, 0]]}]}]})");
  EXPECT_DOUBLE_EQ(planPathLength(plan), 5.0 + 1.0 + 2.0 + 1.0);
  EXPECT_DOUBLE_EQ(planPathLength(nlohmann::json::object()), 0.0);
}

TEST(BenchFigures, MediansOverSolvedRunsCountsOverAll) {
  std::vector<BenchRun> runs(4);
  const double times[] = {1.0, 3.0, 2.0, 60.0};
  for (int i = 0; i < 4; ++i) {
    runs[i].problem = "bx";
    runs[i].solved = i < 3;
    runs[i].planning_seconds = times[i];
    runs[i].actions = 10 + i;
    runs[i].peak_rss_kb = 1000 * (i + 1);
  }
  runs.push_back(BenchRun{});
  runs.back().problem = "other";
  const BenchRow row = summarize("bx", runs);
  EXPECT_EQ(row.solved, 3);
  EXPECT_EQ(row.total, 4);
  EXPECT_DOUBLE_EQ(row.median_time, 2.0);
  EXPECT_DOUBLE_EQ(row.max_time, 3.0);
  EXPECT_DOUBLE_EQ(row.actions, 11.0);
  EXPECT_EQ(row.peak_rss_kb, 4000);
  const std::string table = formatTable({row});
  EXPECT_NE(table.find("bx"), std::string::npos);
  EXPECT_NE(table.find("3/4"), std::string::npos);
}

TEST(BenchFigures, GrowthInBoxesIsTheLogLogSlopeOfMedianTime) {
  BenchRow m8{"b6-4-8-9", 3, 3, 0.5, 1, 40, 0, 0, 0, 0, 0, 0};
  BenchRow m16{"b6-4-16-9", 3, 3, 2.0, 3, 80, 0, 0, 0, 0, 0, 0};   // x2 boxes, x4 time
  BenchRow m32{"b6-4-32-9", 2, 3, 8.0, 9, 160, 0, 0, 0, 0, 0, 0};  // x2 boxes, x4 time
  BenchRow other{"b6-2-4-2", 1, 1, 1.0, 1, 10, 0, 0, 0, 0, 0, 0};  // alone in its group: no line
  const std::string g = formatGrowth({m8, other, m16, m32});
  EXPECT_NE(g.find("(4 robots, 9 rooms): median time ~ M^2.00 over M = 8..32 (1 runs unsolved)"),
            std::string::npos)
      << g;
  EXPECT_EQ(g.find("2 robots"), std::string::npos) << g;
  BenchRow never{"b6-4-64-9", 0, 3, 0, 0, 0, 0, 0, 0, 0, 0, 0};
  EXPECT_NE(formatGrowth({m8, never}).find("never solved"), std::string::npos);
  EXPECT_EQ(formatGrowth({BenchRow{"b1", 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1}}), "");
}

TEST(BenchFigures, ScalingSvgHasAPointPerB6Size) {
  BenchRow a{"b6-1-2-2", 2, 2, 1.5, 2.0, 8, 10, 12, 100, 1, 0, 1000};
  BenchRow b{"b6-2-4-2", 1, 2, 4.0, 4.0, 16, 20, 24, 200, 2, 0, 2000};
  BenchRow other{"b1", 2, 2, 1, 1, 12, 30, 40, 900, 3, 1, 100};
  const std::string svg = renderScalingSvg({a, b, other}, 60);
  EXPECT_EQ(svg.rfind("<svg", 0), 0u);
  std::size_t circles = 0;
  for (auto p = svg.find("<circle"); p != std::string::npos; p = svg.find("<circle", p + 1)) ++circles;
  EXPECT_EQ(circles, 2u);
  EXPECT_NE(svg.find("(2,4,2) 1/2"), std::string::npos);
}

std::pair<int, std::string> capture(const std::string& command) {
  std::string out;
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return {-1, out};
  char buf[4096];
  while (std::fgets(buf, sizeof buf, pipe) != nullptr) out += buf;
  const int status = pclose(pipe);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

TEST(BenchCli, B5OverTwoSeedsIsSolvedTwice) {
  const auto [rc, out] =
      capture(std::string(ASYMOV_BIN) + " bench --problems b5 --seeds 2 --time-limit 40 --problems-dir " +
              ASYMOV_SOURCE_DIR + "/problems --quiet 2>&1");
  ASSERT_EQ(rc, 0) << out;
  const auto line = out.find("\nb5 ");
  ASSERT_NE(line, std::string::npos) << out;
  const std::string row = out.substr(line + 1, out.find('\n', line + 1) - line - 1);
  EXPECT_NE(row.find(" 2/2 "), std::string::npos) << out;
}

TEST(BenchCli, AblationsGiveOneRowPerVariantOnTheSameSeeds) {
  const auto [rc, out] = capture(
      std::string(ASYMOV_BIN) + " bench --problems b5 --seeds 1 --time-limit 40 --ablations --problems-dir " +
      ASYMOV_SOURCE_DIR + "/problems --quiet 2>&1");
  ASSERT_EQ(rc, 0) << out;
  EXPECT_NE(out.find("\nb5 "), std::string::npos) << out;
  for (const auto& flag : kAblations) {
    const auto line = out.find("\nb5 " + flag + " ");
    ASSERT_NE(line, std::string::npos) << flag << "\n" << out;
    const std::string row = out.substr(line + 1, out.find('\n', line + 1) - line - 1);
    EXPECT_NE(row.find(" 1/1 "), std::string::npos) << row;  // B5 needs none of them
  }
}

TEST(BenchCli, UnknownProblemIsAnInputError) {
  const auto [rc, out] =
      capture(std::string(ASYMOV_BIN) + " bench --problems nosuch --seeds 1 --problems-dir " +
              ASYMOV_SOURCE_DIR + "/problems 2>&1");
  EXPECT_EQ(rc, 30) << out;
  EXPECT_NE(out.find("nosuch"), std::string::npos) << out;
}

}  // namespace
}  // namespace asymov::coordinator
