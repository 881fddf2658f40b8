#include "bench_plots.hpp"

#include "rbso/core/format.hpp"
#include "rbso/reports/svg.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <locale>
#include <map>
#include <optional>
#include <sstream>

// Page layout: 720 x 420 px (wider or taller only when a long legend or rotated category labels need
// it): the title block at the top, the plot rectangle, the legend column at its right. Text widths
// are estimated at 0.6 em per character, which is all the margins need.

namespace rbso::experiment {
namespace {

constexpr double kPageWidth = 720.0, kPageHeight = 420.0;
constexpr double kFontSize = 12.0, kTitleSize = 15.0;
constexpr double kLegendRow = 18.0;
constexpr int kMaxIntervals = 7;  // tick intervals per axis, at most
const char* const kFontFamily = "DejaVu Sans, Helvetica, Arial, sans-serif";

// Okabe & Ito's colour-blind-safe palette, ordered by contrast on white (yellow last).
const char* const kPalette[] = {"#0072B2", "#D55E00", "#009E73", "#E69F00",
                                "#CC79A7", "#56B4E9", "#000000", "#F0E442"};
// Past eight configs the colours repeat, so lines change dash pattern too.
const char* const kDashes[] = {"", "7 3", "2 2", "8 3 2 3"};

std::string colourOf(std::size_t i) { return kPalette[i % 8]; }
std::string dashOf(std::size_t i) { return kDashes[(i / 8) % 4]; }

std::string fmt(double v, int decimals) { return fixedText(v, decimals); }

/// A page coordinate: a tenth of a pixel is finer than anyone sees; no trailing ".0".
std::string px(double v) {
  std::string s = fmt(v, 1);
  if (s.size() > 2 && s.compare(s.size() - 2, 2, ".0") == 0) s.resize(s.size() - 2);
  return s;
}

bool startsCodePoint(char c) { return (static_cast<unsigned char>(c) & 0xC0) != 0x80; }

/// Estimated width in px of `text` at font size `size`.
double textWidth(const std::string& text, double size) {
  return 0.6 * size * static_cast<double>(std::count_if(text.begin(), text.end(), startsCodePoint));
}

/// `text` cut to about `width` px by an ellipsis in the middle (config names tend to differ at their
/// ends); for axis labels, the legend has the full name.
std::string fitText(const std::string& text, double width, double size) {
  if (textWidth(text, size) <= width) return text;
  std::vector<std::string> chars;
  for (char c : text) {
    if (startsCodePoint(c)) chars.emplace_back();
    chars.back() += c;
  }
  const std::size_t keep = static_cast<std::size_t>(std::max(2.0, std::floor(width / (0.6 * size)) - 1.0));
  std::string out;
  for (std::size_t i = 0; i < (keep + 1) / 2; ++i) out += chars[i];
  out += "…";
  for (std::size_t i = chars.size() - keep / 2; i < chars.size(); ++i) out += chars[i];
  return out;
}

std::string superscript(int n) {
  static const char* const kDigits[] = {"⁰", "¹", "²", "³", "⁴", "⁵", "⁶", "⁷", "⁸", "⁹"};
  std::string out = n < 0 ? "⁻" : "";
  for (char c : std::to_string(std::abs(n))) out += kDigits[c - '0'];
  return out;
}

std::optional<double> numberAt(const nlohmann::json& object, const std::string& key) {
  const auto it = object.find(key);
  if (it == object.end() || !it->is_number()) return std::nullopt;
  return it->get<double>();
}

/// The runs of each config, in `configs` order; runs of other configs are left out.
std::vector<std::vector<const RunRecord*>> runsByConfig(const std::vector<ConfigInfo>& configs,
                                                        const std::vector<RunRecord>& runs) {
  std::map<std::string, std::size_t> index;
  for (std::size_t i = 0; i < configs.size(); ++i) index.emplace(configs[i].name, i);
  std::vector<std::vector<const RunRecord*>> out(configs.size());
  for (const RunRecord& run : runs) {
    const auto it = index.find(run.config);
    if (it != index.end()) out[it->second].push_back(&run);
  }
  return out;
}

/// An axis: its value range extended to multiples of a 1/2/5 x 10^k tick step, and how labels read.
struct Scale {
  double lo = 0.0, hi = 1.0, step = 1.0;
  int exponent = 0;  // labels show value / 10^exponent; the axis title says so
  int decimals = 0;

  std::vector<double> ticks() const {
    std::vector<double> out;
    const long n = std::lround((hi - lo) / step);
    for (long i = 0; i <= n; ++i) out.push_back(lo + static_cast<double>(i) * step);
    return out;
  }
  std::string label(double v) const { return fmt(v / std::pow(10.0, exponent), decimals); }
  /// "quantity (unit)", with the labels' power of ten in front of the unit.
  std::string title(const std::string& quantity, const std::string& unit) const {
    std::string scale = exponent == 0 ? "" : "×10" + superscript(exponent);
    if (!scale.empty() && !unit.empty()) scale += " ";
    scale += unit;
    return scale.empty() ? quantity : quantity + " (" + scale + ")";
  }
  /// The page coordinate of `v` on an axis drawn from page coordinate `a` (lo) to `b` (hi).
  double map(double v, double a, double b) const { return a + (v - lo) / (hi - lo) * (b - a); }
};

/// The scale over [lo, hi] with the smallest 1/2/5 x 10^k step (at least 1 when `integral`) that
/// needs at most kMaxIntervals intervals; an empty range is widened around its value.
Scale niceScale(double lo, double hi, bool integral) {
  if (!std::isfinite(lo) || !std::isfinite(hi)) lo = 0.0, hi = 1.0;
  if (!(hi > lo)) {
    if (lo == 0.0) {
      hi = 1.0;
    } else {
      const double pad = std::abs(lo) * 0.1;
      lo -= pad;
      hi += pad;
    }
  }
  constexpr double kMantissas[] = {1.0, 2.0, 5.0};
  constexpr double kSlack = 1e-9;  // a bound on a multiple of the step stays on it despite rounding
  const double base = std::pow(10.0, std::floor(std::log10((hi - lo) / kMaxIntervals)));
  Scale s;
  for (int i = 0;; ++i) {
    const double step = base * kMantissas[i % 3] * std::pow(10.0, i / 3);
    if (integral && step < 1.0) continue;
    const double first = std::floor(lo / step + kSlack), last = std::ceil(hi / step - kSlack);
    if (last - first <= kMaxIntervals) {
      s.lo = first * step;
      s.hi = last * step;
      s.step = step;
      break;
    }
  }
  const double largest = std::max(std::abs(s.lo), std::abs(s.hi));
  if (largest >= 1e5 || largest < 1e-2)
    s.exponent = 3 * static_cast<int>(std::floor(std::log10(largest) / 3.0));
  const double shown = s.step / std::pow(10.0, s.exponent);
  s.decimals = std::max(0, -static_cast<int>(std::floor(std::log10(shown) + kSlack)));
  return s;
}

struct LegendEntry {
  std::string label;
  std::string colour;
  std::string dash;
};

/// Page geometry of a chart: the page size and the plot rectangle [x0, x1] x [y0, y1] (y down).
struct Frame {
  double width = kPageWidth, height = kPageHeight;
  double x0 = 0.0, x1 = 0.0, y0 = 0.0, y1 = 0.0;
};

/// The frame with room for the y tick labels, the legend, `xLabels` px of x tick labels below, and
/// `minLeft` px at least left of the plot.
Frame layout(const Scale& y, const std::vector<LegendEntry>& legend, double xLabels, double minLeft = 0.0) {
  double yLabels = 0.0, legendLabels = 0.0;
  for (double t : y.ticks()) yLabels = std::max(yLabels, textWidth(y.label(t), kFontSize));
  for (const LegendEntry& e : legend) legendLabels = std::max(legendLabels, textWidth(e.label, kFontSize));
  Frame f;
  f.x0 = std::max(minLeft, 28.0 + yLabels + 10.0);                // axis title, labels, tick
  const double legendColumn = 20.0 + 30.0 + legendLabels + 16.0;  // gap, swatch, labels, margin
  f.x1 = f.x0 + std::max(360.0, kPageWidth - f.x0 - legendColumn);
  f.width = f.x1 + legendColumn;
  f.y0 = 64.0;
  const double below = 8.0 + xLabels + 32.0;  // tick, labels, axis title
  const double legendHeight = static_cast<double>(legend.size()) * kLegendRow + 8.0;
  f.y1 = f.y0 + std::max(kPageHeight - f.y0 - below, legendHeight);
  f.height = f.y1 + below;
  return f;
}

std::string document(const Frame& f, const std::string& title, const std::string& subtitle,
                     const SvgWriter& body) {
  SvgWriter page;
  page.element("title", {}, title)
      .element("rect", {{"width", "100%"}, {"height", "100%"}, {"fill", "#ffffff"}})
      .element("text", {{"x", "16"}, {"y", "26"}, {"font-size", px(kTitleSize)}, {"font-weight", "bold"}},
               title)
      .element("text", {{"x", "16"}, {"y", "46"}, {"fill", "#555555"}}, subtitle)
      .append(body);
  return page.document({{"width", px(f.width)},
                        {"height", px(f.height)},
                        {"viewBox", "0 0 " + px(f.width) + " " + px(f.height)},
                        {"font-family", kFontFamily},
                        {"font-size", px(kFontSize)}},
                       true);
}

/// A line segment on the page.
void line(SvgWriter& out, const std::string& x1, const std::string& y1, const std::string& x2,
          const std::string& y2, SvgWriter::Attributes more) {
  SvgWriter::Attributes a{{"x1", x1}, {"y1", y1}, {"x2", x2}, {"y2", y2}};
  a.insert(a.end(), more.begin(), more.end());
  out.element("line", a);
}

/// Grid lines, ticks and labels of the y axis, and its title along it.
void yAxis(SvgWriter& out, const Frame& f, const Scale& s, const std::string& title) {
  out.open("g", {{"class", "y-axis"}, {"shape-rendering", "crispEdges"}});
  for (double t : s.ticks()) {
    const std::string y = px(s.map(t, f.y1, f.y0));
    line(out, px(f.x0), y, px(f.x1), y, {{"stroke", "#e6e6e6"}});
    line(out, px(f.x0 - 5), y, px(f.x0), y, {{"stroke", "#000000"}});
  }
  out.close("g");
  double labels = 0.0;
  for (double t : s.ticks()) {
    out.element("text", {{"x", px(f.x0 - 8)}, {"y", px(s.map(t, f.y1, f.y0) + 4)}, {"text-anchor", "end"}},
                s.label(t));
    labels = std::max(labels, textWidth(s.label(t), kFontSize));
  }
  // The title keeps close to the labels when the plot starts further right (see layout's minLeft).
  const std::string x = px(f.x0 - 18 - labels), mid = px((f.y0 + f.y1) / 2);
  out.element(
      "text",
      {{"x", x}, {"y", mid}, {"transform", "rotate(-90 " + x + " " + mid + ")"}, {"text-anchor", "middle"}},
      title);
}

/// Grid lines, ticks and labels of a numeric x axis, and its title below.
void xAxis(SvgWriter& out, const Frame& f, const Scale& s, const std::string& title) {
  out.open("g", {{"class", "x-axis"}, {"shape-rendering", "crispEdges"}});
  for (double t : s.ticks()) {
    const std::string x = px(s.map(t, f.x0, f.x1));
    line(out, x, px(f.y0), x, px(f.y1), {{"stroke", "#e6e6e6"}});
    line(out, x, px(f.y1), x, px(f.y1 + 5), {{"stroke", "#000000"}});
  }
  out.close("g");
  for (double t : s.ticks())
    out.element("text", {{"x", px(s.map(t, f.x0, f.x1))}, {"y", px(f.y1 + 20)}, {"text-anchor", "middle"}},
                s.label(t));
  out.element("text", {{"x", px((f.x0 + f.x1) / 2)}, {"y", px(f.height - 12)}, {"text-anchor", "middle"}},
              title);
}

/// The left and bottom axis lines, drawn over the data.
void axisLines(SvgWriter& out, const Frame& f) {
  out.element("path", {{"d", "M" + px(f.x0) + " " + px(f.y0) + "V" + px(f.y1) + "H" + px(f.x1)},
                       {"fill", "none"},
                       {"stroke", "#000000"},
                       {"shape-rendering", "crispEdges"}});
}

/// The legend column right of the plot; `lines` picks line-and-band swatches over box swatches.
void legend(SvgWriter& out, const Frame& f, const std::vector<LegendEntry>& entries, bool lines) {
  const double x = f.x1 + 20.0;
  out.open("g", {{"class", "legend"}});
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const LegendEntry& e = entries[i];
    const double y = f.y0 + 4.0 + (static_cast<double>(i) + 0.5) * kLegendRow;  // row middle
    if (lines) {
      out.element("rect", {{"x", px(x)},
                           {"y", px(y - 5)},
                           {"width", "24"},
                           {"height", "10"},
                           {"fill", e.colour},
                           {"fill-opacity", "0.2"}});
      SvgWriter::Attributes stroke{{"stroke", e.colour}, {"stroke-width", "2"}};
      if (!e.dash.empty()) stroke.emplace_back("stroke-dasharray", e.dash);
      line(out, px(x), px(y), px(x + 24), px(y), stroke);
    } else {
      out.element("rect", {{"x", px(x + 5)},
                           {"y", px(y - 6)},
                           {"width", "14"},
                           {"height", "12"},
                           {"fill", e.colour},
                           {"fill-opacity", "0.25"},
                           {"stroke", e.colour},
                           {"stroke-width", "1.5"}});
    }
    out.element("text", {{"x", px(x + 30)}, {"y", px(y + 4)}}, e.label);
  }
  out.close("g");
}

/// One config's curve in a line chart: y over x, optionally with a band [lo, hi] under it.
struct Curve {
  std::string label;           // the config, with its run count
  std::vector<double> x, y;    // empty: no runs (a legend entry only)
  std::vector<double> lo, hi;  // the band, same length as x; empty: none
};

std::string lineChart(const std::string& title, const std::string& subtitle, const std::string& xQuantity,
                      const std::string& xUnit, double xMax, const std::string& yQuantity, double yMax,
                      bool integralY, const std::vector<Curve>& curves) {
  const Scale x = niceScale(0.0, xMax, false), y = niceScale(0.0, yMax, integralY);
  std::vector<LegendEntry> entries;
  for (std::size_t i = 0; i < curves.size(); ++i)
    entries.push_back({curves[i].label, colourOf(i), dashOf(i)});
  const Frame f = layout(y, entries, kFontSize);
  SvgWriter body;
  yAxis(body, f, y, y.title(yQuantity, ""));
  xAxis(body, f, x, x.title(xQuantity, xUnit));
  const auto points = [&](const std::vector<double>& xs, const std::vector<double>& ys) {
    std::string out;
    for (std::size_t k = 0; k < xs.size(); ++k)
      out += (k ? " " : "") + px(x.map(xs[k], f.x0, f.x1)) + "," + px(y.map(ys[k], f.y1, f.y0));
    return out;
  };
  // All bands first, so that no band hides another config's line.
  for (std::size_t i = 0; i < curves.size(); ++i) {
    const Curve& c = curves[i];
    if (c.x.empty() || c.lo.empty()) continue;
    // The band's outline: along hi, then back along lo.
    std::vector<double> xs(c.x), ys(c.hi);
    xs.insert(xs.end(), c.x.rbegin(), c.x.rend());
    ys.insert(ys.end(), c.lo.rbegin(), c.lo.rend());
    body.element("polygon", {{"class", "band"},
                             {"points", points(xs, ys)},
                             {"fill", colourOf(i)},
                             {"fill-opacity", "0.2"},
                             {"stroke", "none"}});
  }
  for (std::size_t i = 0; i < curves.size(); ++i) {
    if (curves[i].x.empty()) continue;
    SvgWriter::Attributes a{{"class", "median"},   {"points", points(curves[i].x, curves[i].y)},
                            {"fill", "none"},      {"stroke", colourOf(i)},
                            {"stroke-width", "2"}, {"stroke-linejoin", "round"}};
    if (!dashOf(i).empty()) a.emplace_back("stroke-dasharray", dashOf(i));
    body.element("polyline", a);
  }
  axisLines(body, f);
  legend(body, f, entries, true);
  return document(f, title, subtitle, body);
}

std::string runsNote(int runs) { return runs ? " (n=" + std::to_string(runs) + ")" : " (no runs)"; }

std::string progressChart(const std::string& scenario, const std::vector<ProgressSeries>& series,
                          double targets) {
  const double horizon = series.empty() || series[0].time.empty() ? 0.0 : series[0].time.back();
  std::vector<Curve> curves;
  for (const ProgressSeries& s : series) {
    Curve c{s.config + runsNote(s.runs), {}, {}, {}, {}};
    if (s.runs > 0) c = {c.label, s.time, s.median, s.q1, s.q3};
    curves.push_back(std::move(c));
  }
  return lineChart(
      scenario + ": targets found over simulated time",
      "Median (line) and interquartile range (band) over runs; a run that ended keeps its final count",
      "simulated time", "s", horizon, "targets found", targets, true, curves);
}

/// One config's place in a box plot.
struct BoxSlot {
  BoxStats stats;
  LegendEntry legend;
  std::string emptyNote;  // shown in the slot when stats.count == 0
};

std::string boxChart(const std::string& title, const std::string& subtitle, const std::string& quantity,
                     const std::string& unit, const std::vector<BoxSlot>& slots) {
  double lo = 0.0, hi = 0.0;
  bool any = false;
  for (const BoxSlot& s : slots) {
    if (s.stats.count == 0) continue;
    lo = any ? std::min(lo, s.stats.min) : s.stats.min;
    hi = any ? std::max(hi, s.stats.max) : s.stats.max;
    any = true;
  }
  const double pad = 0.05 * (hi - lo);
  // A non-negative quantity keeps a non-negative axis.
  const Scale y = niceScale(lo >= 0.0 ? std::max(0.0, lo - pad) : lo - pad, hi + pad, false);
  std::vector<LegendEntry> entries;
  for (const BoxSlot& s : slots) entries.push_back(s.legend);

  // Category labels rotate when the widest does not fit its slot.
  constexpr double kMaxLabel = 150.0, kSin = 0.574, kCos = 0.819;  // labels at 35 degrees
  Frame f = layout(y, entries, kFontSize);
  const auto slotWidth = [&] {
    return (f.x1 - f.x0) / static_cast<double>(std::max<std::size_t>(1, slots.size()));
  };
  std::vector<std::string> labels;
  double widest = 0.0;
  for (const BoxSlot& s : slots) {
    labels.push_back(fitText(s.stats.config, kMaxLabel, kFontSize));
    widest = std::max(widest, textWidth(labels.back(), kFontSize));
  }
  const bool rotate = widest > slotWidth() - 4.0;
  // Rotated labels hang down to the left of their slot: the first one has to stay on the page.
  if (rotate)
    f = layout(y, entries, widest * kSin + kFontSize * kCos, 8.0 + textWidth(labels[0], kFontSize) * kCos);
  const double slot = slotWidth();

  SvgWriter body;
  yAxis(body, f, y, y.title(quantity, unit));
  for (std::size_t i = 0; i < slots.size(); ++i) {
    const BoxStats& b = slots[i].stats;
    const double cx = f.x0 + (static_cast<double>(i) + 0.5) * slot;
    const std::string& label = labels[i];
    line(body, px(cx), px(f.y1), px(cx), px(f.y1 + 5), {{"stroke", "#000000"}});
    if (rotate) {
      body.element("text",
                   {{"x", px(cx)},
                    {"y", px(f.y1 + 16)},
                    {"transform", "rotate(-35 " + px(cx) + " " + px(f.y1 + 16) + ")"},
                    {"text-anchor", "end"}},
                   label);
    } else {
      body.element("text", {{"x", px(cx)}, {"y", px(f.y1 + 20)}, {"text-anchor", "middle"}}, label);
    }
    if (b.count == 0) {
      body.element("text",
                   {{"class", "no-data"},
                    {"x", px(cx)},
                    {"y", px((f.y0 + f.y1) / 2)},
                    {"text-anchor", "middle"},
                    {"fill", "#777777"}},
                   slots[i].emptyNote);
      continue;
    }
    const std::string colour = slots[i].legend.colour;
    const double w = std::min(56.0, 0.5 * slot);
    const auto at = [&](double v) { return px(y.map(v, f.y1, f.y0)); };
    const auto hline = [&](double v, double halfWidth, double width) {
      line(body, px(cx - halfWidth), at(v), px(cx + halfWidth), at(v),
           {{"stroke", colour}, {"stroke-width", px(width)}});
    };
    body.open("g", {{"class", "box"}});
    line(body, px(cx), at(b.whiskerLo), px(cx), at(b.whiskerHi),
         {{"stroke", colour}, {"stroke-width", "1.5"}});
    hline(b.whiskerLo, w / 4, 1.5);
    hline(b.whiskerHi, w / 4, 1.5);
    // A white box under the tinted one keeps grid lines out of it.
    const SvgWriter::Attributes box{{"x", px(cx - w / 2)},
                                    {"y", at(b.q3)},
                                    {"width", px(w)},
                                    {"height", px(y.map(b.q1, f.y1, f.y0) - y.map(b.q3, f.y1, f.y0))}};
    SvgWriter::Attributes white = box, tinted = box;
    white.emplace_back("fill", "#ffffff");
    tinted.insert(tinted.end(),
                  {{"fill", colour}, {"fill-opacity", "0.25"}, {"stroke", colour}, {"stroke-width", "1.5"}});
    body.element("rect", white).element("rect", tinted);
    hline(b.median, w / 2, 2.5);
    for (double v : b.outliers)
      body.element("circle", {{"cx", px(cx)},
                              {"cy", at(v)},
                              {"r", "3"},
                              {"fill", "#ffffff"},
                              {"stroke", colour},
                              {"stroke-width", "1.5"}});
    body.close("g");
  }
  body.element("text", {{"x", px((f.x0 + f.x1) / 2)}, {"y", px(f.height - 12)}, {"text-anchor", "middle"}},
               "config");
  axisLines(body, f);
  legend(body, f, entries, false);
  return document(f, title, subtitle, body);
}

BoxStats boxOf(const std::string& config, std::vector<double> values) {
  BoxStats b;
  b.config = config;
  b.count = static_cast<int>(values.size());
  if (values.empty()) return b;
  std::sort(values.begin(), values.end());
  b.min = values.front();
  b.max = values.back();
  b.q1 = quantile(values, 0.25);
  b.median = quantile(values, 0.5);
  b.q3 = quantile(values, 0.75);
  const double lowFence = b.q1 - 1.5 * (b.q3 - b.q1), highFence = b.q3 + 1.5 * (b.q3 - b.q1);
  // The whiskers reach the extreme values inside the fences, but never into the box (as matplotlib):
  // with interpolated quartiles the nearest such value can lie past a quartile.
  b.whiskerLo = std::min(b.q1, *std::lower_bound(values.begin(), values.end(), lowFence));
  b.whiskerHi = std::max(b.q3, *(std::upper_bound(values.begin(), values.end(), highFence) - 1));
  for (double v : values)
    if (v < lowFence || v > highFence) b.outliers.push_back(v);
  return b;
}

}  // namespace

std::vector<ProgressSeries> progressSeries(const std::vector<ConfigInfo>& configs,
                                           const std::vector<RunRecord>& runs, int samples) {
  samples = std::max(samples, 2);
  const auto byConfig = runsByConfig(configs, runs);
  std::vector<std::vector<std::vector<double>>> captures(configs.size());
  double horizon = 0.0;
  bool any = false;
  for (std::size_t c = 0; c < configs.size(); ++c) {
    for (const RunRecord* run : byConfig[c]) {
      captures[c].push_back(captureTimes(*run));
      const double last = captures[c].back().empty() ? 0.0 : captures[c].back().back();
      horizon = std::max({horizon, last, numberAt(run->results, "simulated_time_s").value_or(0.0)});
      any = true;
    }
  }
  std::vector<double> grid;
  if (any)
    for (int i = 0; i < samples; ++i) grid.push_back(horizon * i / (samples - 1));
  // A capture on a grid time counts there despite rounding in step x dt.
  const double slack = 1e-9 * std::max(1.0, horizon);

  std::vector<ProgressSeries> out;
  for (std::size_t c = 0; c < configs.size(); ++c) {
    ProgressSeries s;
    s.config = configs[c].name;
    s.time = grid;
    s.runs = static_cast<int>(byConfig[c].size());
    if (s.runs > 0) {
      for (double t : grid) {
        std::vector<double> found;
        for (const auto& times : captures[c]) found.push_back(targetsFoundBy(times, t + slack));
        s.q1.push_back(quantile(found, 0.25));
        s.median.push_back(quantile(found, 0.5));
        s.q3.push_back(quantile(found, 0.75));
      }
    }
    out.push_back(std::move(s));
  }
  return out;
}

std::vector<RuntimeDistribution> runtimeDistributions(const std::vector<ConfigInfo>& configs,
                                                      const std::vector<RunRecord>& runs) {
  std::vector<RuntimeDistribution> out;
  const auto byConfig = runsByConfig(configs, runs);
  for (std::size_t i = 0; i < configs.size(); ++i) {
    RuntimeDistribution d;
    d.config = configs[i].name;
    std::vector<double> found;
    for (const RunRecord* r : byConfig[i]) {
      ++d.runs;
      d.budget = std::max(d.budget, r->results.at("config").at("mission").at("max_steps").get<double>());
      if (const auto s = numberAt(r->results, "steps_to_all")) found.push_back(*s);
    }
    std::sort(found.begin(), found.end());
    // A step function: 0 until the first success, then up by 1/runs at each.
    d.steps.push_back(0.0);
    d.fraction.push_back(0.0);
    for (std::size_t k = 0; k < found.size(); ++k) {
      d.steps.push_back(found[k]);
      d.fraction.push_back(static_cast<double>(k) / std::max(1, d.runs));
      d.steps.push_back(found[k]);
      d.fraction.push_back(static_cast<double>(k + 1) / std::max(1, d.runs));
    }
    out.push_back(std::move(d));
  }
  return out;
}

std::vector<BoxStats> boxStats(const std::vector<ConfigInfo>& configs, const std::vector<RunRecord>& runs,
                               const std::string& field) {
  const auto byConfig = runsByConfig(configs, runs);
  std::vector<BoxStats> out;
  for (std::size_t c = 0; c < configs.size(); ++c) {
    std::vector<double> values;
    for (const RunRecord* run : byConfig[c])
      if (const auto v = numberAt(run->results, field)) values.push_back(*v);
    out.push_back(boxOf(configs[c].name, std::move(values)));
  }
  return out;
}

std::vector<PlotFile> benchPlots(const std::string& scenario, const std::vector<ConfigInfo>& configs,
                                 const std::vector<RunRecord>& runs) {
  std::vector<RunRecord> mine;
  double targets = 0.0;
  for (const RunRecord& run : runs) {
    if (run.scenario != scenario) continue;
    mine.push_back(run);
    // targets_found stands in for a record without targets_total.
    targets = std::max({targets, numberAt(run.results, "targets_total").value_or(0.0),
                        numberAt(run.results, "targets_found").value_or(0.0)});
  }
  const std::vector<ProgressSeries> series = progressSeries(configs, mine);
  std::vector<PlotFile> files;
  files.push_back({scenario + "-targets-over-time.svg", progressChart(scenario, series, targets)});
  const auto slotsOf = [&](const std::vector<BoxStats>& stats, bool ofAll) {
    std::vector<BoxSlot> slots;
    for (std::size_t i = 0; i < stats.size(); ++i) {
      const int total = series[i].runs;
      std::string note = " (n=" + std::to_string(stats[i].count) + ")";
      if (ofAll) note = " (" + std::to_string(stats[i].count) + " of " + std::to_string(total) + ")";
      if (total == 0) note = " (no runs)";
      const std::string empty = total == 0 ? "no runs" : ofAll ? "none found all" : "no data";
      slots.push_back({stats[i], {configs[i].name + note, colourOf(i), dashOf(i)}, empty});
    }
    return slots;
  };
  const char* const kBoxKey = "whiskers 1.5 IQR, dots outliers";

  const std::vector<BoxStats> steps = boxStats(configs, mine, "steps_to_all");
  int found = 0, total = 0;
  for (std::size_t i = 0; i < steps.size(); ++i) {
    found += steps[i].count;
    total += series[i].runs;
  }
  files.push_back({scenario + "-steps-to-all.svg",
                   boxChart(scenario + ": steps until all targets found",
                            "Only the runs that found all targets: " + std::to_string(found) + " of " +
                                std::to_string(total) + " · " + kBoxKey,
                            "steps to find all targets", "", slotsOf(steps, true))});
  files.push_back(
      {scenario + "-path-length.svg",
       boxChart(scenario + ": total path length",
                std::string("Distance travelled by all robots in a run · ") + kBoxKey, "total path length",
                "world units", slotsOf(boxStats(configs, mine, "path_length_total"), false))});
  {
    // The empirical run-time distribution (COCO's ECDF of the running time to the goal).
    const std::vector<RuntimeDistribution> rtd = runtimeDistributions(configs, mine);
    double budget = 0.0;
    for (const RuntimeDistribution& d : rtd) budget = std::max(budget, d.budget);
    std::vector<Curve> curves;
    for (const RuntimeDistribution& d : rtd) {
      Curve c{d.config + runsNote(d.runs), {}, {}, {}, {}};
      if (d.runs > 0) {
        c.x = d.steps;
        c.y = d.fraction;
        c.x.push_back(budget);  // flat to the end of the budget
        c.y.push_back(d.fraction.back());
      }
      curves.push_back(std::move(c));
    }
    files.push_back({scenario + "-runtime-distribution.svg",
                     lineChart(scenario + ": runs that found all targets by step t",
                               "Empirical run-time distribution over each config's runs (a run that missed a "
                               "target never counts)",
                               "step t", "", budget, "fraction of runs", 1.0, false, curves)});
  }

  return files;
}

}  // namespace rbso::experiment
