#include "shared/viz/svg.hpp"

#include <charconv>
#include <cmath>
#include <fstream>
#include <stdexcept>
#include <utility>

#include "shared/common/errors.hpp"

namespace fleetmap::viz {
namespace {

void RequireFinite(const geometry::Vec2& p) {
  if (!std::isfinite(p.x()) || !std::isfinite(p.y()))
    throw std::invalid_argument("SvgDocument: non-finite coordinate");
}

std::string Attr(const char* name, const std::string& value) {
  return std::string(" ") + name + "=\"" + EscapeXml(value) + "\"";
}

std::string Attr(const char* name, double value) {
  return std::string(" ") + name + "=\"" + FormatNumber(value) + "\"";
}

std::string StyleAttrs(const Style& style) {
  std::string out = Attr("stroke", style.stroke.empty() ? "none" : style.stroke);
  if (style.stroke != "none") {
    out += Attr("stroke-width", style.stroke_width_px);
    if (style.stroke_opacity < 1.0) out += Attr("stroke-opacity", style.stroke_opacity);
    if (!style.dash.empty()) out += Attr("stroke-dasharray", style.dash);
    out += " stroke-linecap=\"round\" stroke-linejoin=\"round\"";
  }
  out += Attr("fill", style.fill.empty() ? "none" : style.fill);
  if (style.fill_opacity < 1.0) out += Attr("fill-opacity", style.fill_opacity);
  return out;
}

}  // namespace

std::string FormatNumber(double value) {
  if (!std::isfinite(value)) throw std::invalid_argument("FormatNumber: non-finite value");
  char buf[64];
  const auto res = std::to_chars(buf, buf + sizeof(buf), value, std::chars_format::fixed, 3);
  if (res.ec != std::errc()) throw std::invalid_argument("FormatNumber: value out of range");
  std::string s(buf, res.ptr);
  const auto dot = s.find('.');
  if (dot != std::string::npos) {
    while (s.back() == '0') s.pop_back();
    if (s.back() == '.') s.pop_back();
  }
  if (s == "-0") s = "0";
  return s;
}

std::string EscapeXml(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default: out += c;
    }
  }
  return out;
}

SvgDocument::SvgDocument(const geometry::Box2& view, double px_per_m, double margin_m)
    : view_(view), px_per_m_(px_per_m), margin_m_(margin_m) {
  if (!(std::isfinite(px_per_m) && px_per_m > 0.0))
    throw std::invalid_argument("SvgDocument: px_per_m must be positive and finite");
  if (!(std::isfinite(margin_m) && margin_m >= 0.0))
    throw std::invalid_argument("SvgDocument: margin_m must be >= 0 and finite");
  if (view.IsEmpty()) throw std::invalid_argument("SvgDocument: empty view box");
  RequireFinite(view.min);
  RequireFinite(view.max);
  if (!(WidthPx() > 0.0 && HeightPx() > 0.0))
    throw std::invalid_argument("SvgDocument: view box has zero size");
}

double SvgDocument::X(double x) const { return (x - view_.min.x() + margin_m_) * px_per_m_; }
double SvgDocument::Y(double y) const { return (view_.max.y() + margin_m_ - y) * px_per_m_; }
double SvgDocument::WidthPx() const { return (view_.Width() + 2.0 * margin_m_) * px_per_m_; }
double SvgDocument::HeightPx() const { return (view_.Height() + 2.0 * margin_m_) * px_per_m_; }

geometry::Vec2 SvgDocument::ToPixel(const geometry::Vec2& p) const {
  RequireFinite(p);
  return {X(p.x()), Y(p.y())};
}

void SvgDocument::Add(std::string element) { elements_.push_back(std::move(element)); }

void SvgDocument::Polygon(const geometry::Polygon& polygon, const Style& style) {
  std::string d;
  auto add_ring = [&](const geometry::Ring& ring) {
    if (ring.size() < 2) return;
    for (std::size_t i = 0; i < ring.size(); ++i) {
      const geometry::Vec2 p = ToPixel(ring[i]);
      d += (i == 0 ? "M" : " L") + FormatNumber(p.x()) + " " + FormatNumber(p.y());
    }
    d += " Z ";
  };
  add_ring(polygon.outer);
  for (const geometry::Ring& hole : polygon.holes) add_ring(hole);
  if (d.empty()) return;
  d.pop_back();
  Add("<path" + Attr("d", d) + " fill-rule=\"evenodd\"" + StyleAttrs(style) + "/>");
}

namespace {
std::string Points(const SvgDocument& doc, const std::vector<geometry::Vec2>& points) {
  std::string out;
  for (const geometry::Vec2& p : points) {
    const geometry::Vec2 q = doc.ToPixel(p);
    if (!out.empty()) out += ' ';
    out += FormatNumber(q.x()) + "," + FormatNumber(q.y());
  }
  return out;
}
}  // namespace

void SvgDocument::Ring(const geometry::Ring& ring, const Style& style) {
  if (ring.size() < 2) return;
  Add("<polygon" + Attr("points", Points(*this, ring)) + StyleAttrs(style) + "/>");
}

void SvgDocument::Polyline(const std::vector<geometry::Vec2>& points, const Style& style) {
  if (points.size() < 2) return;
  Add("<polyline" + Attr("points", Points(*this, points)) + StyleAttrs(style) + "/>");
}

void SvgDocument::Segment(const geometry::Segment& segment, const Style& style) {
  const geometry::Vec2 a = ToPixel(segment.a);
  const geometry::Vec2 b = ToPixel(segment.b);
  LinePx(a.x(), a.y(), b.x(), b.y(), style);
}

void SvgDocument::Circle(const geometry::Vec2& centre, double radius_m, const Style& style) {
  const geometry::Vec2 c = ToPixel(centre);
  CirclePx(c.x(), c.y(), radius_m * px_per_m_, style);
}

void SvgDocument::Text(const geometry::Vec2& at, const std::string& text, double size_px,
                       const std::string& colour) {
  const geometry::Vec2 p = ToPixel(at);
  Add("<text" + Attr("x", p.x()) + Attr("y", p.y()) + Attr("font-size", size_px) +
      " font-family=\"sans-serif\"" + Attr("fill", colour) + ">" + EscapeXml(text) + "</text>");
}

void SvgDocument::Caption(double x_px, double y_px, const std::string& text, double size_px) {
  Add("<text" + Attr("x", x_px) + Attr("y", y_px) + Attr("font-size", size_px) +
      " font-family=\"sans-serif\" fill=\"black\">" + EscapeXml(text) + "</text>");
}

void SvgDocument::RectPx(double x_px, double y_px, double width_px, double height_px,
                         const Style& style) {
  Add("<rect" + Attr("x", x_px) + Attr("y", y_px) + Attr("width", width_px) +
      Attr("height", height_px) + StyleAttrs(style) + "/>");
}

void SvgDocument::LinePx(double x0_px, double y0_px, double x1_px, double y1_px,
                         const Style& style) {
  Add("<line" + Attr("x1", x0_px) + Attr("y1", y0_px) + Attr("x2", x1_px) + Attr("y2", y1_px) +
      StyleAttrs(style) + "/>");
}

void SvgDocument::CirclePx(double x_px, double y_px, double radius_px, const Style& style) {
  if (!(radius_px >= 0.0)) throw std::invalid_argument("SvgDocument: negative circle radius");
  Add("<circle" + Attr("cx", x_px) + Attr("cy", y_px) + Attr("r", radius_px) +
      StyleAttrs(style) + "/>");
}

std::string SvgDocument::ToString() const {
  const std::string w = FormatNumber(WidthPx());
  const std::string h = FormatNumber(HeightPx());
  std::string out = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  out += "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"" + w +
         "\" height=\"" + h + "\" viewBox=\"0 0 " + w + " " + h + "\">\n";
  out += "<rect x=\"0\" y=\"0\" width=\"" + w + "\" height=\"" + h + "\" fill=\"white\"/>\n";
  for (const std::string& e : elements_) out += e + "\n";
  out += "</svg>\n";
  return out;
}

void SvgDocument::Save(const std::string& path) const {
  std::ofstream file(path, std::ios::binary | std::ios::trunc);
  if (!file) throw InputError(path, "cannot open SVG file for writing");
  file << ToString();
  file.flush();
  if (!file) throw InputError(path, "cannot write SVG file");
}

}  // namespace fleetmap::viz
