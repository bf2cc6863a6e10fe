// YamlReader: typed access to yaml-cpp nodes that reports every problem as a diagnostic with the
// file, line and column of the offending node, instead of throwing.
#pragma once

#include <yaml-cpp/yaml.h>

#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "asymov/core/diagnostics.h"
#include "asymov/geometry/pose2.h"

namespace asymov::geometry::internal {

// Parses "1.5", "pi", "-pi/2", "3*pi/4", "0.5pi" (radians); nullopt if not a number.
std::optional<double> parseNumber(std::string_view text);

class YamlReader {
 public:
  YamlReader(std::string file, Diagnostics& diagnostics)
      : file_(std::move(file)), diagnostics_(diagnostics) {}

  const std::string& file() const { return file_; }
  void error(const YAML::Mark& mark, std::string message);
  void error(const YAML::Node& at, std::string message) {
    error(at.IsDefined() ? at.Mark() : YAML::Mark::null_mark(), std::move(message));
  }
  std::size_t errorCount() const { return diagnostics_.size(); }

  // Reports keys of `map` not in `allowed` ("unknown key 'x' in <what>"); false if `map` is not a map.
  bool checkMap(const YAML::Node& map, std::initializer_list<std::string_view> allowed,
                std::string_view what);
  bool isSequence(const YAML::Node& node, std::string_view what);
  // map[key]; reports "missing field 'key' in <what>" and returns an undefined node when absent.
  YAML::Node required(const YAML::Node& map, std::string_view key, std::string_view what);

  // Finite and within ±kMaxSceneMagnitude (asymov/geometry/scene_limits.h), else an error.
  std::optional<double> number(const YAML::Node& node, std::string_view what);
  std::optional<double> inRange(const YAML::Node& node, double min, double max, std::string_view what);
  std::optional<double> positive(const YAML::Node& node, std::string_view what);  // > 0
  std::optional<double> nonNegative(const YAML::Node& node, std::string_view what);
  std::optional<std::string> string(const YAML::Node& node, std::string_view what);
  std::optional<bool> boolean(const YAML::Node& node, std::string_view what);
  // A sequence of [min_count, max_count] numbers.
  std::optional<std::vector<double>> numbers(const YAML::Node& node, std::size_t min_count,
                                             std::size_t max_count, std::string_view what);
  // [min, max] with min <= max.
  std::optional<std::pair<double, double>> interval(const YAML::Node& node, std::string_view what);
  std::optional<std::vector<std::string>> strings(const YAML::Node& node, std::string_view what);
  // [x, y], [x, y, yaw] or {x: .., y: .., yaw: ..}.
  std::optional<Pose2> pose(const YAML::Node& node, std::string_view what);

 private:
  std::string file_;
  Diagnostics& diagnostics_;
};

}  // namespace asymov::geometry::internal
