#pragma once
// Minimal SVG writer for maps and figures in world coordinates (metres, y up). Colours follow
// the paper's figures: FULL edges blue, FREE edges red, the current visibility region yellow,
// landmarks as discs, the roadmap as brown dotted lines.
#include <string>
#include <vector>

#include "shared/geometry/polygon.hpp"

namespace fleetmap::viz {

// How a shape is painted: SVG presentation attributes (colours as SVG colour strings, widths
// in pixels so that line weights do not depend on the map's scale).
struct Style {
  std::string stroke = "black";
  double stroke_width_px = 1.0;
  std::string fill = "none";
  double fill_opacity = 1.0;
  double stroke_opacity = 1.0;
  std::string dash;  // SVG stroke-dasharray, e.g. "2,3"; empty for solid
};

// A number for an SVG attribute: at most 3 decimals, trailing zeros dropped, "-0" as "0",
// locale independent. Throws std::invalid_argument on NaN or infinity.
std::string FormatNumber(double value);
// Text with the five XML special characters (&, <, >, ", ') replaced by entities.
std::string EscapeXml(const std::string& text);

// An SVG canvas that maps the world box `view` (plus a margin) to pixels at `px_per_m`,
// flipping y so that north is up. ToString() gives an SVG 1.1 document (xmlns, width, height,
// viewBox in pixels, white background); shapes with non-finite coordinates throw
// std::invalid_argument, as do a non-positive scale or an empty view.
class SvgDocument {
 public:
  SvgDocument(const geometry::Box2& view, double px_per_m, double margin_m = 1.0);

  void Polygon(const geometry::Polygon& polygon, const Style& style);
  void Ring(const geometry::Ring& ring, const Style& style);
  void Polyline(const std::vector<geometry::Vec2>& points, const Style& style);
  void Segment(const geometry::Segment& segment, const Style& style);
  void Circle(const geometry::Vec2& centre, double radius_m, const Style& style);
  // Text anchored at a world point; size in pixels.
  void Text(const geometry::Vec2& at, const std::string& text, double size_px = 12.0,
            const std::string& colour = "black");
  // Text at a fixed pixel position from the top-left corner (titles, legends).
  void Caption(double x_px, double y_px, const std::string& text, double size_px = 14.0);
  // Shapes at fixed pixel positions from the top-left corner (legend boxes and swatches).
  void RectPx(double x_px, double y_px, double width_px, double height_px, const Style& style);
  void LinePx(double x0_px, double y0_px, double x1_px, double y1_px, const Style& style);
  void CirclePx(double x_px, double y_px, double radius_px, const Style& style);
  // Pixel position of a world point (x right, y down), for tests and overlays.
  geometry::Vec2 ToPixel(const geometry::Vec2& p) const;
  double PxPerM() const { return px_per_m_; }

  std::string ToString() const;
  // Writes the document; throws InputError naming the path when it cannot.
  void Save(const std::string& path) const;
  double WidthPx() const;
  double HeightPx() const;

 private:
  double X(double x) const;
  double Y(double y) const;
  geometry::Box2 view_;
  double px_per_m_;
  double margin_m_;
  void Add(std::string element);
  std::vector<std::string> elements_;
};

}  // namespace fleetmap::viz
