#pragma once
/// @file
/// A minimal SVG canvas in world coordinates (y up; the canvas flips it), and the picture of a
/// world that `rbso map render` and `rbso run --render` start from.

#include "rbso/core/world.hpp"

#include <string>
#include <utility>
#include <vector>

namespace rbso {

/// The one SVG writer under rbso's pictures: elements with their attributes in the order given,
/// attribute values and text XML-escaped. Numbers come formatted by the caller (each drawing picks
/// its precision). SvgCanvas (world coordinates: run pictures, maps) and the bench charts (page
/// pixels) both write through it.
class SvgWriter {
 public:
  using Attributes = std::vector<std::pair<std::string, std::string>>;
  /// <tag a="v" .../>
  SvgWriter& element(const std::string& tag, const Attributes& attributes);
  /// <tag a="v" ...>text</tag>
  SvgWriter& element(const std::string& tag, const Attributes& attributes, const std::string& text);
  /// <tag a="v" ...> (close it with close())
  SvgWriter& open(const std::string& tag, const Attributes& attributes = {});
  /// </tag>
  SvgWriter& close(const std::string& tag);
  /// Another writer's elements, after these.
  SvgWriter& append(const SvgWriter& other);
  /// What was written so far.
  const std::string& body() const { return body_; }
  /// A whole document: an XML declaration when asked, <svg xmlns=... root...>, the body, </svg>.
  std::string document(const Attributes& root, bool xmlDeclaration = false) const;

 private:
  void start(const std::string& tag, const Attributes& attributes);
  std::string body_;
};

/// An SVG document whose drawing calls take world coordinates. Sizes given to the calls are in
/// world units unless named `px` (pixels on the page, independent of zoom).
class SvgCanvas {
 public:
  /// @param view the world rectangle shown; @param widthPx the picture's width in pixels (height
  /// follows the aspect ratio); a small margin is added around `view`.
  SvgCanvas(const Rect& view, double widthPx = 800.0);

  void rect(const Rect& r, const std::string& style);
  void circle(const Vec2& center, double radius, const std::string& style);
  void polygon(const std::vector<Vec2>& ring, const std::string& style);
  void polyline(const std::vector<Vec2>& points, const std::string& style);
  void line(const Vec2& a, const Vec2& b, const std::string& style);
  /// Text anchored at a world point, font size in pixels.
  void text(const Vec2& at, const std::string& content, double sizePx, const std::string& style = "");
  /// Draws any obstacle shape.
  void shape(const Shape& shape, const std::string& style);
  /// World units per pixel, for styles that want fixed-pixel strokes.
  double unitsPerPixel() const { return scale_inv_; }

  /// The complete document.
  std::string str() const;

 private:
  double x(double wx) const;
  double y(double wy) const;
  std::string points(const std::vector<Vec2>& pts) const;  // "x,y x,y ..." on the page
  Rect view_;
  double widthPx_, heightPx_, scale_, scale_inv_, marginPx_;
  SvgWriter out_;
};

/// `text` with & < > " ' as XML entities (safe in element text and in attribute values).
std::string xmlEscape(const std::string& text);

/// What to draw on top of a world's obstacles.
struct WorldPictureOptions {
  double robotRadius = 5.0;   ///< radius of the robot-start circles, units
  double targetRadius = 5.0;  ///< radius of target dots, units
  std::string title;          ///< shown at the top when not empty
};

/// A canvas showing the world's bounds, obstacles (dark grey), a title (when not empty) and a
/// scale bar, 800 px wide, ready for more drawing on top.
SvgCanvas worldCanvas(const World& world, const std::string& title);

/// `pixels` on the canvas's page as a length in its (world) units, formatted for a style string.
std::string svgLength(const SvgCanvas& canvas, double pixels);

/// The world as an SVG: bounds, obstacles (black), targets (green dots), robot starts (hollow
/// circles), with a title and a scale bar.
std::string renderWorldSvg(const World& world, const WorldPictureOptions& options = {});

}  // namespace rbso
