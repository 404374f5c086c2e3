#pragma once
// The labelled visibility polygon of the paper (sections 3 and 3.2): every boundary edge is
// either FULL (a wall or obstacle the sensor saw, a fitted line) or FREE (the border between
// explored and unexplored space: a gap between clusters, or the sensor's range limit).
#include <cstdint>
#include <string>
#include <vector>

#include "shared/geometry/polygon.hpp"

namespace fleetmap::geometry {

enum class EdgeKind : std::uint8_t { kFull = 0, kFree = 1 };

const char* ToString(EdgeKind kind);

// Edge i joins vertices[i] to vertices[(i + 1) % n] and has label kinds[i].
struct LabelledRing {
  Ring vertices;
  std::vector<EdgeKind> kinds;
};

struct LabelledPolygon {
  LabelledRing outer;
  std::vector<LabelledRing> holes;
};

// Why a labelled polygon is not valid; kOk when it is.
enum class PolygonCheck : std::uint8_t {
  kOk,
  kTooFewVertices,
  kLabelCountMismatch,
  kNonFinite,
  kNotSimple,
  kWrongOrientation,
};

const char* ToString(PolygonCheck check);

// Finite coordinates, one label per edge, simple rings, outer counter-clockwise, holes
// clockwise. Holes are not checked for nesting here (the map does that with exact geometry).
PolygonCheck Validate(const LabelledPolygon& polygon);

Polygon ToPolygon(const LabelledPolygon& polygon);
LabelledPolygon Transform(const LabelledPolygon& polygon, const Pose2& pose);
// The edges with the given label, from every ring.
std::vector<Segment> EdgesOfKind(const LabelledPolygon& polygon, EdgeKind kind);
// Total length of the edges with the given label.
double LengthOfKind(const LabelledPolygon& polygon, EdgeKind kind);

}  // namespace fleetmap::geometry
