#include "rbso/reports/run_render.hpp"

#include "rbso/reports/svg.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace rbso {
namespace {

// A distinct colour per robot for its path, cycling through a qualitative palette.
const char* pathColour(int robot) {
  static const char* kPalette[] = {"#1f77b4", "#ff7f0e", "#2ca02c", "#9467bd", "#8c564b",
                                   "#e377c2", "#7f7f7f", "#bcbd22", "#17becf", "#d62728"};
  return kPalette[robot % 10];
}

std::string num(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

}  // namespace

std::string renderSnapshotSvg(const World& world, const RunRecord& record, int robots, int step,
                              double robotRadius) {
  const int recorded = robots > 0 ? static_cast<int>(record.trajectory.size()) / robots : 0;
  step = std::clamp(step, 0, std::max(0, recorded - 1));
  SvgCanvas canvas = worldCanvas(world, "T = " + std::to_string(step));
  const std::string thin = svgLength(canvas, 1.0);
  for (int i = 0; i < robots && recorded > 0; ++i) {
    // Robots drive straight segments: keep only the points where the heading changes (or the robot
    // starts or stops), which draws the same lines with a fraction of the points.
    std::vector<Vec2> path;
    for (int s = 0; s <= step; ++s) {
      const Vec2& p = record.trajectory[static_cast<std::size_t>(s) * robots + i];
      if (path.size() >= 2) {
        const Vec2 a = path[path.size() - 1] - path[path.size() - 2];
        const Vec2 b = p - path.back();
        const bool straightOn =
            std::abs(a.x() * b.y() - a.y() * b.x()) <= 1e-9 * a.norm() * b.norm() && a.dot(b) > 0.0;
        if (straightOn)
          path.back() = p;
        else if (b.squaredNorm() > 0.0)
          path.push_back(p);
        continue;
      }
      if (path.empty() || p != path.back()) path.push_back(p);
    }
    canvas.polyline(
        path, std::string("fill:none;stroke-opacity:0.8;stroke:") + pathColour(i) + ";stroke-width:" + thin);
  }
  const double markR = std::max(robotRadius, 2.0 * canvas.unitsPerPixel());
  for (std::size_t t = 0; t < record.targets.size(); ++t) {
    const bool found =
        std::any_of(record.captures.begin(), record.captures.end(),
                    [&](const CaptureEvent& c) { return c.target == static_cast<int>(t) && c.step <= step; });
    canvas.circle(record.targets[t], markR, found ? "fill:#d62728;stroke:none" : "fill:#1e9e3a;stroke:none");
  }
  for (int i = 0; i < robots && recorded > 0; ++i) {
    canvas.circle(record.trajectory[static_cast<std::size_t>(step) * robots + i], markR,
                  "fill:none;stroke:#000000;stroke-width:" + svgLength(canvas, 1.5));
  }
  // A failed robot (faults) gets a cross over its disc from its failure on.
  for (const FailureEvent& f : record.failures) {
    if (f.step > step) continue;
    const double d = markR * std::sqrt(0.5);
    const std::string style = "stroke:#000000;stroke-width:" + svgLength(canvas, 1.5);
    canvas.line(f.position + Vec2(-d, -d), f.position + Vec2(d, d), style);
    canvas.line(f.position + Vec2(-d, d), f.position + Vec2(d, -d), style);
  }
  return canvas.str();
}

std::string renderIterationSvg(const World& world, const IterationRecord& it,
                               const std::vector<Vec2>& targets, const std::vector<bool>& targetFound,
                               double robotRadius) {
  SvgCanvas canvas =
      worldCanvas(world, "iteration " + std::to_string(it.iteration) + " (step " + std::to_string(it.step) +
                             "): " + std::to_string(it.groups.size()) + " groups");
  const double px = canvas.unitsPerPixel();
  const double markR = std::max(robotRadius, 2.5 * px);
  for (std::size_t t = 0; t < targets.size(); ++t) {
    const bool found = t < targetFound.size() && targetFound[t];
    canvas.circle(targets[t], markR, found ? "fill:#d62728;stroke:none" : "fill:#1e9e3a;stroke:none");
  }
  std::vector<int> groupOf(it.pbest.size(), -1);
  for (std::size_t g = 0; g < it.groups.size(); ++g) {
    for (int robot : it.groups[g]) {
      if (robot >= 0 && robot < static_cast<int>(groupOf.size())) groupOf[robot] = static_cast<int>(g);
    }
  }
  // Assignment lines under everything else.
  for (std::size_t i = 0; i < it.assignment.size() && i < it.positions.size(); ++i) {
    const int goal = it.assignment[i];
    if (goal < 0 || goal >= static_cast<int>(it.goals.size())) continue;
    canvas.line(it.positions[i], it.goals[goal],
                "stroke:#888888;stroke-dasharray:" + svgLength(canvas, 4) + "," + svgLength(canvas, 3) +
                    ";stroke-width:" + svgLength(canvas, 1));
  }
  for (std::size_t i = 0; i < it.positions.size(); ++i) {
    canvas.circle(it.positions[i], markR, "fill:none;stroke:#000000;stroke-width:" + svgLength(canvas, 1));
  }
  for (const Vec2& g : it.goals) {
    const double s = 4.0 * px;
    const std::string style = "stroke:#000000;stroke-width:" + svgLength(canvas, 1.5);
    canvas.line(g - Vec2(s, s), g + Vec2(s, s), style);
    canvas.line(g - Vec2(s, -s), g + Vec2(s, -s), style);
  }
  for (std::size_t i = 0; i < it.pbest.size(); ++i) {
    const int g = groupOf[i];
    canvas.circle(it.pbest[i], 3.0 * px,
                  std::string("stroke:none;fill:") + (g >= 0 ? pathColour(g) : "#000000"));
  }
  for (std::size_t g = 0; g < it.centers.size(); ++g) {
    const int c = it.centers[g];
    if (c < 0 || c >= static_cast<int>(it.pbest.size())) continue;
    canvas.circle(it.pbest[c], 7.0 * px,
                  std::string("fill:none;stroke-width:") + svgLength(canvas, 2) +
                      ";stroke:" + pathColour(static_cast<int>(g)));
  }
  return canvas.str();
}

std::string renderProgressSvg(const RunRecord& record, double dt, const std::string& title) {
  // The chart's own frame: 700 x 350 units for the plot area, axes labelled in data units.
  constexpr double kW = 700.0, kH = 350.0;
  const double tEnd = std::max(1, record.steps) * dt;
  const int total = std::max(1, static_cast<int>(record.targets.size()));
  SvgCanvas canvas(Rect{{-70.0, -60.0}, {kW + 30.0, kH + 40.0}}, 800.0);
  const std::string thin = svgLength(canvas, 1.0);
  auto at = [&](double t, double found) { return Vec2(kW * t / tEnd, kH * found / total); };
  canvas.line({0, 0}, {kW, 0}, "stroke:#000000;stroke-width:" + thin);
  canvas.line({0, 0}, {0, kH}, "stroke:#000000;stroke-width:" + thin);
  for (int k = 0; k <= total; ++k) {
    const Vec2 p = at(0, k);
    canvas.line(p, p + Vec2(kW, 0), "stroke:#dddddd;stroke-width:" + thin);
    canvas.text(p - Vec2(10, 0), std::to_string(k), 11.0, "text-anchor:end;dominant-baseline:middle");
  }
  const int ticks = 5;
  for (int k = 0; k <= ticks; ++k) {
    const double t = tEnd * k / ticks;
    canvas.text(at(t, 0) - Vec2(0, 18), num(std::round(t * 10.0) / 10.0), 11.0, "text-anchor:middle");
  }
  canvas.text({kW / 2, -48}, "simulated time (s)", 12.0, "text-anchor:middle");
  canvas.text({-60, kH + 20}, "targets found", 12.0, "");
  canvas.text({kW / 2, kH + 25}, title, 14.0, "text-anchor:middle");
  std::vector<Vec2> line{at(0, 0)};
  int found = 0;
  for (const CaptureEvent& c : record.captures) {
    line.push_back(at(c.step * dt, found));
    line.push_back(at(c.step * dt, ++found));
  }
  line.push_back(at(tEnd, found));
  canvas.polyline(line, "fill:none;stroke:#d62728;stroke-width:" + svgLength(canvas, 2.0));
  return canvas.str();
}

}  // namespace rbso
