#include "shared/geometry/tiled_erosion.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <numeric>
#include <optional>
#include <stdexcept>
#include <unordered_set>
#include <utility>
#include <vector>

#include "shared/geometry/clipper_detail.hpp"

namespace fleetmap::geometry {
namespace {

using namespace clipper_detail;                // NOLINT: the detail of this library
using TileId = std::pair<cl::cInt, cl::cInt>;  // (row, column): sorted row by row
using EdgeKey = std::array<cl::cInt, 4>;       // a directed boundary edge, from -> to

// How far beyond the erosion distance a tile's window reaches: more than d, so that the cut
// along the window's border erodes nothing inside the tile.
constexpr double kWindowBeyondM = 0.01;
// A vertex on a tile line whose edges are collinear within this (grid units) is a seam left by
// stitching two tiles' parts, not a corner; it is removed.
constexpr double kSeamUnits = 2.0;

cl::cInt FloorDiv(cl::cInt a, cl::cInt b) {
  cl::cInt q = a / b;
  if (a % b != 0 && ((a < 0) != (b < 0))) --q;
  return q;
}

cl::cInt CeilDiv(cl::cInt a, cl::cInt b) {
  return -FloorDiv(-a, b);
}

cl::cInt Mod(cl::cInt a, cl::cInt b) {
  return a - FloorDiv(a, b) * b;
}

struct EdgeHash {
  std::size_t operator()(const EdgeKey& e) const {
    std::size_t h = 0;
    for (const cl::cInt v : e) h = h * 1000003u ^ std::hash<cl::cInt>()(v);
    return h;
  }
};
using EdgeSet = std::unordered_set<EdgeKey, EdgeHash>;

struct IntBox {
  cl::cInt x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  bool Meets(const IntBox& o) const { return x0 <= o.x1 && o.x0 <= x1 && y0 <= o.y1 && o.y0 <= y1; }
  bool Within(const IntBox& o) const {
    return o.x0 <= x0 && x1 <= o.x1 && o.y0 <= y0 && y1 <= o.y1;
  }
};

IntBox BoundsOf(const cl::Path& path) {
  IntBox b{path[0].X, path[0].Y, path[0].X, path[0].Y};
  for (const cl::IntPoint& p : path) {
    b.x0 = std::min(b.x0, p.X), b.x1 = std::max(b.x1, p.X);
    b.y0 = std::min(b.y0, p.Y), b.y1 = std::max(b.y1, p.Y);
  }
  return b;
}

cl::Path BoxPath(const IntBox& b) {
  return {{b.x0, b.y0}, {b.x1, b.y0}, {b.x1, b.y1}, {b.x0, b.y1}};
}

// The fixed grid: tile (j, i) is [i T, (i + 1) T] x [j T, (j + 1) T]; its window is the tile
// grown by `grow` on every side.
struct Grid {
  cl::cInt tile = 1;
  cl::cInt grow = 0;

  IntBox Box(const TileId& t, cl::cInt out) const {
    return {t.second * tile - out, t.first * tile - out, (t.second + 1) * tile + out,
            (t.first + 1) * tile + out};
  }
  // Appends every tile whose window meets the box.
  void TilesNear(const IntBox& b, std::vector<TileId>& out) const {
    for (cl::cInt j = CeilDiv(b.y0 - grow - tile, tile); j <= FloorDiv(b.y1 + grow, tile); ++j)
      for (cl::cInt i = CeilDiv(b.x0 - grow - tile, tile); i <= FloorDiv(b.x1 + grow, tile); ++i)
        out.emplace_back(j, i);
  }
};

EdgeSet EdgesOf(const cl::Paths& paths) {
  EdgeSet edges;
  for (const cl::Path& path : paths)
    for (std::size_t k = 0; k < path.size(); ++k) {
      const cl::IntPoint& a = path[k];
      const cl::IntPoint& b = path[(k + 1) % path.size()];
      edges.insert({a.X, a.Y, b.X, b.Y});
    }
  return edges;
}

// Appends every tile whose window meets the edge: the edge is cut into pieces no longer than a
// tile, so that a long diagonal edge visits the tiles along it, not those of its whole box.
void TilesAlong(const EdgeKey& e, const Grid& grid, std::vector<TileId>& out) {
  const double dx = static_cast<double>(e[2] - e[0]), dy = static_cast<double>(e[3] - e[1]);
  const auto pieces =
      static_cast<long>(std::ceil(std::hypot(dx, dy) / static_cast<double>(grid.tile)));
  const auto at = [&](long k) {
    const double t = static_cast<double>(k) / static_cast<double>(std::max(1L, pieces));
    return cl::IntPoint(e[0] + std::llround(t * dx), e[1] + std::llround(t * dy));
  };
  for (long k = 0; k < std::max(1L, pieces); ++k) {
    const cl::IntPoint a = at(k), b = at(k + 1);
    grid.TilesNear({std::min(a.X, b.X), std::min(a.Y, b.Y), std::max(a.X, b.X), std::max(a.Y, b.Y)},
                   out);
  }
}

void SortUnique(std::vector<TileId>& tiles) {
  std::sort(tiles.begin(), tiles.end());
  tiles.erase(std::unique(tiles.begin(), tiles.end()), tiles.end());
}

// One Sutherland-Hodgman pass: the part of the ring on the kept side of the line
// coordinate(axis) = bound (the side above it when `above`).
cl::Path ClipSide(const cl::Path& in, bool x_axis, cl::cInt bound, bool above) {
  cl::Path out;
  if (in.empty()) return out;
  const auto coord = [x_axis](const cl::IntPoint& p) { return x_axis ? p.X : p.Y; };
  const auto kept = [&](const cl::IntPoint& p) {
    return above ? coord(p) >= bound : coord(p) <= bound;
  };
  const auto crossing = [&](const cl::IntPoint& a, const cl::IntPoint& b) {
    const double t =
        static_cast<double>(bound - coord(a)) / static_cast<double>(coord(b) - coord(a));
    if (x_axis) return cl::IntPoint(bound, a.Y + std::llround(t * static_cast<double>(b.Y - a.Y)));
    return cl::IntPoint(a.X + std::llround(t * static_cast<double>(b.X - a.X)), bound);
  };
  cl::IntPoint prev = in.back();
  for (const cl::IntPoint& cur : in) {
    if (kept(cur) != kept(prev)) out.push_back(crossing(prev, cur));
    if (kept(cur)) out.push_back(cur);
    prev = cur;
  }
  return out;
}

// The ring clipped to the box (with zero-width bridges along the box where it leaves and
// comes back, which the union after it removes).
cl::Path ClipToBox(const cl::Path& ring, const IntBox& box) {
  cl::Path p = ClipSide(ring, true, box.x0, true);
  p = ClipSide(p, true, box.x1, false);
  p = ClipSide(p, false, box.y0, true);
  return ClipSide(p, false, box.y1, false);
}

cl::Paths Run(cl::ClipType type, const cl::Paths& subject, const cl::Paths& clip) {
  cl::Clipper clipper;
  clipper.AddPaths(subject, cl::ptSubject, true);
  clipper.AddPaths(clip, cl::ptClip, true);
  cl::Paths out;
  if (!clipper.Execute(type, out, kFill, kFill))
    throw std::invalid_argument("ErodeTiled: Clipper failed");
  return out;
}

// The sum of the paths' winding numbers around p (Sunday's crossing rule); only asked for
// points far from every edge.
int WindingAt(const cl::Paths& paths, double x, double y) {
  int winding = 0;
  for (const cl::Path& path : paths)
    for (std::size_t k = 0; k < path.size(); ++k) {
      const cl::IntPoint& a = path[k];
      const cl::IntPoint& b = path[(k + 1) % path.size()];
      const double ax = static_cast<double>(a.X), ay = static_cast<double>(a.Y);
      const double bx = static_cast<double>(b.X), by = static_cast<double>(b.Y);
      const double left = (bx - ax) * (y - ay) - (x - ax) * (by - ay);
      if (ay <= y && by > y && left > 0.0) ++winding;
      if (ay > y && by <= y && left < 0.0) --winding;
    }
  return winding;
}

// Removes the seams of the stitching: vertices on a tile line between two collinear edges.
void RemoveSeams(cl::Path& path, cl::cInt tile) {
  const auto on_line = [tile](const cl::IntPoint& p) {
    return Mod(p.X, tile) == 0 || Mod(p.Y, tile) == 0;
  };
  cl::Path kept;
  for (std::size_t k = 0; k < path.size(); ++k) {
    const cl::IntPoint& v = path[k];
    if (path.size() - (k - kept.size()) > 3 && on_line(v)) {
      const cl::IntPoint& a = kept.empty() ? path.back() : kept.back();
      const cl::IntPoint& b = path[(k + 1) % path.size()];
      const double dx = static_cast<double>(b.X - a.X), dy = static_cast<double>(b.Y - a.Y);
      const double cross =
          dx * static_cast<double>(v.Y - a.Y) - dy * static_cast<double>(v.X - a.X);
      if (std::abs(cross) <= kSeamUnits * std::hypot(dx, dy)) continue;
    }
    kept.push_back(v);
  }
  path = std::move(kept);
}

using Point = std::pair<cl::cInt, cl::cInt>;
using LineId = std::pair<int, cl::cInt>;  // (0: the vertical x = c, 1: the horizontal y = c)

// The edges of tile-line intervals that the parts on the two sides do not share: on each
// line, every edge is cut at every end point on it, and opposite copies of an interval cancel.
void AddUnsharedLineEdges(const std::map<LineId, std::vector<Point>>& on_lines,
                          std::vector<std::pair<Point, Point>>& edges) {
  for (const auto& [line, spans] : on_lines) {
    std::vector<cl::cInt> cuts;
    for (const auto& [from, to] : spans) cuts.push_back(from), cuts.push_back(to);
    std::sort(cuts.begin(), cuts.end());
    cuts.erase(std::unique(cuts.begin(), cuts.end()), cuts.end());
    const auto at = [&cuts](cl::cInt v) {
      return static_cast<std::size_t>(std::lower_bound(cuts.begin(), cuts.end(), v) - cuts.begin());
    };
    std::vector<int> step(cuts.size(), 0);  // running sum: copies forward minus backward
    for (const auto& [from, to] : spans) ++step[at(from)], --step[at(to)];
    const auto point = [&line](cl::cInt v) {
      return line.first == 0 ? Point{line.second, v} : Point{v, line.second};
    };
    int net = 0;
    for (std::size_t k = 0; k + 1 < cuts.size(); ++k) {
      net += step[k];
      for (int n = 0; n < std::abs(net); ++n) {
        const Point lo = point(cuts[k]), hi = point(cuts[k + 1]);
        edges.emplace_back(net > 0 ? lo : hi, net > 0 ? hi : lo);
      }
    }
  }
}

// Walks the directed edges into closed rings; false when some chain does not close (parts
// that disagree along a tile line), for the caller to fall back to Clipper's union. A ring
// goes on along the unused edge of smallest index that leaves its end.
bool LinkRings(const std::vector<std::pair<Point, Point>>& edges, cl::Paths& rings) {
  std::vector<std::size_t> by_start(edges.size());  // by start point, then by index
  std::iota(by_start.begin(), by_start.end(), std::size_t{0});
  std::sort(by_start.begin(), by_start.end(), [&edges](std::size_t a, std::size_t b) {
    return edges[a].first != edges[b].first ? edges[a].first < edges[b].first : a < b;
  });
  std::vector<std::size_t> cursor(by_start.size());  // at a point's first slot: its next one
  std::iota(cursor.begin(), cursor.end(), std::size_t{0});
  std::vector<bool> used(edges.size(), false);
  const auto leaving = [&](const Point& p) -> std::optional<std::size_t> {
    const auto it = std::lower_bound(
        by_start.begin(), by_start.end(), p,
        [&edges](std::size_t k, const Point& q) { return edges[k].first < q; });
    if (it == by_start.end() || edges[*it].first != p) return std::nullopt;
    std::size_t& slot = cursor[static_cast<std::size_t>(it - by_start.begin())];
    while (slot < by_start.size() && edges[by_start[slot]].first == p && used[by_start[slot]])
      ++slot;
    if (slot == by_start.size() || edges[by_start[slot]].first != p) return std::nullopt;
    return by_start[slot];
  };
  for (std::size_t first = 0; first < edges.size(); ++first) {
    if (used[first]) continue;
    cl::Path ring;
    std::size_t k = first;
    while (true) {
      used[k] = true;
      ring.emplace_back(edges[k].first.first, edges[k].first.second);
      const Point end = edges[k].second;
      if (end == edges[first].first) break;
      const std::optional<std::size_t> next = leaving(end);
      if (!next) return false;
      k = *next;
    }
    rings.push_back(std::move(ring));
  }
  return true;
}

// The boundary of the union of parts whose interiors are disjoint (one per tile or run of
// tiles): edges along tile lines cancel where two parts meet, the others link into rings.
bool Stitch(const cl::Paths& parts, cl::cInt tile, cl::Paths& rings) {
  std::vector<std::pair<Point, Point>> edges;
  std::map<LineId, std::vector<Point>> on_lines;  // (from, to) along the line
  for (const cl::Path& ring : parts)
    for (std::size_t k = 0; k < ring.size(); ++k) {
      const cl::IntPoint& a = ring[k];
      const cl::IntPoint& b = ring[(k + 1) % ring.size()];
      if (a == b) continue;
      if (a.X == b.X && Mod(a.X, tile) == 0) {
        on_lines[{0, a.X}].emplace_back(a.Y, b.Y);
      } else if (a.Y == b.Y && Mod(a.Y, tile) == 0) {
        on_lines[{1, a.Y}].emplace_back(a.X, b.X);
      } else {
        edges.emplace_back(Point{a.X, a.Y}, Point{b.X, b.Y});
      }
    }
  AddUnsharedLineEdges(on_lines, edges);
  return LinkRings(edges, rings);
}

// Every ring starting at its smallest vertex, holes and polygons in the order of theirs, so
// that the region is the same sequence of vertices however its parts were stitched.
void Canonicalise(MultiPolygon& polygons) {
  const auto less = [](const Vec2& a, const Vec2& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  };
  const auto rotate = [&less](Ring& ring) {
    std::rotate(ring.begin(), std::min_element(ring.begin(), ring.end(), less), ring.end());
  };
  for (Polygon& p : polygons) {
    rotate(p.outer);
    for (Ring& h : p.holes) rotate(h);
    std::sort(p.holes.begin(), p.holes.end(),
              [&less](const Ring& a, const Ring& b) { return less(a.front(), b.front()); });
  }
  std::sort(polygons.begin(), polygons.end(), [&less](const Polygon& a, const Polygon& b) {
    return less(a.outer.front(), b.outer.front());
  });
}

// Between two boundary tiles of a row the tiles' windows meet no edge: they are all inside or
// all outside, as the first one's centre; before the first and after the last, outside.
// Appends one box per run inside.
void AddInteriorRuns(const std::vector<TileId>& boundary, const cl::Paths& paths, const Grid& grid,
                     cl::Paths& pieces) {
  for (std::size_t k = 1; k < boundary.size(); ++k) {
    const TileId& a = boundary[k - 1];
    const TileId& b = boundary[k];
    if (a.first != b.first || b.second == a.second + 1) continue;
    const IntBox first = grid.Box({a.first, a.second + 1}, 0);
    const double cx = 0.5 * static_cast<double>(first.x0 + first.x1);
    const double cy = 0.5 * static_cast<double>(first.y0 + first.y1);
    if (WindingAt(paths, cx, cy) > 0) {
      pieces.push_back(BoxPath({first.x0, first.y0, grid.Box(b, 0).x0, first.y1}));
    }
  }
}

// The parts as one region. They meet along tile lines and are stitched there (Clipper's union
// of so many touching parts took 6.5 ms of 13 on a 5000-vertex KTH map); when a chain does not
// close, Clipper merges them instead (`stitched` false).
MultiPolygon Merge(const cl::Paths& pieces, cl::cInt tile, bool& stitched) {
  stitched = false;
  if (pieces.empty()) return {};
  cl::Paths rings;
  stitched = Stitch(pieces, tile, rings);
  if (!stitched) rings = Run(cl::ctUnion, pieces, {});
  for (cl::Path& ring : rings) RemoveSeams(ring, tile);
  MultiPolygon out = stitched ? FromRings(rings) : Execute(cl::ctUnion, rings, {});
  Canonicalise(out);
  return out;
}

}  // namespace

struct ErosionTiles::Impl {
  double distance_m = -1.0;
  ErosionOptions options;
  EdgeSet edges;                      // the boundary of the last call's polygons
  std::map<TileId, cl::Paths> parts;  // the last call's boundary tiles and their parts
  std::size_t boundary_tiles = 0, recomputed = 0;
  bool last_stitched = false;

  void Forget() {
    distance_m = -1.0;
    edges.clear();
    parts.clear();
  }

  MultiPolygon Erode(const MultiPolygon& polygons, double d, const ErosionOptions& o);
  cl::Paths ErodeTile(const cl::Paths& paths, const std::vector<IntBox>& bounds, const Grid& grid,
                      const TileId& t) const;
  std::vector<TileId> ChangedTiles(const EdgeSet& now, const Grid& grid) const;
};

cl::Paths ErosionTiles::Impl::ErodeTile(const cl::Paths& paths, const std::vector<IntBox>& bounds,
                                        const Grid& grid, const TileId& t) const {
  const IntBox window = grid.Box(t, grid.grow);
  cl::Paths local;
  for (std::size_t k = 0; k < paths.size(); ++k) {
    if (!bounds[k].Meets(window)) continue;  // a ring away from the window: winding 0 there
    cl::Path clipped = bounds[k].Within(window) ? paths[k] : ClipToBox(paths[k], window);
    if (clipped.size() >= 3 && cl::Area(clipped) != 0.0) local.push_back(std::move(clipped));
  }
  if (local.empty()) return {};
  cl::ClipperOffset offset;
  offset.ArcTolerance = options.arc_tolerance_m / kClipperUnitM;
  offset.AddPaths(Run(cl::ctUnion, local, {}), cl::jtRound, cl::etClosedPolygon);
  cl::Paths eroded;
  offset.Execute(eroded, -distance_m / kClipperUnitM);
  if (eroded.empty()) return {};
  return Run(cl::ctIntersection, eroded, {BoxPath(grid.Box(t, 0))});
}

// The tiles whose window meets an edge added or removed since the last call.
std::vector<TileId> ErosionTiles::Impl::ChangedTiles(const EdgeSet& now, const Grid& grid) const {
  std::vector<TileId> changed;
  for (const EdgeKey& e : now)
    if (!edges.contains(e)) TilesAlong(e, grid, changed);
  for (const EdgeKey& e : edges)
    if (!now.contains(e)) TilesAlong(e, grid, changed);
  SortUnique(changed);
  return changed;
}

MultiPolygon ErosionTiles::Impl::Erode(const MultiPolygon& polygons, double d,
                                       const ErosionOptions& o) {
  if (!std::isfinite(d) || d <= 0.0)
    throw std::invalid_argument("ErodeTiled: distance must be finite and > 0");
  if (!(o.arc_tolerance_m > 0.0) || !std::isfinite(o.arc_tolerance_m))
    throw std::invalid_argument("ErodeTiled: arc_tolerance_m must be finite and > 0");
  if (!(o.tile_m > 0.0) || !std::isfinite(o.tile_m) || o.tile_m < kClipperUnitM * 100)
    throw std::invalid_argument("ErodeTiled: tile_m must be finite and >= 1 mm");
  if (d != distance_m || o.tile_m != options.tile_m || o.arc_tolerance_m != options.arc_tolerance_m)
    Forget();
  distance_m = d;
  options = o;
  const cl::Paths paths = ToPaths(polygons);
  std::vector<IntBox> bounds;
  for (const cl::Path& p : paths) bounds.push_back(BoundsOf(p));
  const Grid grid{ToGrid(o.tile_m), ToGrid(d + kWindowBeyondM)};
  EdgeSet now = EdgesOf(paths);
  std::vector<TileId> boundary;
  for (const EdgeKey& e : now) TilesAlong(e, grid, boundary);
  SortUnique(boundary);
  const std::vector<TileId> changed = ChangedTiles(now, grid);

  std::map<TileId, cl::Paths> kept;
  cl::Paths pieces;
  recomputed = 0;
  for (const TileId& t : boundary) {
    const auto old = parts.find(t);
    const bool fresh = old == parts.end() || std::binary_search(changed.begin(), changed.end(), t);
    cl::Paths part = fresh ? ErodeTile(paths, bounds, grid, t) : std::move(old->second);
    recomputed += fresh ? 1 : 0;
    pieces.insert(pieces.end(), part.begin(), part.end());
    kept.emplace_hint(kept.end(), t, std::move(part));
  }
  AddInteriorRuns(boundary, paths, grid, pieces);
  parts = std::move(kept);
  edges = std::move(now);
  boundary_tiles = boundary.size();
  return Merge(pieces, grid.tile, last_stitched);
}

ErosionTiles::ErosionTiles() : impl_(std::make_unique<Impl>()) {}
ErosionTiles::~ErosionTiles() = default;
ErosionTiles::ErosionTiles(ErosionTiles&&) noexcept = default;
ErosionTiles& ErosionTiles::operator=(ErosionTiles&&) noexcept = default;

MultiPolygon ErosionTiles::Erode(const MultiPolygon& polygons, double distance_m,
                                 const ErosionOptions& options) {
  try {
    return impl_->Erode(polygons, distance_m, options);
  } catch (...) {
    impl_->Forget();
    throw;
  }
}

std::size_t ErosionTiles::LastBoundaryTiles() const {
  return impl_->boundary_tiles;
}
std::size_t ErosionTiles::LastRecomputedTiles() const {
  return impl_->recomputed;
}
bool ErosionTiles::LastStitched() const {
  return impl_->last_stitched;
}

MultiPolygon ErodeTiled(const MultiPolygon& polygons, double distance_m,
                        const ErosionOptions& options) {
  ErosionTiles tiles;
  return tiles.Erode(polygons, distance_m, options);
}

}  // namespace fleetmap::geometry
