#include "shared/geometry/polygon_ops.hpp"

#include "shared/geometry/clipper_detail.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace fleetmap::geometry::clipper_detail {

cl::cInt ToGrid(double v) {
  if (!std::isfinite(v)) throw std::invalid_argument("polygon_ops: non-finite coordinate");
  const double units = v / kClipperUnitM;
  if (std::abs(units) > static_cast<double>(cl::hiRange) / 4.0)
    throw std::invalid_argument("polygon_ops: coordinate out of range: " + std::to_string(v));
  return static_cast<cl::cInt>(std::llround(units));
}

// The ring on the grid, without repeated vertices.
cl::Path ToPath(const Ring& ring) {
  cl::Path path;
  path.reserve(ring.size());
  for (const Vec2& p : ring) {
    const cl::IntPoint q(ToGrid(p.x()), ToGrid(p.y()));
    if (path.empty() || path.back() != q) path.push_back(q);
  }
  while (path.size() > 1 && path.front() == path.back()) path.pop_back();
  return path;
}

// Appends the ring unless it has no area; oriented counter-clockwise when `ccw`, clockwise
// when not, or kept as given when `keep`.
void AppendRing(const Ring& ring, bool ccw, cl::Paths& out, bool keep) {
  cl::Path path = ToPath(ring);
  if (path.size() < 3 || cl::Area(path) == 0.0) return;
  if (!keep && cl::Orientation(path) != ccw) cl::ReversePath(path);
  out.push_back(std::move(path));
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

namespace {

// True when the path visits some vertex twice (sorted copy: no allocation per vertex).
bool HasRepeat(const cl::Path& path) {
  std::vector<std::pair<cl::cInt, cl::cInt>> sorted;
  sorted.reserve(path.size());
  for (const cl::IntPoint& q : path) sorted.emplace_back(q.X, q.Y);
  std::sort(sorted.begin(), sorted.end());
  return std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end();
}

// Splits a closed path at every vertex it visits twice into loops that visit none twice
// (a pinched ring becomes two rings touching at the pinch); loops without area are dropped.
void SplitAtRepeats(const cl::Path& path, cl::Paths& loops) {
  if (!HasRepeat(path)) {  // the common case, the same loop the walk below gives
    if (path.size() >= 3 && cl::Area(path) != 0.0) loops.push_back(path);
    return;
  }
  std::map<std::pair<cl::cInt, cl::cInt>, std::size_t> seen;  // vertex -> index in stack
  cl::Path stack;
  for (const cl::IntPoint& q : path) {
    const auto it = seen.find({q.X, q.Y});
    if (it == seen.end()) {
      seen.emplace(std::make_pair(q.X, q.Y), stack.size());
      stack.push_back(q);
      continue;
    }
    cl::Path loop(stack.begin() + static_cast<long>(it->second), stack.end());
    for (std::size_t i = it->second + 1; i < stack.size(); ++i)
      seen.erase({stack[i].X, stack[i].Y});
    stack.resize(it->second + 1);
    if (loop.size() >= 3 && cl::Area(loop) != 0.0) loops.push_back(std::move(loop));
  }
  if (stack.size() >= 3 && cl::Area(stack) != 0.0) loops.push_back(std::move(stack));
}

// The path's bounding box on the grid: {min x, min y, max x, max y}.
std::array<cl::cInt, 4> GridBounds(const cl::Path& path) {
  std::array<cl::cInt, 4> b{path.front().X, path.front().Y, path.front().X, path.front().Y};
  for (const cl::IntPoint& q : path) {
    b[0] = std::min(b[0], q.X), b[1] = std::min(b[1], q.Y);
    b[2] = std::max(b[2], q.X), b[3] = std::max(b[3], q.Y);
  }
  return b;
}

bool Within(const std::array<cl::cInt, 4>& inner, const std::array<cl::cInt, 4>& outer) {
  return inner[0] >= outer[0] && inner[1] >= outer[1] && inner[2] <= outer[2] &&
         inner[3] <= outer[3];
}

// True when some vertex of `inner` lies strictly inside `outer`.
bool Inside(const cl::Path& inner, const cl::Path& outer) {
  for (const cl::IntPoint& q : inner) {
    const int where = cl::PointInPolygon(q, outer);
    if (where != -1) return where == 1;  // -1: on the boundary, undecided
  }
  return false;
}

// Loops that visit no vertex twice, as Polygons: sorted into outers (counter-clockwise) and
// holes (clockwise), each hole going to the smallest outer around it.
void AddLoops(cl::Paths loops, MultiPolygon& out) {
  cl::Paths outers, inners;
  for (cl::Path& loop : loops) (cl::Orientation(loop) ? outers : inners).push_back(std::move(loop));
  if (outers.empty()) return;
  const std::size_t first = out.size();
  std::vector<std::array<cl::cInt, 4>> bounds;  // an outer around a hole holds its box
  std::vector<double> areas;
  for (const cl::Path& o : outers) {
    out.push_back(Polygon{ToRing(o, true), {}});
    bounds.push_back(GridBounds(o));
    areas.push_back(cl::Area(o));
  }
  for (const cl::Path& h : inners) {
    std::size_t best = 0;  // the only outer, or the smallest one around the hole
    if (outers.size() > 1) {
      const std::array<cl::cInt, 4> box = GridBounds(h);
      double best_area = -1.0;
      for (std::size_t i = 0; i < outers.size(); ++i) {
        if ((best_area < 0.0 || areas[i] < best_area) && Within(box, bounds[i]) &&
            Inside(h, outers[i])) {
          best = i;
          best_area = areas[i];
        }
      }
    }
    out[first + best].holes.push_back(ToRing(h, false));
  }
}

// One PolyTree outer with its holes as Polygons with strictly simple rings: Clipper's fast
// (not strictly simple) mode may return rings that touch themselves; they are split into
// loops first. (Clipper's own StrictlySimple took 5 s and more on the Willow map.)
void AddPolygons(const cl::Path& outer, const cl::Paths& holes, MultiPolygon& out) {
  cl::Paths loops;
  SplitAtRepeats(outer, loops);
  for (const cl::Path& h : holes) SplitAtRepeats(h, loops);
  AddLoops(std::move(loops), out);
}

// Every outer node of a PolyTree gives polygons; its children are its holes, whose own
// children are outers again (islands inside holes).
void AddOuter(const cl::PolyNode& node, MultiPolygon& out) {
  cl::Paths holes;
  for (const cl::PolyNode* hole : node.Childs) {
    holes.push_back(hole->Contour);
    for (const cl::PolyNode* island : hole->Childs) AddOuter(*island, out);
  }
  AddPolygons(node.Contour, holes, out);
}

}  // namespace

MultiPolygon FromPolyTree(const cl::PolyTree& tree) {
  MultiPolygon out;
  for (const cl::PolyNode* node : tree.Childs) AddOuter(*node, out);
  return out;
}

MultiPolygon FromRings(const cl::Paths& rings) {
  cl::Paths loops;
  for (const cl::Path& ring : rings) SplitAtRepeats(ring, loops);
  MultiPolygon out;
  AddLoops(std::move(loops), out);
  return out;
}

MultiPolygon Execute(cl::ClipType type, const cl::Paths& subject, const cl::Paths& clip) {
  // Clipper reports an empty input as a failure; it is simply an empty result.
  if (subject.empty() && clip.empty()) return {};
  cl::Clipper clipper;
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

}  // namespace fleetmap::geometry::clipper_detail

namespace fleetmap::geometry {

using namespace clipper_detail;  // NOLINT: this file is the detail's home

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
  // One more union turns the offset's paths into a tree of outers and holes.
  return Execute(cl::ctUnion, result, {});
}

MultiPolygon FromOrientedRings(const std::vector<Ring>& rings) {
  cl::Paths paths;
  for (const Ring& ring : rings) AppendRing(ring, true, paths, /*keep=*/true);
  return Execute(cl::ctUnion, paths, {});
}

MultiPolygon SimplifyPolygons(const MultiPolygon& polygons, double tolerance_m) {
  return Union(SimplifyRings(polygons, tolerance_m));
}

MultiPolygon SimplifyRings(const MultiPolygon& polygons, double tolerance_m) {
  if (!(tolerance_m >= 0.0)) throw std::invalid_argument("SimplifyRings: bad tolerance");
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
  return out;
}

}  // namespace fleetmap::geometry
