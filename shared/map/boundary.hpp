#pragma once
// Internal to the map library: the labelled boundary in doubles between the exact union
// (union_map.cpp, CGAL) and the public results, and the steps that need no CGAL: splitting an
// edge into labelled pieces by the input edges covering it, label-aware simplification,
// cleaning with Clipper and relabelling, and the FREE chains (paper: the free edges).
#include <algorithm>
#include <cstdint>
#include <map>
#include <vector>

#include "shared/geometry/labelled_polygon.hpp"
#include "shared/map/union_map.hpp"

namespace fleetmap::map::detail {

// A ring whose edge i (vertex i to i + 1) has kinds[i] and came from robots[i]'s region.
struct TaggedRing {
  geometry::Ring vertices;
  std::vector<geometry::EdgeKind> kinds;
  std::vector<std::uint32_t> robots;
  void Push(const geometry::Vec2& p, geometry::EdgeKind kind, std::uint32_t robot) {
    vertices.push_back(p);
    kinds.push_back(kind);
    robots.push_back(robot);
  }
};

struct TaggedPolygon {
  TaggedRing outer;
  std::vector<TaggedRing> holes;
};

// The part [t0, t1] (parameters along an edge, 0 at its start, 1 at its end) that one input
// edge covers.
template <class T>
struct Cover {
  T t0;
  T t1;
  geometry::EdgeKind kind;
  std::uint32_t robot;
};

template <class T>
struct Piece {
  T t0;
  geometry::EdgeKind kind = geometry::EdgeKind::kFree;
  std::uint32_t robot = 0;
  bool covered = false;
};

// Splits [0, 1] at the covers' ends and labels every piece: FULL when a FULL cover contains
// it, else FREE; robot of the first such cover (covers come in integration order). Works for
// exact numbers (CGAL's lazy rationals) and doubles alike; consecutive pieces with equal
// labels are merged. `same(a, b)` says when two cut parameters coincide.
template <class T, class Same>
std::vector<Piece<T>> LabelPieces(const std::vector<Cover<T>>& covers, Same same) {
  std::vector<T> cuts{T(0), T(1)};
  for (const Cover<T>& c : covers) {
    if (T(0) < c.t0 && c.t0 < T(1)) cuts.push_back(c.t0);
    if (T(0) < c.t1 && c.t1 < T(1)) cuts.push_back(c.t1);
  }
  std::sort(cuts.begin(), cuts.end());
  cuts.erase(std::unique(cuts.begin(), cuts.end(), same), cuts.end());
  std::vector<Piece<T>> pieces;
  for (std::size_t i = 0; i + 1 < cuts.size(); ++i) {
    const T mid = (cuts[i] + cuts[i + 1]) / T(2);
    Piece<T> piece{cuts[i]};
    for (const Cover<T>& c : covers) {
      if (mid < c.t0 || c.t1 < mid) continue;
      if (!piece.covered || (c.kind == geometry::EdgeKind::kFull &&
                             piece.kind == geometry::EdgeKind::kFree)) {
        piece.kind = c.kind;
        piece.robot = c.robot;
        piece.covered = true;
      }
    }
    const bool merge = !pieces.empty() && pieces.back().kind == piece.kind &&
                       pieces.back().robot == piece.robot && pieces.back().covered == piece.covered;
    if (!merge) pieces.push_back(piece);
  }
  return pieces;
}

// Options of CleanBoundary, taken from UnionMapOptions.
struct CleanOptions {
  double simplify_tolerance_m = 0.01;
  double min_ring_area_m2 = 1e-4;
};

struct CleanResult {
  std::vector<TaggedPolygon> polygons;  // every ring simple, outer CCW, holes CW
  std::size_t unlabelled_pieces = 0;
};

// Rounded exact boundary -> simple labelled polygons: drops repeated vertices, merges nearly
// collinear vertices (same label, or a sliver edge shorter than twice the tolerance), drops
// tiny rings, cleans with Clipper (geometry::FromOrientedRings) and relabels the cleaned
// edges from the simplified ones.
CleanResult CleanBoundary(const std::vector<TaggedRing>& rings, const CleanOptions& options);

// Label-aware merge of nearly collinear vertices of one closed ring (exposed for tests).
TaggedRing SimplifyTagged(const TaggedRing& ring, double tolerance_m);

// The FREE chains of the labelled polygons, each split into long (>= min_length_m) and short.
struct Chains {
  std::vector<FreeEdge> long_edges;
  std::vector<FreeEdge> short_edges;
};
Chains ExtractFreeChains(const std::vector<TaggedPolygon>& polygons, double min_length_m);

// Gives each chain the id of the previous chain whose two ends lie within tolerance_m (same
// direction), or a fresh id from next_id.
void AssignIds(std::vector<FreeEdge>& chains, const std::vector<FreeEdge>& previous,
               double tolerance_m, std::uint64_t& next_id);

// The robot with the largest share of length (ties: the smallest id); 0 when empty.
std::uint32_t MajorityRobot(const std::map<std::uint32_t, double>& length_by_robot);

}  // namespace fleetmap::map::detail
