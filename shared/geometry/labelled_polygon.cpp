#include "shared/geometry/labelled_polygon.hpp"

#include <cmath>

namespace fleetmap::geometry {

const char* ToString(EdgeKind kind) { return kind == EdgeKind::kFull ? "FULL" : "FREE"; }

const char* ToString(PolygonCheck check) {
  switch (check) {
    case PolygonCheck::kOk: return "ok";
    case PolygonCheck::kTooFewVertices: return "fewer than 3 vertices";
    case PolygonCheck::kLabelCountMismatch: return "label count differs from edge count";
    case PolygonCheck::kNonFinite: return "non-finite coordinate";
    case PolygonCheck::kNotSimple: return "ring not simple (self-intersecting)";
    case PolygonCheck::kWrongOrientation: return "wrong orientation";
  }
  return "unknown";
}

namespace {
PolygonCheck ValidateRing(const LabelledRing& ring, bool outer) {
  if (ring.vertices.size() < 3) return PolygonCheck::kTooFewVertices;
  if (ring.kinds.size() != ring.vertices.size()) return PolygonCheck::kLabelCountMismatch;
  for (const Vec2& p : ring.vertices)
    if (!std::isfinite(p.x()) || !std::isfinite(p.y())) return PolygonCheck::kNonFinite;
  if (!IsSimple(ring.vertices)) return PolygonCheck::kNotSimple;
  if (IsCounterClockwise(ring.vertices) != outer) return PolygonCheck::kWrongOrientation;
  return PolygonCheck::kOk;
}

void AppendKind(const LabelledRing& ring, EdgeKind kind, std::vector<Segment>& out) {
  for (std::size_t i = 0; i < ring.vertices.size() && i < ring.kinds.size(); ++i)
    if (ring.kinds[i] == kind) out.push_back(Edge(ring.vertices, i));
}
}  // namespace

PolygonCheck Validate(const LabelledPolygon& polygon) {
  if (auto c = ValidateRing(polygon.outer, true); c != PolygonCheck::kOk) return c;
  for (const LabelledRing& h : polygon.holes)
    if (auto c = ValidateRing(h, false); c != PolygonCheck::kOk) return c;
  return PolygonCheck::kOk;
}

Polygon ToPolygon(const LabelledPolygon& polygon) {
  Polygon out{polygon.outer.vertices, {}};
  for (const LabelledRing& h : polygon.holes) out.holes.push_back(h.vertices);
  return out;
}

LabelledPolygon Transform(const LabelledPolygon& polygon, const Pose2& pose) {
  LabelledPolygon out{{Transform(polygon.outer.vertices, pose), polygon.outer.kinds}, {}};
  for (const LabelledRing& h : polygon.holes)
    out.holes.push_back({Transform(h.vertices, pose), h.kinds});
  return out;
}

std::vector<Segment> EdgesOfKind(const LabelledPolygon& polygon, EdgeKind kind) {
  std::vector<Segment> out;
  AppendKind(polygon.outer, kind, out);
  for (const LabelledRing& h : polygon.holes) AppendKind(h, kind, out);
  return out;
}

double LengthOfKind(const LabelledPolygon& polygon, EdgeKind kind) {
  double len = 0.0;
  for (const Segment& s : EdgesOfKind(polygon, kind)) len += s.Length();
  return len;
}

}  // namespace fleetmap::geometry
