#include "shared/geometry/polygon_ops.hpp"

#include <polyclipping/clipper.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace fleetmap::geometry {

namespace {

namespace cl = ClipperLib;

// Positive winding: with outers turned counter-clockwise and holes clockwise, a point is in
// the set when more outers than holes surround it; a hole poking out of its outer stays empty.
constexpr cl::PolyFillType kFill = cl::pftPositive;

cl::cInt ToGrid(double v) {
  if (!std::isfinite(v)) throw std::invalid_argument("polygon_ops: non-finite coordinate");
  const double units = v / kClipperUnitM;
  if (std::abs(units) > static_cast<double>(cl::hiRange) / 4.0)
    throw std::invalid_argument("polygon_ops: coordinate out of range: " + std::to_string(v));
  return static_cast<cl::cInt>(std::llround(units));
}

// The ring on the grid, without repeated vertices, oriented counter-clockwise when `ccw`.
cl::Path ToPath(const Ring& ring, bool ccw) {
  cl::Path path;
  path.reserve(ring.size());
  for (const Vec2& p : ring) {
    const cl::IntPoint q(ToGrid(p.x()), ToGrid(p.y()));
    if (path.empty() || path.back() != q) path.push_back(q);
  }
  while (path.size() > 1 && path.front() == path.back()) path.pop_back();
  if (path.size() >= 3 && cl::Orientation(path) != ccw) cl::ReversePath(path);
  return path;
}

void AppendRing(const Ring& ring, bool ccw, cl::Paths& out) {
  cl::Path path = ToPath(ring, ccw);
  if (path.size() >= 3 && cl::Area(path) != 0.0) out.push_back(std::move(path));
}

cl::Paths ToPaths(const MultiPolygon& polygons) {
  cl::Paths paths;
  for (const Polygon& polygon : polygons) {
    AppendRing(polygon.outer, true, paths);
    for (const Ring& hole : polygon.holes) AppendRing(hole, false, paths);
  }
  return paths;
}

Ring ToRing(const cl::Path& path, bool ccw) {
  Ring ring;
  ring.reserve(path.size());
  for (const cl::IntPoint& q : path)
    ring.emplace_back(static_cast<double>(q.X) * kClipperUnitM,
                      static_cast<double>(q.Y) * kClipperUnitM);
  if (ring.size() >= 3 && (SignedArea(ring) > 0.0) != ccw) std::reverse(ring.begin(), ring.end());
  return ring;
}

// An outer node of a PolyTree becomes one Polygon; its children are its holes, whose own
// children are outers again (islands inside holes).
void AddOuter(const cl::PolyNode& node, MultiPolygon& out) {
  Polygon polygon;
  polygon.outer = ToRing(node.Contour, true);
  for (const cl::PolyNode* hole : node.Childs) {
    polygon.holes.push_back(ToRing(hole->Contour, false));
    for (const cl::PolyNode* island : hole->Childs) AddOuter(*island, out);
  }
  out.push_back(std::move(polygon));
}

MultiPolygon FromPolyTree(const cl::PolyTree& tree) {
  MultiPolygon out;
  for (const cl::PolyNode* node : tree.Childs) AddOuter(*node, out);
  return out;
}

MultiPolygon Execute(cl::ClipType type, const cl::Paths& subject, const cl::Paths& clip) {
  // Clipper reports an empty input as a failure; it is simply an empty result.
  if (subject.empty() && clip.empty()) return {};
  cl::Clipper clipper;
  clipper.StrictlySimple(true);
  cl::PolyTree tree;
  try {
    clipper.AddPaths(subject, cl::ptSubject, true);
    clipper.AddPaths(clip, cl::ptClip, true);
    if (!clipper.Execute(type, tree, kFill, kFill))
      throw std::invalid_argument("polygon_ops: Clipper failed");
  } catch (const cl::clipperException& e) {
    throw std::invalid_argument(std::string("polygon_ops: ") + e.what());
  }
  return FromPolyTree(tree);
}

}  // namespace

MultiPolygon Union(const MultiPolygon& polygons) {
  return Execute(cl::ctUnion, ToPaths(polygons), {});
}

MultiPolygon Union(const MultiPolygon& a, const MultiPolygon& b) {
  return Execute(cl::ctUnion, ToPaths(a), ToPaths(b));
}

MultiPolygon Difference(const MultiPolygon& a, const MultiPolygon& b) {
  return Execute(cl::ctDifference, ToPaths(a), ToPaths(b));
}

MultiPolygon Intersection(const MultiPolygon& a, const MultiPolygon& b) {
  return Execute(cl::ctIntersection, ToPaths(a), ToPaths(b));
}

MultiPolygon Offset(const MultiPolygon& polygons, double delta_m, const OffsetOptions& options) {
  if (!std::isfinite(delta_m)) throw std::invalid_argument("Offset: delta must be finite");
  if (!(options.arc_tolerance_m > 0.0))
    throw std::invalid_argument("Offset: arc_tolerance_m must be positive");
  const cl::Paths paths = ToPaths(polygons);
  if (paths.empty()) return {};
  cl::Paths merged;
  cl::Clipper clipper;
  clipper.AddPaths(paths, cl::ptSubject, true);
  clipper.Execute(cl::ctUnion, merged, kFill, kFill);
  cl::ClipperOffset offset;
  offset.ArcTolerance = options.arc_tolerance_m / kClipperUnitM;
  offset.AddPaths(merged, cl::jtRound, cl::etClosedPolygon);
  cl::Paths result;
  offset.Execute(result, delta_m / kClipperUnitM);
  // ClipperOffset's output may touch itself; one more union makes every ring strictly simple.
  return Execute(cl::ctUnion, result, {});
}

MultiPolygon SimplifyPolygons(const MultiPolygon& polygons, double tolerance_m) {
  if (!(tolerance_m >= 0.0)) throw std::invalid_argument("SimplifyPolygons: bad tolerance");
  const auto simplify = [tolerance_m](const Ring& ring) {
    Ring simple = SimplifyRing(ring, tolerance_m);
    return simple.size() >= 3 && IsSimple(simple) ? simple : ring;
  };
  MultiPolygon out;
  out.reserve(polygons.size());
  for (const Polygon& polygon : polygons) {
    Polygon p;
    p.outer = simplify(polygon.outer);
    for (const Ring& hole : polygon.holes) p.holes.push_back(simplify(hole));
    out.push_back(std::move(p));
  }
  return Union(out);
}

}  // namespace fleetmap::geometry
