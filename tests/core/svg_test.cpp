#include "rbso/reports/svg.hpp"

#include "rbso/core/error.hpp"
#include "rbso/core/format.hpp"

#include <gtest/gtest.h>

#include <regex>
#include <string>

namespace rbso {
namespace {

int countOf(const std::string& haystack, const std::string& needle) {
  int n = 0;
  for (std::size_t at = haystack.find(needle); at != std::string::npos;
       at = haystack.find(needle, at + needle.size())) {
    ++n;
  }
  return n;
}

/// The numeric value of attribute `name` of the first element that starts with `elementStart`.
double attribute(const std::string& svg, const std::string& elementStart, const std::string& name) {
  const std::size_t at = svg.find(elementStart);
  EXPECT_NE(at, std::string::npos) << elementStart;
  if (at == std::string::npos) return 0.0;
  const std::string element = svg.substr(at, svg.find('>', at) - at);
  std::smatch m;
  const std::regex re(" " + name + "=\"([-0-9.e+]+)\"");
  EXPECT_TRUE(std::regex_search(element, m, re)) << name << " in " << element;
  return m.empty() ? 0.0 : std::stod(m[1].str());
}

World sampleWorld() {
  World w;
  w.name = "sample";
  w.bounds = Rect{{0.0, 0.0}, {400.0, 200.0}};
  w.obstacles.push_back(Rect{{20.0, 20.0}, {60.0, 80.0}});
  w.obstacles.push_back(Rect{{100.0, 120.0}, {160.0, 180.0}});
  w.obstacles.push_back(Circle{{300.0, 100.0}, 25.0});
  w.obstacles.push_back(Polygon({{200, 20}, {260, 20}, {260, 80}, {240, 80}, {240, 40}, {200, 40}}));
  w.targets = {Vec2(80.0, 150.0), Vec2(350.0, 30.0), Vec2(370.0, 170.0)};
  w.robotStarts = {Vec2(10.0, 190.0), Vec2(30.0, 190.0)};
  return w;
}

// The one writer under SvgCanvas and the bench charts: attributes in order, values and text escaped.
TEST(SvgWriter, WritesElementsInOrderAndEscapesEverything) {
  SvgWriter w;
  w.open("g", {{"class", "a&b"}})
      .element("line", {{"x1", "1"}, {"y1", "2"}, {"stroke", "\"red\""}})
      .element("text", {{"x", "3"}}, "a < b & 'c'")
      .close("g");
  EXPECT_EQ(w.body(),
            "<g class=\"a&amp;b\">\n<line x1=\"1\" y1=\"2\" stroke=\"&quot;red&quot;\"/>\n"
            "<text x=\"3\">a &lt; b &amp; &apos;c&apos;</text>\n</g>\n");
  SvgWriter outer;
  outer.element("rect", {{"width", "1"}}).append(w);
  const std::string doc = outer.document({{"width", "10"}}, true);
  EXPECT_EQ(doc.rfind("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" "
                      "width=\"10\">\n"
                      "<rect width=\"1\"/>\n<g ",
                      0),
            0u)
      << doc;
  EXPECT_EQ(doc.substr(doc.size() - 12), "</g>\n</svg>\n");
  EXPECT_EQ(SvgWriter().document({}).rfind("<svg xmlns=", 0), 0u);
}

TEST(SvgCanvas, DocumentHasSizeViewBoxAndNamespace) {
  SvgCanvas canvas(Rect{{0.0, 0.0}, {100.0, 50.0}}, 400.0);
  const std::string svg = canvas.str();
  EXPECT_EQ(svg.rfind("<svg", 0), 0u) << svg.substr(0, 80);
  EXPECT_NE(svg.find("xmlns=\"http://www.w3.org/2000/svg\""), std::string::npos);
  EXPECT_NE(svg.find("viewBox=\""), std::string::npos);
  EXPECT_DOUBLE_EQ(attribute(svg, "<svg", "width"), 400.0);
  // Height follows the aspect ratio of the view plus the same margin on each side.
  const double h = attribute(svg, "<svg", "height");
  EXPECT_GT(h, 400.0 * 0.5 * 0.9);
  EXPECT_LT(h, 400.0 * 0.5 + 0.2 * 400.0);
  EXPECT_NE(svg.find("fill=\"white\""), std::string::npos);  // background
  EXPECT_EQ(svg.substr(svg.size() - 7), "</svg>\n");
  EXPECT_GT(canvas.unitsPerPixel(), 100.0 / 400.0);  // the margin takes some pixels
  EXPECT_LT(canvas.unitsPerPixel(), 100.0 / 400.0 * 1.2);
}

TEST(SvgCanvas, FlipsYSoLargerWorldYIsHigherOnThePage) {
  SvgCanvas canvas(Rect{{0.0, 0.0}, {100.0, 100.0}});
  canvas.circle(Vec2(10.0, 90.0), 2.0, "fill:red");   // high in the world
  canvas.circle(Vec2(10.0, 10.0), 2.0, "fill:blue");  // low in the world
  const std::string svg = canvas.str();
  const std::size_t red = svg.find("fill:red"), blue = svg.find("fill:blue");
  ASSERT_NE(red, std::string::npos);
  ASSERT_NE(blue, std::string::npos);
  const double yRed = attribute(svg.substr(svg.rfind("<circle", red)), "<circle", "cy");
  const double yBlue = attribute(svg.substr(svg.rfind("<circle", blue)), "<circle", "cy");
  EXPECT_LT(yRed, yBlue);
  EXPECT_DOUBLE_EQ(yBlue - yRed, 80.0);  // world units are kept, only mirrored

  // A rectangle's SVG y is the top edge: the one of its larger world y.
  SvgCanvas c2(Rect{{0.0, 0.0}, {100.0, 100.0}});
  c2.rect(Rect{{10.0, 70.0}, {30.0, 90.0}}, "");
  const std::string s2 = c2.str();
  const std::size_t body = s2.find("<rect", s2.find("<rect") + 1);  // skip the background
  ASSERT_NE(body, std::string::npos);
  EXPECT_DOUBLE_EQ(attribute(s2.substr(body), "<rect", "y"), 10.0);
  EXPECT_DOUBLE_EQ(attribute(s2.substr(body), "<rect", "height"), 20.0);
}

TEST(SvgCanvas, EscapesTextAndStyle) {
  SvgCanvas canvas(Rect{{0.0, 0.0}, {10.0, 10.0}});
  canvas.text(Vec2(1.0, 1.0), "a < b && c > \"d\"", 12.0, "fill:\"x\"");
  const std::string svg = canvas.str();
  EXPECT_NE(svg.find("a &lt; b &amp;&amp; c &gt; &quot;d&quot;"), std::string::npos) << svg;
  EXPECT_NE(svg.find("style=\"fill:&quot;x&quot;\""), std::string::npos) << svg;
  EXPECT_EQ(svg.find("a < b"), std::string::npos);
}

TEST(SvgCanvas, KeepsSubUnitPrecision) {
  SvgCanvas canvas(Rect{{0.0, 0.0}, {1000.0, 1000.0}});
  canvas.line(Vec2(0.125, 3.5), Vec2(999.875, 1000.0), "stroke:black");
  const std::string svg = canvas.str();
  EXPECT_NE(svg.find("x1=\"0.125\""), std::string::npos) << svg;
  EXPECT_NE(svg.find("y1=\"996.5\""), std::string::npos) << svg;
  EXPECT_NE(svg.find("x2=\"999.875\""), std::string::npos) << svg;
}

TEST(SvgCanvas, RejectsEmptyViewAndBadWidth) {
  EXPECT_THROW(SvgCanvas(Rect{{0.0, 0.0}, {0.0, 10.0}}), GeometryError);
  EXPECT_THROW(SvgCanvas(Rect{{0.0, 0.0}, {10.0, 10.0}}, 0.0), GeometryError);
}

TEST(RenderWorldSvg, DrawsEveryObstacleTargetAndRobot) {
  const World w = sampleWorld();
  const std::string svg = renderWorldSvg(w);
  EXPECT_EQ(svg.rfind("<svg", 0), 0u);
  // Rects: background + bounds outline + 2 obstacles.
  EXPECT_EQ(countOf(svg, "<rect"), 4);
  EXPECT_EQ(countOf(svg, "<polygon"), 1);
  // Circles: 1 obstacle + 3 targets + 2 robot starts.
  EXPECT_EQ(countOf(svg, "<circle"), 6);
  // Obstacles are filled dark, targets solid, robots hollow.
  EXPECT_EQ(countOf(svg, "fill:#262626"), 4);
  EXPECT_EQ(countOf(svg, "fill:#1e9e3a"), 3);
  EXPECT_EQ(countOf(svg, "fill:none;stroke:#1f5fd0"), 2);
  // A scale bar with a round length: a quarter of 400 is 100.
  EXPECT_NE(svg.find(">100 units</text>"), std::string::npos) << svg;
  EXPECT_EQ(countOf(svg, "</svg>"), 1);
}

TEST(RenderWorldSvg, TitleIsEscapedAndOptional) {
  World w = sampleWorld();
  WorldPictureOptions options;
  options.title = "R&D <floor 2>";
  const std::string withTitle = renderWorldSvg(w, options);
  EXPECT_NE(withTitle.find(">R&amp;D &lt;floor 2&gt;</text>"), std::string::npos);
  const std::string without = renderWorldSvg(w);
  EXPECT_EQ(countOf(without, "<text"), 1);  // the scale label only
  EXPECT_EQ(countOf(withTitle, "<text"), 2);
}

TEST(RenderWorldSvg, RoundScaleBarOnOddSizes) {
  World w;
  w.bounds = Rect{{0.0, 0.0}, {37.0, 20.0}};  // a quarter is 9.25 -> 5
  EXPECT_NE(renderWorldSvg(w).find(">5 units</text>"), std::string::npos);
  w.bounds = Rect{{0.0, 0.0}, {1000.0, 1000.0}};  // 250 -> 200
  EXPECT_NE(renderWorldSvg(w).find(">200 units</text>"), std::string::npos);
}

TEST(RenderWorldSvg, HigherTargetIsHigherOnThePage) {
  World w;
  w.bounds = Rect{{0.0, 0.0}, {100.0, 100.0}};
  w.targets = {Vec2(50.0, 90.0), Vec2(50.0, 10.0)};
  const std::string svg = renderWorldSvg(w);
  const std::size_t first = svg.find("<circle");
  const std::size_t second = svg.find("<circle", first + 1);
  ASSERT_NE(second, std::string::npos);
  EXPECT_LT(attribute(svg.substr(first), "<circle", "cy"), attribute(svg.substr(second), "<circle", "cy"));
}

}  // namespace
}  // namespace rbso

namespace rbso {
namespace {

// RFC 3629: overlong forms, surrogates, code points past U+10FFFF and cut sequences are not UTF-8.
TEST(Utf8, WellFormedOnlyAndRepairByteByByte) {
  EXPECT_TRUE(isValidUtf8(""));
  EXPECT_TRUE(isValidUtf8("plain ascii"));
  EXPECT_TRUE(
      isValidUtf8("\xC3\xA9t\xC3\xA9 \xE2\x82\xAC \xF0\x9F\x98\x80 \xF4\x8F\xBF\xBF"));  // é € 😀 U+10FFFF
  for (const char* bad : {"\xff", "\xC0\xAF", "\xE0\x80\xAF", "\xED\xA0\x80", "\xF4\x90\x80\x80", "\xC3",
                          "\xE2\x82", "a\x80", "\xF8\x88\x80\x80\x80"}) {
    EXPECT_FALSE(isValidUtf8(bad)) << bad;
    EXPECT_TRUE(isValidUtf8(toValidUtf8(bad)));
  }
  EXPECT_EQ(toValidUtf8("a\xffz"), "a\xEF\xBF\xBDz");
  EXPECT_EQ(toValidUtf8("\xC3\xA9"), "\xC3\xA9");
  EXPECT_EQ(toValidUtf8("\xE2\x82"), "\xEF\xBF\xBD\xEF\xBF\xBD");  // each stray byte replaced
  EXPECT_EQ(xmlEscape("a\xff<"), "a\xEF\xBF\xBD&lt;");
}

}  // namespace
}  // namespace rbso
