// Gantt strip of a plan's schedule (see gantt_strip.h).
#include "gantt_strip.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace asymov::plan::internal {
namespace {

constexpr double kRowHeight = 18.0, kLabelWidth = 70.0, kAxisHeight = 22.0, kTitleHeight = 16.0;

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", v);
  return buf;
}

// A "nice" tick step (1, 2 or 5 x 10^k) giving about `ticks` ticks over `span`.
double tickStep(double span, int ticks) {
  const double raw = span / std::max(1, ticks);
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0, 10.0}) {
    if (m * p >= raw) return m * p;
  }
  return 10.0 * p;
}

std::string escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '&')
      out += "&amp;";
    else if (c == '<')
      out += "&lt;";
    else if (c == '>')
      out += "&gt;";
    else if (c == '"')
      out += "&quot;";
    else
      out += c;
  }
  return out;
}

}  // namespace

std::string actionRobot(const PlanFile& plan, const PlanAction& action) {
  if (!action.motions.empty()) return action.motions.front().robot;
  if (!action.robot.empty()) return action.robot;
  // Symbolic action: the first robot among the PDDL arguments.
  std::istringstream in(action.pddl);
  std::string token;
  while (in >> token) {
    token.erase(std::remove_if(token.begin(), token.end(), [](char c) { return c == '(' || c == ')'; }),
                token.end());
    for (const auto& b : plan.bodies) {
      if (b.kind == "robot" && b.name == token) return token;
    }
  }
  return "";
}

std::vector<GanttBar> ganttBars(const PlanFile& plan) {
  std::vector<GanttBar> bars;
  for (std::size_t i = 0; i < plan.actions.size(); ++i) {
    const auto& a = plan.actions[i];
    std::string robot = actionRobot(plan, a);
    if (robot.empty()) continue;
    bars.push_back({static_cast<int>(i), std::move(robot), a.start, a.end});
  }
  return bars;
}

std::string renderGanttStrip(const PlanFile& plan, const std::map<std::string, std::string>& robot_colour,
                             double x0, double y0, double width, double& height) {
  std::vector<std::string> rows;
  for (const auto& b : plan.bodies) {
    if (b.kind == "robot") rows.push_back(b.name);
  }
  const auto bars = ganttBars(plan);
  const double makespan = std::max(plan.makespan(), 1e-6);
  const double left = x0 + kLabelWidth, span = std::max(width - kLabelWidth, 1.0);
  auto px = [&](double t) { return left + span * t / makespan; };
  const double top = y0 + kTitleHeight;
  std::ostringstream out;
  out << "<g class=\"gantt\">\n<text x=\"" << num(x0) << "\" y=\"" << num(y0 + 11)
      << "\" font-size=\"12\" font-family=\"sans-serif\">"
      << escape("Schedule: makespan " + num(plan.makespan()) + " s (one row per robot, bars = timed actions)")
      << "</text>\n";
  for (std::size_t r = 0; r < rows.size(); ++r) {
    const double y = top + kRowHeight * static_cast<double>(r);
    out << "<rect class=\"gantt-row\" x=\"" << num(left) << "\" y=\"" << num(y) << "\" width=\"" << num(span)
        << "\" height=\"" << num(kRowHeight) << "\" fill=\"" << (r % 2 == 0 ? "#f4f4f4" : "#ffffff")
        << "\"/>\n"
        << "<text class=\"gantt-robot\" x=\"" << num(left - 6) << "\" y=\"" << num(y + 13)
        << "\" font-size=\"11\" font-family=\"sans-serif\" text-anchor=\"end\">" << escape(rows[r])
        << "</text>\n";
  }
  for (const auto& bar : bars) {
    const auto row = std::find(rows.begin(), rows.end(), bar.robot);
    if (row == rows.end()) continue;
    const double y = top + kRowHeight * static_cast<double>(row - rows.begin()) + 2;
    const double x1 = px(bar.start),
                 w = std::max(px(bar.end) - x1, 1.5);  // instantaneous actions stay visible
    auto colour = robot_colour.find(bar.robot);
    const auto& a = plan.actions[static_cast<std::size_t>(bar.action)];
    out << "<rect class=\"gantt-bar\" x=\"" << num(x1) << "\" y=\"" << num(y) << "\" width=\"" << num(w)
        << "\" height=\"" << num(kRowHeight - 4) << "\" fill=\""
        << (colour == robot_colour.end() ? std::string("#9e9e9e") : colour->second) << "\" fill-opacity=\""
        << (a.kind == "goto" ? "0.75" : "0.35") << "\" stroke=\"#333333\" stroke-width=\"0.5\"><title>"
        << escape(std::to_string(bar.action + 1) + ". " + a.pddl + " [" + num(bar.start) + ", " +
                  num(bar.end) + "] s")
        << "</title></rect>\n";
    if (w >= 14.0) {
      out << "<text x=\"" << num(x1 + w / 2) << "\" y=\"" << num(y + 11)
          << "\" font-size=\"9\" font-family=\"sans-serif\" text-anchor=\"middle\">" << bar.action + 1
          << "</text>\n";
    }
  }
  const double axis = top + kRowHeight * static_cast<double>(rows.size());
  out << "<line x1=\"" << num(left) << "\" y1=\"" << num(axis) << "\" x2=\"" << num(left + span) << "\" y2=\""
      << num(axis) << "\" stroke=\"black\"/>\n";
  const double step = tickStep(makespan, 10);
  for (double t = 0; t <= makespan + 1e-9; t += step) {
    out << "<line x1=\"" << num(px(t)) << "\" y1=\"" << num(axis) << "\" x2=\"" << num(px(t)) << "\" y2=\""
        << num(axis + 4) << "\" stroke=\"black\"/>\n<text x=\"" << num(px(t)) << "\" y=\"" << num(axis + 15)
        << "\" font-size=\"9\" font-family=\"sans-serif\" text-anchor=\"middle\">" << num(t) << "</text>\n";
  }
  out << "<text x=\"" << num(left + span) << "\" y=\"" << num(axis + 15)
      << "\" font-size=\"9\" font-family=\"sans-serif\" text-anchor=\"end\" dy=\"10\">t [s]</text>\n</g>\n";
  height = kTitleHeight + kRowHeight * static_cast<double>(rows.size()) + kAxisHeight + 10;
  return out.str();
}

}  // namespace asymov::plan::internal
