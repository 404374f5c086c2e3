#include "shared/map_io/ros_map.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace fleetmap::map_io {

namespace {

// Even-odd scanline fill of every ring at the centres of row `row` (y of the row's centre).
void FillRow(const geometry::MultiPolygon& polygons, double y, const RosMap& m, double res,
             std::vector<std::uint8_t>& row_cells) {
  std::vector<double> xs;
  const auto add = [&](const geometry::Ring& ring) {
    for (std::size_t i = 0; i < ring.size(); ++i) {
      const auto& a = ring[i];
      const auto& b = ring[(i + 1) % ring.size()];
      if ((a.y() > y) != (b.y() > y)) xs.push_back(a.x() + (y - a.y()) * (b.x() - a.x()) / (b.y() - a.y()));
    }
  };
  for (const auto& p : polygons) {
    add(p.outer);
    for (const auto& h : p.holes) add(h);
  }
  std::sort(xs.begin(), xs.end());
  for (std::size_t i = 0; i + 1 < xs.size(); i += 2) {
    const int c0 = std::max(0, int(std::ceil((xs[i] - m.origin.x()) / res - 0.5)));
    const int c1 = std::min(m.width - 1, int(std::floor((xs[i + 1] - m.origin.x()) / res - 0.5)));
    for (int c = c0; c <= c1; ++c) row_cells[std::size_t(c)] = kRosFree;
  }
}

// Marks the cells whose centre lies within half the thickness of the segment.
void DrawWall(const geometry::Segment& s, double half, double res, RosMap& m) {
  const double x0 = std::min(s.a.x(), s.b.x()) - half, x1 = std::max(s.a.x(), s.b.x()) + half;
  const double y0 = std::min(s.a.y(), s.b.y()) - half, y1 = std::max(s.a.y(), s.b.y()) + half;
  const int c0 = std::max(0, int(std::floor((x0 - m.origin.x()) / res)));
  const int c1 = std::min(m.width - 1, int(std::floor((x1 - m.origin.x()) / res)));
  const int r0 = std::max(0, int(std::floor((y0 - m.origin.y()) / res)));
  const int r1 = std::min(m.height - 1, int(std::floor((y1 - m.origin.y()) / res)));
  for (int r = r0; r <= r1; ++r)
    for (int c = c0; c <= c1; ++c) {
      const geometry::Vec2 centre = m.origin + res * geometry::Vec2(c + 0.5, r + 0.5);
      if (geometry::DistanceToSegment(centre, s) <= half)
        m.cells[std::size_t(m.height - 1 - r) * std::size_t(m.width) + std::size_t(c)] = kRosOccupied;
    }
}

std::string Yaml(const RosMap& m, const RosMapOptions& o) {
  std::ostringstream y;
  y.precision(9);
  y << "image: " << o.image_file << "\nresolution: " << o.resolution_m << "\norigin: ["
    << m.origin.x() << ", " << m.origin.y() << ", 0.0]\nnegate: 0\noccupied_thresh: 0.65\n"
    << "free_thresh: 0.196\nmode: trinary\n";
  return y.str();
}

}  // namespace

RosMap ToRosMap(const map::UnionMap& map, const RosMapOptions& options) {
  const double res = options.resolution_m;
  if (!std::isfinite(res) || res <= 0.0)
    throw std::invalid_argument("ToRosMap: resolution_m must be positive and finite");
  if (!(options.wall_thickness_m >= 0.0) || !(options.margin_m >= 0.0) ||
      !std::isfinite(options.wall_thickness_m) || !std::isfinite(options.margin_m))
    throw std::invalid_argument("ToRosMap: wall_thickness_m and margin_m must be finite and >= 0");
  RosMap m;
  const geometry::MultiPolygon& explored = map.Explored();
  geometry::Box2 box = geometry::BoundingBox(explored);
  if (box.IsEmpty()) box = {{0.0, 0.0}, {res, res}};
  const double pad = options.margin_m + options.wall_thickness_m;
  m.origin = box.min - geometry::Vec2(pad, pad);
  const double w = std::ceil((box.Width() + 2 * pad) / res), h = std::ceil((box.Height() + 2 * pad) / res);
  if (w * h > double(options.max_pixels))
    throw std::invalid_argument("ToRosMap: image of " + std::to_string(w) + " x " +
                                std::to_string(h) + " pixels exceeds max_pixels");
  m.width = std::max(1, int(w));
  m.height = std::max(1, int(h));
  m.cells.assign(std::size_t(m.width) * std::size_t(m.height), kRosUnknown);
  std::vector<std::uint8_t> row(std::size_t(m.width));
  for (int r = 0; r < m.height; ++r) {
    std::copy_n(m.cells.begin() + long(std::size_t(m.height - 1 - r) * std::size_t(m.width)),
                m.width, row.begin());
    FillRow(explored, m.origin.y() + (r + 0.5) * res, m, res, row);
    std::copy(row.begin(), row.end(),
              m.cells.begin() + long(std::size_t(m.height - 1 - r) * std::size_t(m.width)));
  }
  for (const auto& s : map.FullEdges()) DrawWall(s, 0.5 * options.wall_thickness_m, res, m);
  const std::string header =
      "P5\n" + std::to_string(m.width) + " " + std::to_string(m.height) + "\n255\n";
  m.pgm.assign(header.begin(), header.end());
  m.pgm.insert(m.pgm.end(), m.cells.begin(), m.cells.end());
  m.yaml = Yaml(m, options);
  return m;
}

}  // namespace fleetmap::map_io
