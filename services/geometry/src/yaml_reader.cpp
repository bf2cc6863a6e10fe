// YamlReader: diagnostics-reporting typed access to yaml-cpp nodes.
#include "yaml_reader.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>

#include "asymov/geometry/scene_limits.h"

namespace asymov::geometry::internal {
namespace {

std::string_view trim(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  return s;
}

std::optional<double> plainNumber(std::string_view s) {
  s = trim(s);
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  if (s.empty()) return std::nullopt;
  double v = 0.0;
  auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || end != s.data() + s.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

std::string kindName(const YAML::Node& n) {
  switch (n.Type()) {
    case YAML::NodeType::Map:
      return "a map";
    case YAML::NodeType::Sequence:
      return "a list";
    case YAML::NodeType::Scalar:
      return "'" + n.Scalar() + "'";
    case YAML::NodeType::Null:
      return "nothing";
    default:
      return "undefined";
  }
}

// "1e+06" -> "1e6", "0.001" as is.
std::string formatLimit(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%g", v);
  std::string s = buffer;
  if (auto e = s.find("e+0"); e != std::string::npos) s.replace(e, 3, "e");
  if (auto e = s.find("e+"); e != std::string::npos) s.replace(e, 2, "e");
  if (auto e = s.find("e-0"); e != std::string::npos) s.replace(e, 3, "e-");
  return s;
}

}  // namespace

std::optional<double> parseNumber(std::string_view text) {
  text = trim(text);
  if (auto v = plainNumber(text)) return v;
  const auto pos = text.find("pi");
  if (pos == std::string_view::npos) return std::nullopt;
  std::string_view before = trim(text.substr(0, pos)), after = trim(text.substr(pos + 2));
  double coefficient = 1.0;
  if (!before.empty() && before.back() == '*') before = trim(before.substr(0, before.size() - 1));
  if (before == "-") {
    coefficient = -1.0;
  } else if (!before.empty() && before != "+") {
    auto c = plainNumber(before);
    if (!c) return std::nullopt;
    coefficient = *c;
  }
  double denominator = 1.0;
  if (!after.empty()) {
    if (after.front() != '/') return std::nullopt;
    auto d = plainNumber(after.substr(1));
    if (!d || *d == 0.0) return std::nullopt;
    denominator = *d;
  }
  return coefficient * M_PI / denominator;
}

void YamlReader::error(const YAML::Mark& mark, std::string message) {
  const bool known = mark.line >= 0;
  diagnostics_.error(file_, known ? mark.line + 1 : 0, known ? mark.column + 1 : 0, std::move(message));
}

bool YamlReader::checkMap(const YAML::Node& map, std::initializer_list<std::string_view> allowed,
                          std::string_view what) {
  if (!map.IsMap()) {
    error(map, std::string(what) + " must be a map, got " + kindName(map));
    return false;
  }
  for (auto it = map.begin(); it != map.end(); ++it) {
    const std::string key = it->first.IsScalar() ? it->first.Scalar() : std::string("?");
    if (std::find(allowed.begin(), allowed.end(), key) == allowed.end()) {
      std::string list;
      for (auto a : allowed) list += (list.empty() ? "" : ", ") + std::string(a);
      error(it->first, "unknown key '" + key + "' in " + std::string(what) + " (allowed: " + list + ")");
    }
  }
  return true;
}

bool YamlReader::isSequence(const YAML::Node& node, std::string_view what) {
  if (node.IsSequence()) return true;
  error(node, std::string(what) + " must be a list, got " + kindName(node));
  return false;
}

YAML::Node YamlReader::required(const YAML::Node& map, std::string_view key, std::string_view what) {
  const YAML::Node& m = map;
  YAML::Node value = m[std::string(key)];
  if (!value.IsDefined()) {
    error(map, "missing field '" + std::string(key) + "' in " + std::string(what));
    return YAML::Node(YAML::NodeType::Undefined);
  }
  return value;
}

std::optional<double> YamlReader::number(const YAML::Node& node, std::string_view what) {
  if (!node.IsDefined()) return std::nullopt;
  if (node.IsScalar()) {
    if (auto v = parseNumber(node.Scalar())) {
      if (std::isfinite(*v) && std::fabs(*v) <= kMaxSceneMagnitude) return v;
      error(node, std::string(what) + " must be a finite number within ±" + formatLimit(kMaxSceneMagnitude) +
                      " (the scene format's limit), got " + node.Scalar());
      return std::nullopt;
    }
  }
  error(node, std::string(what) + " must be a number, got " + kindName(node));
  return std::nullopt;
}

std::optional<double> YamlReader::inRange(const YAML::Node& node, double min, double max,
                                          std::string_view what) {
  auto v = number(node, what);
  if (v && !(*v >= min && *v <= max)) {
    error(node, std::string(what) + " must be in [" + formatLimit(min) + ", " + formatLimit(max) + "], got " +
                    node.Scalar());
    return std::nullopt;
  }
  return v;
}

std::optional<double> YamlReader::positive(const YAML::Node& node, std::string_view what) {
  auto v = number(node, what);
  if (v && *v <= 0.0) {
    error(node, std::string(what) + " must be > 0, got " + node.Scalar());
    return std::nullopt;
  }
  return v;
}

std::optional<double> YamlReader::nonNegative(const YAML::Node& node, std::string_view what) {
  auto v = number(node, what);
  if (v && *v < 0.0) {
    error(node, std::string(what) + " must be >= 0, got " + node.Scalar());
    return std::nullopt;
  }
  return v;
}

std::optional<std::string> YamlReader::string(const YAML::Node& node, std::string_view what) {
  if (!node.IsDefined()) return std::nullopt;
  if (node.IsScalar() && !node.Scalar().empty()) return node.Scalar();
  error(node, std::string(what) + " must be a non-empty string, got " + kindName(node));
  return std::nullopt;
}

std::optional<bool> YamlReader::boolean(const YAML::Node& node, std::string_view what) {
  if (!node.IsDefined()) return std::nullopt;
  if (node.IsScalar()) {
    const std::string& s = node.Scalar();
    if (s == "true" || s == "True" || s == "yes") return true;
    if (s == "false" || s == "False" || s == "no") return false;
  }
  error(node, std::string(what) + " must be true or false, got " + kindName(node));
  return std::nullopt;
}

std::optional<std::vector<double>> YamlReader::numbers(const YAML::Node& node, std::size_t min_count,
                                                       std::size_t max_count, std::string_view what) {
  if (!node.IsDefined()) return std::nullopt;
  if (!node.IsSequence() || node.size() < min_count || node.size() > max_count) {
    const std::string count = min_count == max_count
                                  ? std::to_string(min_count)
                                  : std::to_string(min_count) + " to " + std::to_string(max_count);
    error(node, std::string(what) + " must be a list of " + count + " numbers, got " + kindName(node) +
                    (node.IsSequence() ? " of " + std::to_string(node.size()) : ""));
    return std::nullopt;
  }
  std::vector<double> out;
  bool ok = true;
  for (const auto& item : node) {
    auto v = number(item, what);
    if (v) out.push_back(*v);
    ok = ok && v.has_value();
  }
  if (!ok) return std::nullopt;
  return out;
}

std::optional<std::pair<double, double>> YamlReader::interval(const YAML::Node& node, std::string_view what) {
  auto v = numbers(node, 2, 2, what);
  if (!v) return std::nullopt;
  if ((*v)[0] > (*v)[1]) {
    error(node, std::string(what) + " must be [min, max] with min <= max");
    return std::nullopt;
  }
  return std::make_pair((*v)[0], (*v)[1]);
}

std::optional<std::vector<std::string>> YamlReader::strings(const YAML::Node& node, std::string_view what) {
  if (!node.IsDefined()) return std::nullopt;
  if (!isSequence(node, what)) return std::nullopt;
  std::vector<std::string> out;
  bool ok = true;
  for (const auto& item : node) {
    auto s = string(item, std::string("an entry of ") + std::string(what));
    if (s) out.push_back(*s);
    ok = ok && s.has_value();
  }
  if (!ok) return std::nullopt;
  return out;
}

std::optional<Pose2> YamlReader::pose(const YAML::Node& node, std::string_view what) {
  if (!node.IsDefined()) return std::nullopt;
  if (node.IsMap()) {
    if (!checkMap(node, {"x", "y", "yaw"}, what)) return std::nullopt;
    auto x = number(required(node, "x", what), std::string(what) + " x");
    auto y = number(required(node, "y", what), std::string(what) + " y");
    std::optional<double> yaw = 0.0;
    if (node["yaw"]) yaw = number(node["yaw"], std::string(what) + " yaw");
    if (!x || !y || !yaw) return std::nullopt;
    return Pose2{*x, *y, normalizeAngle(*yaw)};
  }
  if (!node.IsSequence() || node.size() < 2 || node.size() > 3) {
    error(node, std::string(what) + " must be [x, y], [x, y, yaw] or {x, y, yaw}, got " + kindName(node));
    return std::nullopt;
  }
  auto v = numbers(node, 2, 3, what);
  if (!v) return std::nullopt;
  return Pose2{(*v)[0], (*v)[1], v->size() == 3 ? normalizeAngle((*v)[2]) : 0.0};
}

}  // namespace asymov::geometry::internal
