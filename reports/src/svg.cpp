#include "rbso/reports/svg.hpp"

#include "rbso/core/format.hpp"

#include "rbso/core/error.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <locale>
#include <type_traits>
#include <variant>

// The document's user units are world units: x is kept, y is mirrored inside the view
// (y' = view.min.y + view.max.y - y), so the picture has y up while text stays upright (no
// transform). Lengths inside style strings (stroke-width, ...) are therefore world units too;
// unitsPerPixel() converts pixel sizes.

namespace rbso {
namespace {

constexpr double kMarginFraction = 0.025;  // margin on every side, as a fraction of the width

/// Decimals that resolve a thousandth of a pixel.
int decimalsFor(double unitsPerPixel) {
  const double d = std::ceil(-std::log10(unitsPerPixel / 1000.0));
  return static_cast<int>(std::clamp(std::isfinite(d) ? d : 6.0, 0.0, 12.0));
}

std::string fmt(double v, int decimals) { return trimmedFixedText(v, decimals); }

/// A round length (1, 2 or 5 times a power of ten) no longer than `at_most` (> 0).
double roundLength(double atMost) {
  const double p = std::pow(10.0, std::floor(std::log10(atMost)));
  for (double m : {5.0, 2.0, 1.0}) {
    if (m * p <= atMost) return m * p;
  }
  return p;
}

// The style attribute, when there is one.
void addStyle(SvgWriter::Attributes& a, const std::string& style) {
  if (!style.empty()) a.emplace_back("style", style);
}

}  // namespace

std::string xmlEscape(const std::string& raw) {
  const std::string text = toValidUtf8(raw);  // an ill-formed name must not make ill-formed XML
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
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
      case '\'':
        out += "&apos;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

void SvgWriter::start(const std::string& tag, const Attributes& attributes) {
  body_ += '<';
  body_ += tag;
  for (const auto& [key, value] : attributes) body_ += ' ' + key + "=\"" + xmlEscape(value) + '"';
}

SvgWriter& SvgWriter::element(const std::string& tag, const Attributes& attributes) {
  start(tag, attributes);
  body_ += "/>\n";
  return *this;
}

SvgWriter& SvgWriter::element(const std::string& tag, const Attributes& attributes, const std::string& text) {
  start(tag, attributes);
  body_ += '>' + xmlEscape(text) + "</" + tag + ">\n";
  return *this;
}

SvgWriter& SvgWriter::open(const std::string& tag, const Attributes& attributes) {
  start(tag, attributes);
  body_ += ">\n";
  return *this;
}

SvgWriter& SvgWriter::close(const std::string& tag) {
  body_ += "</" + tag + ">\n";
  return *this;
}

SvgWriter& SvgWriter::append(const SvgWriter& other) {
  body_ += other.body_;
  return *this;
}

std::string SvgWriter::document(const Attributes& root, bool xmlDeclaration) const {
  SvgWriter head;
  Attributes attributes{{"xmlns", "http://www.w3.org/2000/svg"}};
  attributes.insert(attributes.end(), root.begin(), root.end());
  head.open("svg", attributes);
  return std::string(xmlDeclaration ? "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n" : "") + head.body() +
         body_ + "</svg>\n";
}

SvgCanvas::SvgCanvas(const Rect& view, double widthPx) : view_(view), widthPx_(widthPx) {
  validate(view);
  if (!std::isfinite(widthPx) || !(widthPx > 0.0)) {
    throw GeometryError("SVG canvas: width must be a finite number of pixels > 0");
  }
  marginPx_ = kMarginFraction * widthPx;
  scale_ = (widthPx - 2.0 * marginPx_) / view.width();
  scale_inv_ = 1.0 / scale_;
  heightPx_ = view.height() * scale_ + 2.0 * marginPx_;
}

double SvgCanvas::x(double wx) const { return wx; }
double SvgCanvas::y(double wy) const { return view_.min.y() + view_.max.y() - wy; }

void SvgCanvas::rect(const Rect& r, const std::string& style) {
  const int d = decimalsFor(scale_inv_);
  SvgWriter::Attributes a{{"x", fmt(x(r.min.x()), d)},
                          {"y", fmt(y(r.max.y()), d)},
                          {"width", fmt(r.width(), d)},
                          {"height", fmt(r.height(), d)}};
  addStyle(a, style);
  out_.element("rect", a);
}

void SvgCanvas::circle(const Vec2& center, double radius, const std::string& style) {
  const int d = decimalsFor(scale_inv_);
  SvgWriter::Attributes a{
      {"cx", fmt(x(center.x()), d)}, {"cy", fmt(y(center.y()), d)}, {"r", fmt(radius, d)}};
  addStyle(a, style);
  out_.element("circle", a);
}

void SvgCanvas::polygon(const std::vector<Vec2>& ring, const std::string& style) {
  if (ring.empty()) return;
  SvgWriter::Attributes a{{"points", points(ring)}};
  addStyle(a, style);
  out_.element("polygon", a);
}

void SvgCanvas::polyline(const std::vector<Vec2>& pts, const std::string& style) {
  if (pts.empty()) return;
  SvgWriter::Attributes a{{"points", points(pts)}};
  addStyle(a, style);
  out_.element("polyline", a);
}

std::string SvgCanvas::points(const std::vector<Vec2>& pts) const {
  const int d = decimalsFor(scale_inv_);
  std::string out;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    out += (i ? " " : "") + fmt(x(pts[i].x()), d) + ',' + fmt(y(pts[i].y()), d);
  }
  return out;
}

void SvgCanvas::line(const Vec2& a, const Vec2& b, const std::string& style) {
  const int d = decimalsFor(scale_inv_);
  SvgWriter::Attributes at{
      {"x1", fmt(x(a.x()), d)}, {"y1", fmt(y(a.y()), d)}, {"x2", fmt(x(b.x()), d)}, {"y2", fmt(y(b.y()), d)}};
  addStyle(at, style);
  out_.element("line", at);
}

void SvgCanvas::text(const Vec2& at, const std::string& content, double sizePx, const std::string& style) {
  const int d = decimalsFor(scale_inv_);
  SvgWriter::Attributes a{{"x", fmt(x(at.x()), d)},
                          {"y", fmt(y(at.y()), d)},
                          {"font-size", fmt(sizePx * scale_inv_, d)},
                          {"font-family", "sans-serif"}};
  addStyle(a, style);
  out_.element("text", a, content);
}

void SvgCanvas::shape(const Shape& s, const std::string& style) {
  std::visit(
      [&](const auto& v) {
        using T = std::decay_t<decltype(v)>;
        if constexpr (std::is_same_v<T, Rect>) {
          rect(v, style);
        } else if constexpr (std::is_same_v<T, Circle>) {
          circle(v.center, v.radius, style);
        } else {
          polygon(v.vertices(), style);
        }
      },
      s);
}

std::string SvgCanvas::str() const {
  const int d = decimalsFor(scale_inv_);
  const double m = marginPx_ * scale_inv_;
  const std::string vx = fmt(view_.min.x() - m, d), vy = fmt(view_.min.y() - m, d);
  const std::string vw = fmt(view_.width() + 2.0 * m, d), vh = fmt(view_.height() + 2.0 * m, d);
  SvgWriter page;
  page.element("rect", {{"x", vx}, {"y", vy}, {"width", vw}, {"height", vh}, {"fill", "white"}});
  return SvgWriter(page).append(out_).document({{"version", "1.1"},
                                                {"width", fmt(widthPx_, 2)},
                                                {"height", fmt(heightPx_, 2)},
                                                {"viewBox", vx + ' ' + vy + ' ' + vw + ' ' + vh}});
}

SvgCanvas worldCanvas(const World& world, const std::string& title) {
  constexpr double kWidthPx = 800.0;
  const Rect& b = world.bounds;
  validate(b);
  // The same pixel size the canvas will use (its width is the bounds' width).
  const double upp = b.width() / (kWidthPx * (1.0 - 2.0 * kMarginFraction));
  const double titleBand = title.empty() ? 0.0 : 30.0 * upp;
  const double scaleBand = 32.0 * upp;
  const Rect view{b.min - Vec2(0.0, scaleBand), b.max + Vec2(0.0, titleBand)};
  SvgCanvas canvas(view, kWidthPx);
  const double px = canvas.unitsPerPixel();
  const int d = decimalsFor(px);
  const auto width = [&](double pixels) { return fmt(pixels * px, d); };

  canvas.rect(b, "fill:none;stroke:#000000;stroke-width:" + width(1.0));
  for (const Shape& s : world.obstacles) canvas.shape(s, "fill:#262626;stroke:none");
  if (!title.empty()) {
    canvas.text(Vec2(b.min.x() + 0.5 * b.width(), b.max.y() + 0.5 * titleBand), title, 16.0,
                "text-anchor:middle;dominant-baseline:middle");
  }

  // Scale bar under the bounds, left-aligned: a round length of at most a quarter of the width.
  const double length = roundLength(0.25 * b.width());
  const double barY = b.min.y() - 0.5 * scaleBand;
  const Vec2 a(b.min.x(), barY), e(b.min.x() + length, barY);
  const std::string barStyle = "stroke:#000000;stroke-width:" + width(2.0) + ";stroke-linecap:butt";
  canvas.line(a, e, barStyle);
  canvas.line(a - Vec2(0.0, 5.0 * px), a + Vec2(0.0, 5.0 * px), barStyle);
  canvas.line(e - Vec2(0.0, 5.0 * px), e + Vec2(0.0, 5.0 * px), barStyle);
  std::ostringstream label;
  label.imbue(std::locale::classic());
  label << length << " units";
  canvas.text(e + Vec2(6.0 * px, 0.0), label.str(), 12.0, "dominant-baseline:middle");
  return canvas;
}

std::string svgLength(const SvgCanvas& canvas, double pixels) {
  return fmt(pixels * canvas.unitsPerPixel(), decimalsFor(canvas.unitsPerPixel()));
}

std::string renderWorldSvg(const World& world, const WorldPictureOptions& options) {
  SvgCanvas canvas = worldCanvas(world, options.title);
  const double px = canvas.unitsPerPixel();
  // Markers stay visible on large maps: at least 2 px radius.
  const double targetR = std::max(options.targetRadius, 2.0 * px);
  const double robotR = std::max(options.robotRadius, 2.0 * px);
  for (const Vec2& t : world.targets) canvas.circle(t, targetR, "fill:#1e9e3a;stroke:none");
  for (const Vec2& r : world.robotStarts) {
    canvas.circle(r, robotR, "fill:none;stroke:#1f5fd0;stroke-width:" + svgLength(canvas, 1.5));
  }
  return canvas.str();
}

}  // namespace rbso
