// Tests of the asymov-roadmap CLI: statistics, SVG, save/load, query, and input errors (in process),
// plus one run of the real binary.
#include "roadmap_cli.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "asymov/core/exit_codes.h"

namespace asymov::roadmap_cli {
namespace {

const std::string kScene = std::string(ASYMOV_ROADMAP_TEST_DATA) + "/two_rooms.yaml";

struct Result {
  int code;
  std::string out, err;
};

Result runCli(std::vector<std::string> args) {
  args.insert(args.begin(), "asymov-roadmap");
  std::vector<const char*> argv;
  for (const auto& a : args) argv.push_back(a.c_str());
  std::ostringstream out, err;
  const int code = runRoadmapCli(static_cast<int>(argv.size()), argv.data(), out, err);
  return {code, out.str(), err.str()};
}

std::string tempPath(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("asymov_cli_" + std::to_string(::getpid()) + "_" + name))
      .string();
}

std::string readFile(const std::string& path) {
  std::ifstream f(path);
  return {std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>()};
}

TEST(RoadmapCliTest, BuildPrintsStatisticsAndWritesSvg) {
  const std::string svg = tempPath("build.svg");
  const auto r = runCli({"build", kScene, "--robot", "r", "--nodes", "80", "--seed", "3", "--svg", svg});
  ASSERT_EQ(r.code, kExitSolved) << r.err;
  EXPECT_NE(r.out.find("nodes:"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("edges:"), std::string::npos);
  EXPECT_NE(r.out.find("components:"), std::string::npos);
  EXPECT_NE(r.out.find("nodes/s:"), std::string::npos);
  EXPECT_NE(r.out.find("memory/node:"), std::string::npos);
  const std::string text = readFile(svg);
  EXPECT_EQ(text.rfind("<svg", 0), 0u);
  EXPECT_NE(text.find("<polyline"), std::string::npos);  // edges
  EXPECT_NE(text.find("<circle"), std::string::npos);    // nodes
  EXPECT_NE(text.find("</svg>"), std::string::npos);
  std::filesystem::remove(svg);
}

TEST(RoadmapCliTest, SaveThenLoadExtendsTheSavedRoadmap) {
  const std::string file = tempPath("saved.rm");
  const auto first =
      runCli({"build", kScene, "--robot", "r", "--carry", "o", "--nodes", "40", "--save", file});
  ASSERT_EQ(first.code, kExitSolved) << first.err;
  EXPECT_NE(first.out.find("r-o TA"), std::string::npos) << first.out;
  const auto second =
      runCli({"build", kScene, "--robot", "r", "--carry", "o", "--nodes", "10", "--load", file});
  ASSERT_EQ(second.code, kExitSolved) << second.err;
  EXPECT_NE(second.out.find("loaded " + file), std::string::npos) << second.out;
  // Another seed: the file is stale, ignored with a warning, and a fresh roadmap is built.
  const auto stale = runCli(
      {"build", kScene, "--robot", "r", "--carry", "o", "--nodes", "10", "--seed", "2", "--load", file});
  ASSERT_EQ(stale.code, kExitSolved) << stale.err;
  EXPECT_NE(stale.err.find("stale"), std::string::npos) << stale.err;
  EXPECT_EQ(stale.out.find("loaded"), std::string::npos);
  std::filesystem::remove(file);
}

TEST(RoadmapCliTest, QueryThroughTheDoor) {
  const auto r = runCli({"query", kScene, "--robot", "r", "--nodes", "200", "--from", "1", "3", "0", "--to",
                         "11", "3", "1.57"});
  ASSERT_EQ(r.code, kExitSolved) << r.out << r.err;
  EXPECT_NE(r.out.find("path:"), std::string::npos) << r.out;
}

TEST(RoadmapCliTest, InputErrorsAreReportedWithExitCode30) {
  auto r = runCli({"build", kScene, "--robot", "nobody"});
  EXPECT_EQ(r.code, kExitInputError);
  EXPECT_NE(r.err.find("no robot named 'nobody'"), std::string::npos) << r.err;
  r = runCli({"build", kScene, "--robot", "car", "--carry", "o"});
  EXPECT_EQ(r.code, kExitInputError);
  EXPECT_NE(r.err.find("no grasp"), std::string::npos) << r.err;
  r = runCli({"build", "/nonexistent/scene.yaml", "--robot", "r"});
  EXPECT_EQ(r.code, kExitInputError);
  EXPECT_NE(r.err.find("/nonexistent/scene.yaml"), std::string::npos) << r.err;
  r = runCli({"build", kScene});
  EXPECT_EQ(r.code, kExitInputError);
  EXPECT_NE(r.err.find("--robot"), std::string::npos) << r.err;
  // A scene with an error names file and line.
  const std::string bad = tempPath("bad.yaml");
  {
    std::ofstream f(bad);
    f << "format: 1\nbounds: {x: [0, 5], y: [0, 5]}\nrobots:\n  - name: r\n    steering: warp\n";
  }
  r = runCli({"build", bad, "--robot", "r"});
  EXPECT_EQ(r.code, kExitInputError);
  EXPECT_NE(r.err.find(bad + ":5"), std::string::npos) << r.err;
  std::filesystem::remove(bad);
}

TEST(RoadmapCliTest, RealBinaryRuns) {
  const std::string out = tempPath("binary.txt");
  const std::string cmd =
      std::string(ASYMOV_ROADMAP_CLI) + " build " + kScene + " --robot car --nodes 30 > " + out + " 2>&1";
  const int status = std::system(cmd.c_str());
  ASSERT_EQ(WEXITSTATUS(status), 0) << readFile(out);
  EXPECT_NE(readFile(out).find("reeds-shepp"), std::string::npos) << readFile(out);
  std::filesystem::remove(out);
}

}  // namespace
}  // namespace asymov::roadmap_cli
