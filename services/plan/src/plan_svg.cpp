// SVG rendering of a plan in the style of the aSyMov paper's Fig. 2: top view plus one panel per action.
#include "asymov/plan/plan_svg.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "asymov/plan/plan_colours.h"
#include "asymov/plan/trajectory.h"
#include "fcl_body.h"
#include "gantt_strip.h"
#include "plan_drawing.h"
#include "world_timeline.h"

namespace asymov::plan {

using geometry::Pose2;
using geometry::Shape;

namespace {

const std::string kObjectColour = plan::kObjectColour.hex();
const std::string kObstacleColour = plan::kObstacleColour.hex();

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", v);
  return buf;
}

std::string escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

// Maps world xy into a pixel rectangle (y up in the world, down on screen).
struct View {
  double ox, oy, scale, xmin, ymax;
  double px(double x) const { return ox + (x - xmin) * scale; }
  double py(double y) const { return oy + (ymax - y) * scale; }
};

class SvgWriter {
 public:
  SvgWriter(const PlanFile& plan, const SvgOptions& options)
      : plan_(plan), options_(options), timeline_(plan) {
    for (const auto& b : plan.bodies) {
      std::vector<internal::FclShape> shapes;
      for (const auto& s : b.shapes) shapes.push_back(internal::footprintShape(s));
      body_shapes_.push_back(std::move(shapes));
    }
    int k = 0;
    for (const auto& b : plan.bodies)
      if (b.kind == "robot") robot_colour_[b.name] = robotColour(static_cast<std::size_t>(k++)).hex();
    buildTimeline();
  }

  std::string render() {
    const double wx = std::max(plan_.xmax - plan_.xmin, 1e-6), wy = std::max(plan_.ymax - plan_.ymin, 1e-6);
    const double margin = 20.0, width = options_.main_width_px;
    const double scale = width / wx;
    const View main{margin, margin + 24.0, scale, plan_.xmin, plan_.ymax};
    double y = main.oy + wy * scale + 16.0;
    std::ostringstream body;
    body << "<text x=\"" << margin << "\" y=\"" << margin + 8
         << "\" font-size=\"16\" font-family=\"sans-serif\">"
         << escape("Plan: " + std::to_string(plan_.actions.size()) + " actions, makespan " +
                   num(plan_.makespan()) + " s" +
                   (plan_.problem_file.empty()
                        ? ""
                        : " — " + std::filesystem::path(plan_.problem_file).filename().string()))
         << "</text>\n";
    drawWorld(body, main, -1, true);
    scaleBar(body, main, main.oy + wy * scale + 14.0);
    y += 22.0;
    y = legend(body, margin, y, width);
    // Action list (one column: names may be as wide as the picture) under the top view.
    const std::size_t chars = static_cast<std::size_t>(width / 7.3);  // monospace 12 px
    for (std::size_t i = 0; i < plan_.actions.size(); ++i) {
      body << "<text class=\"action-list\" x=\"" << num(margin) << "\" y=\""
           << num(y + 14.0 * static_cast<double>(i + 1))
           << "\" font-size=\"12\" font-family=\"monospace\" fill=\"" << actionColour(plan_.actions[i])
           << "\">" << escape(clip(std::to_string(i + 1) + ". " + plan_.actions[i].pddl, chars))
           << "</text>\n";
    }
    y += 14.0 * static_cast<double>(plan_.actions.size()) + 24.0;
    if (options_.gantt_strip && !plan_.actions.empty()) {
      double strip_height = 0;
      body << internal::renderGanttStrip(plan_, robot_colour_, margin, y, width, strip_height);
      y += strip_height + 10.0;
    }
    if (options_.action_panels && !plan_.actions.empty() &&
        static_cast<int>(plan_.actions.size()) <= options_.max_action_panels) {
      const int per_row = std::max(1, options_.panels_per_row);
      const double gap = 12.0;
      const double pw = (width - gap * (per_row - 1)) / per_row;
      const double ps = pw / wx, ph = wy * ps;
      for (std::size_t i = 0; i < plan_.actions.size(); ++i) {
        const int r = static_cast<int>(i) / per_row, c = static_cast<int>(i) % per_row;
        const double x0 = margin + c * (pw + gap), y0 = y + r * (ph + 30.0) + 14.0;
        body << "<g class=\"panel\">\n<text x=\"" << num(x0) << "\" y=\"" << num(y0 - 4)
             << "\" font-size=\"10\" font-family=\"monospace\">"
             << escape(clip(std::to_string(i + 1) + ". " + plan_.actions[i].pddl,
                            static_cast<std::size_t>(pw / 6.1)))
             << "</text>\n";
        drawWorld(body, View{x0, y0, ps, plan_.xmin, plan_.ymax}, static_cast<int>(i), false);
        body << "</g>\n";
      }
      const int panel_rows = (static_cast<int>(plan_.actions.size()) + per_row - 1) / per_row;
      y += panel_rows * (ph + 30.0) + 10.0;
    }
    std::ostringstream svg;
    svg << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
        << "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"" << num(width + 2 * margin)
        << "\" height=\"" << num(y + margin) << "\" viewBox=\"0 0 " << num(width + 2 * margin) << " "
        << num(y + margin) << "\">\n<rect x=\"0\" y=\"0\" width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
        << body.str() << "</svg>\n";
    return svg.str();
  }

 private:
  // `text` cut to `chars` characters, the cut marked with an ellipsis.
  static std::string clip(const std::string& text, std::size_t chars) {
    if (text.size() <= chars || chars < 2) return text;
    return text.substr(0, chars - 1) + "…";
  }

  // A bar of a round length (about 120 px) under the top view's left corner.
  void scaleBar(std::ostream& out, const View& v, double y) {
    double len = 0.05;
    for (double s : {0.1, 0.2, 0.5, 1.0, 2.0, 5.0, 10.0, 20.0, 50.0, 100.0, 200.0, 500.0, 1000.0})
      if (s * v.scale <= 120.0) len = s;
    const double x = v.px(plan_.xmin);
    out << "<g class=\"scale-bar\"><path d=\"M" << num(x) << " " << num(y - 4) << " v8 M" << num(x) << " "
        << num(y) << " h" << num(len * v.scale) << " M" << num(x + len * v.scale) << " " << num(y - 4)
        << " v8\" stroke=\"black\" stroke-width=\"2\" fill=\"none\"/><text x=\"" << num(x + len * v.scale + 6)
        << "\" y=\"" << num(y + 4) << "\" font-size=\"11\" font-family=\"sans-serif\">" << num(len)
        << " m</text></g>\n";
  }

  // Robots' colours, objects, obstacles, goal regions; returns the y below it.
  double legend(std::ostream& out, double x0, double y, double width) {
    std::vector<std::pair<std::string, std::string>> items;  // (swatch style, text)
    for (const auto& b : plan_.bodies)
      if (b.kind == "robot")
        items.emplace_back("fill=\"" + robot_colour_.at(b.name) + "\" fill-opacity=\"0.55\"",
                           "robot " + b.name);
    items.emplace_back("fill=\"" + kObjectColour + "\" fill-opacity=\"0.45\"", "object");
    items.emplace_back("fill=\"" + kObstacleColour + "\" fill-opacity=\"0.75\"", "obstacle");
    if (std::any_of(plan_.obstacles.begin(), plan_.obstacles.end(),
                    [](const auto& o) { return !o.absent_when.empty(); }))
      items.emplace_back("fill=\"#e0e0e0\" stroke-dasharray=\"3 2\"", "obstacle removed by an action");
    if (!plan_.goals.empty()) items.emplace_back("fill=\"#c8f0c8\" stroke-dasharray=\"4 2\"", "goal region");
    double x = x0;
    out << "<g class=\"legend\">";
    for (const auto& [style, text] : items) {
      const double w = 22.0 + 6.5 * static_cast<double>(text.size()) + 14.0;
      if (x + w > x0 + width) {
        x = x0;
        y += 16.0;
      }
      out << "<rect x=\"" << num(x) << "\" y=\"" << num(y - 9)
          << "\" width=\"12\" height=\"12\" stroke=\"#555\" " << style << "/><text x=\"" << num(x + 16)
          << "\" y=\"" << num(y + 1) << "\" font-size=\"11\" font-family=\"sans-serif\">" << escape(text)
          << "</text>";
      x += w;
    }
    out << "</g>\n";
    return y + 10.0;
  }

  std::string actionColour(const PlanAction& a) const {
    std::string robot = a.robot;
    if (!a.motions.empty()) robot = a.motions.front().robot;
    auto it = robot_colour_.find(robot);
    return it == robot_colour_.end() ? "#333333" : it->second;
  }
  std::string bodyColour(int b) const {
    const auto& body = timeline_.body(b);
    if (body.kind != "robot") return kObjectColour;
    return robot_colour_.at(body.name);
  }

  void buildTimeline() { internal::replayPlan(plan_, timeline_); }

  void polygon(std::ostream& out, const View& v, const std::vector<std::pair<double, double>>& pts,
               const std::string& style) {
    out << "<polygon points=\"";
    for (auto [x, y] : pts) out << num(v.px(x)) << "," << num(v.py(y)) << " ";
    out << "\" " << style << "/>\n";
  }

  void drawShape(std::ostream& out, const View& v, const internal::FclShape& s, const Pose2& pose,
                 const std::string& style) {
    if (s.shape.kind == Shape::Kind::kOcTree) {
      for (const auto& c : octreeCells(s.shape)) {
        const Pose2 a = pose.compose({c.xmin, c.ymin, 0}), b = pose.compose({c.xmax, c.ymax, 0});
        out << "<rect x=\"" << num(v.px(std::min(a.x, b.x))) << "\" y=\"" << num(v.py(std::max(a.y, b.y)))
            << "\" width=\"" << num(std::fabs(b.x - a.x) * v.scale) << "\" height=\""
            << num(std::fabs(b.y - a.y) * v.scale) << "\" " << style << "/>\n";
      }
      return;
    }
    if (s.corners.empty()) {
      const Pose2 c = pose.compose({s.shape.offset.x, s.shape.offset.y, 0.0});
      out << "<circle cx=\"" << num(v.px(c.x)) << "\" cy=\"" << num(v.py(c.y)) << "\" r=\""
          << num(s.radius * v.scale) << "\" " << style << "/>\n";
      return;
    }
    polygon(out, v, internal::footprintPolygon(s, pose), style);
  }

  const std::vector<internal::Rect>& octreeCells(const Shape& s) {
    auto it = octree_cells_.find(s.file);
    if (it == octree_cells_.end()) it = octree_cells_.emplace(s.file, internal::octreeFootprint(s)).first;
    return it->second;
  }

  void drawBody(std::ostream& out, const View& v, int b, const Pose2& pose, const std::string& style,
                bool label) {
    for (const auto& s : body_shapes_[static_cast<std::size_t>(b)]) drawShape(out, v, s, pose, style);
    if (label)
      out << "<text x=\"" << num(v.px(pose.x)) << "\" y=\"" << num(v.py(pose.y) + 4)
          << "\" font-size=\"11\" font-family=\"sans-serif\" text-anchor=\"middle\">"
          << escape(timeline_.body(b).name) << "</text>\n";
  }

  void path(std::ostream& out, const View& v, const std::vector<Waypoint>& wps, const std::string& colour,
            double w) {
    out << "<polyline class=\"trajectory\" fill=\"none\" stroke=\"" << colour << "\" stroke-width=\""
        << num(w) << "\" points=\"";
    for (const auto& p : wps) out << num(v.px(p.x)) << "," << num(v.py(p.y)) << " ";
    out << "\"/>\n";
  }

  // The world; `step` < 0: the overview (initial outlines, final poses, all paths, numbered labels);
  // otherwise the world at the start of action `step` with its motion highlighted.
  void drawWorld(std::ostream& out, const View& v, int step, bool overview) {
    const double wx = plan_.xmax - plan_.xmin, wy = plan_.ymax - plan_.ymin;
    out << "<rect class=\"workspace\" x=\"" << num(v.px(plan_.xmin)) << "\" y=\"" << num(v.py(plan_.ymax))
        << "\" width=\"" << num(wx * v.scale) << "\" height=\"" << num(wy * v.scale)
        << "\" fill=\"#fafafa\" stroke=\"black\" stroke-width=\"1\"/>\n";
    for (const auto& g : plan_.goals) {
      out << "<rect class=\"goal\" x=\"" << num(v.px(g.xmin)) << "\" y=\"" << num(v.py(g.ymax))
          << "\" width=\"" << num((g.xmax - g.xmin) * v.scale) << "\" height=\""
          << num((g.ymax - g.ymin) * v.scale)
          << "\" fill=\"#c8f0c8\" fill-opacity=\"0.6\" stroke=\"#2e7d32\" stroke-dasharray=\"4 2\"/>\n";
      if (overview)
        out << "<text x=\"" << num(v.px(g.xmin) + 2) << "\" y=\"" << num(v.py(g.ymin) - 3)
            << "\" font-size=\"10\" font-family=\"sans-serif\" fill=\"#2e7d32\">" << escape("goal " + g.body)
            << "</text>\n";
    }
    for (const auto& o : plan_.obstacles) {
      const std::string style = o.absent_when.empty()
                                    ? std::string("class=\"obstacle\" fill=\"") + kObstacleColour +
                                          "\" fill-opacity=\"0.75\" stroke=\"#616161\""
                                    : std::string(
                                          "class=\"obstacle\" fill=\"#e0e0e0\" stroke=\"#616161\" "
                                          "stroke-dasharray=\"3 2\"");
      for (const auto& s : o.shapes) drawShape(out, v, internal::footprintShape(s), Pose2{}, style);
    }
    const double t = step < 0 ? 0.0 : plan_.actions[static_cast<std::size_t>(step)].start;
    for (std::size_t b = 0; b < timeline_.numBodies(); ++b) {
      const int bi = static_cast<int>(b);
      const std::string colour = bodyColour(bi);
      if (overview) {
        drawBody(out, v, bi, timeline_.body(bi).initial,
                 "class=\"initial\" fill=\"none\" stroke=\"" + colour + "\" stroke-dasharray=\"4 3\"", false);
        drawBody(out, v, bi, timeline_.poseAt(bi, 1e300),
                 "class=\"final\" fill=\"" + colour + "\" fill-opacity=\"0.45\" stroke=\"" + colour + "\"",
                 true);
      } else {
        drawBody(out, v, bi, timeline_.poseAt(bi, t),
                 "fill=\"" + colour + "\" fill-opacity=\"0.45\" stroke=\"" + colour + "\"", false);
      }
    }
    for (std::size_t i = 0; i < plan_.actions.size(); ++i) {
      const auto& a = plan_.actions[i];
      if (!overview && static_cast<int>(i) != step) continue;
      for (const auto& m : a.motions) {
        if (m.waypoints.empty()) continue;
        auto it = robot_colour_.find(m.robot);
        const std::string colour = it == robot_colour_.end() ? "#333333" : it->second;
        path(out, v, m.waypoints, colour, overview ? 2.0 : 1.5);
        if (!overview) {
          // The moving body (and what it carries) where the motion ends, dashed.
          const int r = timeline_.bodyIndex(m.robot);
          const std::string style = "fill=\"none\" stroke=\"" + colour + "\" stroke-dasharray=\"2 2\"";
          if (r >= 0) drawBody(out, v, r, toPose(m.waypoints.back()), style, false);
          for (const auto& c : m.carried)
            if (const int o = timeline_.bodyIndex(c); o >= 0)
              drawBody(out, v, o, timeline_.poseAt(o, m.waypoints.back().t), style, false);
        }
      }
      if (overview) numberLabel(out, v, a, static_cast<int>(i));
    }
  }

  void numberLabel(std::ostream& out, const View& v, const PlanAction& a, int i) {
    Pose2 at;
    if (!a.motions.empty() && !a.motions.front().waypoints.empty()) {
      const auto& wps = a.motions.front().waypoints;
      at = poseAt(wps, (wps.front().t + wps.back().t) / 2);
    } else if (int o = timeline_.bodyIndex(a.object); o >= 0) {
      at = timeline_.poseAt(o, a.end);
    } else {
      return;  // purely symbolic actions appear in the action list only
    }
    // Nudge the label up until it does not cover an earlier one.
    double lx = v.px(at.x), ly = v.py(at.y);
    for (int tries = 0; tries < 20; ++tries) {
      bool clear = true;
      for (auto [px, py] : labels_)
        if (std::hypot(px - lx, py - ly) < 17.0) clear = false;
      if (clear) break;
      ly -= 17.0;
    }
    labels_.emplace_back(lx, ly);
    out << "<g class=\"action-label\"><circle cx=\"" << num(lx) << "\" cy=\"" << num(ly)
        << "\" r=\"8\" fill=\"white\" stroke=\"" << actionColour(a) << "\"/><text x=\"" << num(lx)
        << "\" y=\"" << num(ly + 3.5)
        << "\" font-size=\"10\" font-family=\"sans-serif\" text-anchor=\"middle\">" << i + 1
        << "</text></g>\n";
  }

  const PlanFile& plan_;
  const SvgOptions& options_;
  internal::WorldTimeline timeline_;
  std::vector<std::vector<internal::FclShape>> body_shapes_;
  std::map<std::string, std::string> robot_colour_;
  std::map<std::string, std::vector<internal::Rect>> octree_cells_;
  std::vector<std::pair<double, double>> labels_;  // placed action labels (pixels)
};

}  // namespace

std::string renderPlanSvg(const PlanFile& plan, const SvgOptions& options) {
  SvgWriter writer(plan, options);
  return writer.render();
}

Status writePlanSvg(const PlanFile& plan, const std::string& path, const SvgOptions& options) {
  std::ofstream out(path);
  if (!out) return Status(StatusCode::kInvalidArgument, "cannot open '" + path + "' for writing");
  out << renderPlanSvg(plan, options);
  out.close();
  if (!out) return Status(StatusCode::kDataLoss, "writing '" + path + "' failed");
  return Status::ok();
}

}  // namespace asymov::plan
