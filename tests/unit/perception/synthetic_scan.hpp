#pragma once
// Test helpers: laser scans ray-cast against wall segments (exact or with Gaussian range
// noise), and a plain-string SVG of a scan, its fitted lines and its local region.
#include <cmath>
#include <cstdint>
#include <fstream>
#include <limits>
#include <numbers>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "shared/geometry/labelled_polygon.hpp"
#include "shared/geometry/segment.hpp"
#include "shared/perception/laser_scan.hpp"
#include "shared/perception/line_fitter.hpp"

namespace fleetmap::perception::testing {

struct ScanSpec {
  double angle_min = -std::numbers::pi;
  double angle_increment = 2 * std::numbers::pi / 360;
  std::size_t beams = 360;
  double range_max = 8.0;
  double noise_sigma_m = 0.0;
  std::uint32_t seed = 1;
};

inline double Deg(double d) { return d * std::numbers::pi / 180.0; }

// Nearest wall hit of every beam from the origin (robot frame); no hit or beyond range_max
// gives range_max (no return).
inline LaserScan CastScan(const std::vector<geometry::Segment>& walls, const ScanSpec& spec) {
  LaserScan scan;
  scan.angle_min = spec.angle_min;
  scan.angle_increment = spec.angle_increment;
  scan.range_max = spec.range_max;
  std::mt19937 rng(spec.seed);
  std::normal_distribution<double> noise(0.0, spec.noise_sigma_m);
  for (std::size_t i = 0; i < spec.beams; ++i) {
    const geometry::Vec2 dir(std::cos(scan.Angle(i)), std::sin(scan.Angle(i)));
    double best = std::numeric_limits<double>::infinity();
    for (const auto& w : walls)
      if (auto t = geometry::RayHit({0.0, 0.0}, dir, w); t && *t < best) best = *t;
    if (spec.noise_sigma_m > 0.0 && std::isfinite(best)) best += noise(rng);
    scan.ranges.push_back(best < spec.range_max ? best : spec.range_max);
  }
  return scan;
}

// The four walls of the axis-aligned box [x0, x1] x [y0, y1].
inline std::vector<geometry::Segment> BoxWalls(double x0, double y0, double x1, double y1) {
  return {{{x0, y0}, {x1, y0}}, {{x1, y0}, {x1, y1}}, {{x1, y1}, {x0, y1}}, {{x0, y1}, {x0, y0}}};
}

// Writes an SVG (metres scaled to pixels, y up): region filled yellow, FULL edges blue, FREE
// edges red, returns as black dots, fitted lines thin green.
inline void WriteRegionSvg(const std::string& path, const LaserScan& scan,
                           const LineFitResult& fit, const geometry::LabelledPolygon& region,
                           double half_size_m) {
  const double px = 400.0 / half_size_m;
  auto X = [&](double x) { return 420.0 + x * px; };
  auto Y = [&](double y) { return 420.0 - y * px; };
  std::ostringstream svg;
  svg << "<svg xmlns='http://www.w3.org/2000/svg' width='840' height='840'>"
      << "<rect width='840' height='840' fill='white'/>";
  const auto& ring = region.outer;
  svg << "<polygon fill='yellow' fill-opacity='0.6' stroke='none' points='";
  for (const auto& v : ring.vertices) svg << X(v.x()) << ',' << Y(v.y()) << ' ';
  svg << "'/>";
  for (std::size_t i = 0; i < ring.vertices.size(); ++i) {
    const auto& a = ring.vertices[i];
    const auto& b = ring.vertices[(i + 1) % ring.vertices.size()];
    const bool full = ring.kinds[i] == geometry::EdgeKind::kFull;
    svg << "<line x1='" << X(a.x()) << "' y1='" << Y(a.y()) << "' x2='" << X(b.x())
        << "' y2='" << Y(b.y()) << "' stroke='" << (full ? "blue" : "red")
        << "' stroke-width='" << (full ? 3 : 1.5) << "'/>";
  }
  for (const auto& c : fit.clusters)
    for (const auto& l : c.lines)
      svg << "<line x1='" << X(l.segment.a.x()) << "' y1='" << Y(l.segment.a.y()) << "' x2='"
          << X(l.segment.b.x()) << "' y2='" << Y(l.segment.b.y())
          << "' stroke='green' stroke-width='1'/>";
  for (const auto& p : scan.ReturnPoints())
    svg << "<circle cx='" << X(p.x()) << "' cy='" << Y(p.y()) << "' r='1.2' fill='black'/>";
  svg << "<circle cx='" << X(0) << "' cy='" << Y(0) << "' r='4' fill='green'/></svg>\n";
  std::ofstream(path) << svg.str();
}

}  // namespace fleetmap::perception::testing
