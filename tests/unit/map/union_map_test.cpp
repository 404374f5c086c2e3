// UnionMap on small hand-made regions: union area, labels of the union boundary, holes,
// free-edge ids, bad input.
#include "shared/map/union_map.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "shared/common/rng.hpp"
#include "shared/geometry/polygon.hpp"
#include "shared/geometry/polygon_ops.hpp"

namespace fleetmap::map {
namespace {

using geometry::EdgeKind;
using geometry::LabelledPolygon;
using geometry::Vec2;

// Axis-aligned rectangle, counter-clockwise from (x0, y0); edges bottom, right, top, left.
LabelledPolygon Rect(double x0, double y0, double x1, double y1,
                     std::vector<EdgeKind> kinds = std::vector<EdgeKind>(4, EdgeKind::kFree)) {
  LabelledPolygon p;
  p.outer.vertices = {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
  p.outer.kinds = std::move(kinds);
  return p;
}

double FreeLength(const UnionMap& map) {
  double len = 0.0;
  for (const auto& p : map.Labelled()) len += geometry::LengthOfKind(p, EdgeKind::kFree);
  return len;
}

double FullLength(const UnionMap& map) {
  double len = 0.0;
  for (const auto& s : map.FullEdges()) len += s.Length();
  return len;
}

// True when some union edge of the given kind runs through p.
bool EdgeKindAt(const UnionMap& map, const Vec2& p, EdgeKind kind) {
  for (const auto& poly : map.Labelled())
    for (std::size_t i = 0; i < poly.outer.vertices.size(); ++i)
      if (poly.outer.kinds[i] == kind &&
          geometry::DistanceToSegment(p, geometry::Edge(poly.outer.vertices, i)) < 1e-6)
        return true;
  return false;
}

void ExpectRingsSimple(const UnionMap& map) {
  for (const auto& poly : map.Explored()) {
    EXPECT_TRUE(geometry::IsSimple(poly.outer));
    EXPECT_TRUE(geometry::IsCounterClockwise(poly.outer));
    for (const auto& h : poly.holes) {
      EXPECT_TRUE(geometry::IsSimple(h));
      EXPECT_FALSE(geometry::IsCounterClockwise(h));
    }
  }
}

TEST(UnionMapTest, TwoOverlappingSquaresLoseTheirSharedFreeEdges) {
  UnionMap map;
  ASSERT_EQ(map.Add(Rect(0, 0, 2, 2), 1), AddStatus::kAdded);
  ASSERT_EQ(map.Add(Rect(1, 1, 3, 3), 2), AddStatus::kAdded);
  EXPECT_EQ(map.PendingCount(), 2u);
  EXPECT_NEAR(map.ExploredArea(), 7.0, 1e-9);
  EXPECT_EQ(map.PendingCount(), 0u);
  ASSERT_EQ(map.Explored().size(), 1u);
  EXPECT_EQ(map.Explored()[0].outer.size(), 8u);
  // The parts of each square's edges inside the other square are gone: perimeter 12 remains.
  EXPECT_NEAR(FreeLength(map), 12.0, 1e-9);
  EXPECT_FALSE(EdgeKindAt(map, {1.5, 2.0}, EdgeKind::kFree));  // inside the second square
  EXPECT_TRUE(EdgeKindAt(map, {0.5, 2.0}, EdgeKind::kFree));
  // One closed FREE ring: a single chain around the whole boundary.
  ASSERT_EQ(map.FreeEdges().size(), 1u);
  EXPECT_NEAR(map.FreeEdges()[0].length_m, 12.0, 1e-9);
  ExpectRingsSimple(map);
}

TEST(UnionMapTest, FullEdgeStaysFullAndFreeChainsSplitAtIt) {
  UnionMap map;
  const std::vector<EdgeKind> bottom_full{EdgeKind::kFull, EdgeKind::kFree, EdgeKind::kFree,
                                          EdgeKind::kFree};
  map.Add(Rect(0, 0, 2, 2, bottom_full), 1);
  map.Add(Rect(1, -0.0, 3, 1), 2);  // shares y = 0 from x = 1 to 3, all FREE
  EXPECT_NEAR(map.ExploredArea(), 5.0, 1e-9);
  // The wall y = 0, 0 <= x <= 2 stays FULL, also where the FREE edge of region 2 lies on it.
  EXPECT_NEAR(FullLength(map), 2.0, 1e-9);
  EXPECT_TRUE(EdgeKindAt(map, {1.5, 0.0}, EdgeKind::kFull));
  EXPECT_TRUE(EdgeKindAt(map, {2.5, 0.0}, EdgeKind::kFree));
  ASSERT_EQ(map.FreeEdges().size(), 1u);
  const FreeEdge& e = map.FreeEdges()[0];
  EXPECT_NEAR((e.chain.front() - Vec2(2, 0)).norm(), 0.0, 1e-9);
  EXPECT_NEAR((e.chain.back() - Vec2(0, 0)).norm(), 0.0, 1e-9);
  EXPECT_NEAR(e.length_m, 1 + 1 + 1 + 1 + 2 + 2, 1e-9);
  ExpectRingsSimple(map);
}

TEST(UnionMapTest, RegionWithHoleKeepsTheHoleAndItsLabels) {
  LabelledPolygon ring = Rect(0, 0, 4, 4);
  geometry::LabelledRing hole;
  hole.vertices = {{1, 1}, {1, 3}, {3, 3}, {3, 1}};  // clockwise
  hole.kinds.assign(4, EdgeKind::kFull);
  ring.holes.push_back(hole);
  UnionMap map;
  ASSERT_EQ(map.Add(ring, 1), AddStatus::kAdded);
  EXPECT_NEAR(map.ExploredArea(), 12.0, 1e-9);
  ASSERT_EQ(map.Explored().size(), 1u);
  ASSERT_EQ(map.Explored()[0].holes.size(), 1u);
  EXPECT_NEAR(FullLength(map), 8.0, 1e-9);
  // A second region covering part of the hole cuts it.
  map.Add(Rect(0.5, 0.5, 2, 2), 2);
  EXPECT_NEAR(map.ExploredArea(), 13.0, 1e-9);
  EXPECT_NEAR(FullLength(map), 6.0, 1e-9);
  ExpectRingsSimple(map);
}

TEST(UnionMapTest, DisjointRegionsGiveTwoPolygonsAndIdsStayStable) {
  UnionMap map;
  map.Add(Rect(0, 0, 1, 1), 1);
  map.Add(Rect(5, 0, 6, 1), 2);
  ASSERT_EQ(map.FreeEdges().size(), 2u);
  const auto first = map.FreeEdges();
  EXPECT_NE(first[0].id, first[1].id);
  map.Add(Rect(5, 0, 6, 1), 2);  // the same region again changes nothing
  ASSERT_EQ(map.FreeEdges().size(), 2u);
  EXPECT_EQ(map.FreeEdges()[0].id, first[0].id);
  EXPECT_EQ(map.FreeEdges()[1].id, first[1].id);
  EXPECT_EQ(map.FreeEdges()[1].robot_id, 2u);
  EXPECT_EQ(map.RegionCount(), 3u);
}

TEST(UnionMapTest, ShortFreeEdgesAreReportedApart) {
  UnionMapOptions options;
  options.min_free_edge_m = 0.5;
  UnionMap map(options);
  // A FULL square with a 0.2 m FREE gap on its top edge.
  LabelledPolygon p;
  p.outer.vertices = {{0, 0}, {2, 0}, {2, 2}, {1.1, 2}, {0.9, 2}, {0, 2}};
  p.outer.kinds = {EdgeKind::kFull, EdgeKind::kFull, EdgeKind::kFull,
                   EdgeKind::kFree, EdgeKind::kFull, EdgeKind::kFull};
  map.Add(p, 1);
  EXPECT_TRUE(map.FreeEdges().empty());
  ASSERT_EQ(map.ShortFreeEdges().size(), 1u);
  EXPECT_NEAR(map.ShortFreeEdges()[0].length_m, 0.2, 1e-9);
  EXPECT_NEAR((map.ShortFreeEdges()[0].Midpoint() - Vec2(1.0, 2.0)).norm(), 0.0, 1e-9);
}

TEST(UnionMapTest, NearlyCollinearZigzagIsSimplified) {
  UnionMap map;
  // Many overlapping strips whose FULL bottom walls differ by sub-millimetre noise.
  for (int i = 0; i < 40; ++i) {
    const double dy = 0.0004 * std::sin(i * 1.7);
    map.Add(Rect(0.1 * i, dy, 0.1 * i + 1.0, 1.0,
                 {EdgeKind::kFull, EdgeKind::kFree, EdgeKind::kFree, EdgeKind::kFree}),
            1);
  }
  ASSERT_EQ(map.Explored().size(), 1u);
  EXPECT_LE(map.Explored()[0].outer.size(), 8u) << "exact union had "
                                               << map.Stats().last_exact_vertices;
  EXPECT_NEAR(FullLength(map), 4.9, 0.02);
  EXPECT_EQ(map.Stats().unlabelled_pieces, 0u);
  ExpectRingsSimple(map);
}

TEST(UnionMapTest, SquaresSharingAnEdgeMergeAndTheSharedEdgeGoes) {
  UnionMap map;
  map.Add(Rect(0, 0, 1, 1, std::vector<EdgeKind>(4, EdgeKind::kFull)), 1);
  map.Add(Rect(1, 0, 2, 1), 2);  // its left edge lies on the first square's FULL right edge
  map.Add(Rect(2, 1, 3, 2), 3);  // touches the second square at the vertex (2, 1) only
  EXPECT_NEAR(map.ExploredArea(), 3.0, 1e-9);
  // The shared edge x = 1 is inside the union now; the first square's other walls stay.
  EXPECT_NEAR(FullLength(map), 3.0, 1e-9);
  EXPECT_FALSE(EdgeKindAt(map, {1.0, 0.5}, EdgeKind::kFull));
  EXPECT_FALSE(EdgeKindAt(map, {1.0, 0.5}, EdgeKind::kFree));
  ExpectRingsSimple(map);
}

// Random star-shaped regions with random labels, in odd batches: the exact union's area
// agrees with Clipper's union of the same polygons, and every ring is simple.
TEST(UnionMapTest, RandomRegionsAgreeWithClipper) {
  Rng rng = MakeRng(11);
  std::uniform_real_distribution<double> centre(0.0, 10.0), radius(0.5, 3.0), u01(0.0, 1.0);
  UnionMapOptions options;
  options.max_batch = 7;
  options.simplify_tolerance_m = 0.0;
  options.carve_to_m = 0.0;  // the plain union (carving: the tests below)
  UnionMap map(options);
  geometry::MultiPolygon all;
  std::vector<LabelledPolygon> inputs;
  for (int k = 0; k < 60; ++k) {
    LabelledPolygon p;
    const Vec2 c(centre(rng), centre(rng));
    const int n = 5 + int(u01(rng) * 20);
    for (int i = 0; i < n; ++i) {
      const double a = 2.0 * M_PI * (i + 0.8 * u01(rng)) / n;
      p.outer.vertices.push_back(c + radius(rng) * Vec2(std::cos(a), std::sin(a)));
      p.outer.kinds.push_back(u01(rng) < 0.5 ? EdgeKind::kFull : EdgeKind::kFree);
    }
    ASSERT_EQ(map.Add(p, 1), AddStatus::kAdded);
    all.push_back(geometry::ToPolygon(p));
    inputs.push_back(p);
  }
  EXPECT_NEAR(map.ExploredArea(), geometry::Area(geometry::Union(all)), 1e-3);
  EXPECT_EQ(map.Stats().unlabelled_pieces, 0u);
  EXPECT_EQ(map.Stats().batches, 9u);
  ExpectRingsSimple(map);
  // Every union edge lies on an input edge (up to the 1e-5 m grid of the cleaning); FULL
  // exactly where some FULL input edge is.
  for (const auto& poly : map.Labelled())
    for (std::size_t i = 0; i < poly.outer.vertices.size(); ++i) {
      const Vec2 mid = geometry::Edge(poly.outer.vertices, i).Midpoint();
      bool on_full = false, on_any = false;
      for (const auto& in : inputs)
        for (std::size_t j = 0; j < in.outer.vertices.size(); ++j)
          if (geometry::DistanceToSegment(mid, geometry::Edge(in.outer.vertices, j)) < 3e-5) {
            on_any = true;
            on_full = on_full || in.outer.kinds[j] == EdgeKind::kFull;
          }
      EXPECT_TRUE(on_any);
      EXPECT_EQ(poly.outer.kinds[i] == EdgeKind::kFull, on_full) << "edge " << i;
    }
}

// A far view claims a room free over a thin wall at x = 5 (it fell between two beams); a
// later view from beside it sees the wall's face as a FULL edge.
constexpr double kWallX = 5.0;
LabelledPolygon FarView() { return Rect(0, 0, 10, 4); }
LabelledPolygon CloseView() {
  return Rect(2, 0, kWallX, 4, {EdgeKind::kFree, EdgeKind::kFull, EdgeKind::kFree, EdgeKind::kFree});
}
const Vec2 kCloseViewpoint(3.5, 2.0);  // 2.5 m from the wall's ends

TEST(UnionMapTest, AWallSeenLaterTakesBackTheFreeSpaceClaimedOverIt) {
  const UnionMapOptions options;
  UnionMap map(options);
  map.Add(FarView(), 1);
  map.Add(CloseView(), 2, kCloseViewpoint);
  // The strip from carve_from_m to carve_to_m behind the face is cut out across the room.
  const double depth = options.carve_to_m - options.carve_from_m;
  ASSERT_GT(depth, 0.0);
  EXPECT_NEAR(map.ExploredArea(), 40.0 - 4.0 * depth, 1e-6);
  EXPECT_EQ(map.Explored().size(), 2u);
  EXPECT_TRUE(EdgeKindAt(map, {kWallX + options.carve_from_m, 2.0}, EdgeKind::kFull));
  EXPECT_TRUE(EdgeKindAt(map, {kWallX + options.carve_to_m, 2.0}, EdgeKind::kFull));
  ExpectRingsSimple(map);
  // The same in the other order: a batch's strips are cut after its regions are joined.
  UnionMap both(options);
  both.Add(CloseView(), 2, kCloseViewpoint);
  both.Add(FarView(), 1);
  EXPECT_NEAR(both.ExploredArea(), 40.0 - 4.0 * depth, 1e-6);
}

TEST(UnionMapTest, WithoutCarvingTheFreeSpaceOverTheWallStays) {
  UnionMapOptions options;
  options.carve_to_m = 0.0;
  UnionMap map(options);
  map.Add(FarView(), 1);
  map.Add(CloseView(), 2, kCloseViewpoint);
  EXPECT_NEAR(map.ExploredArea(), 40.0, 1e-9);
  EXPECT_EQ(map.Explored().size(), 1u);
  EXPECT_FALSE(EdgeKindAt(map, {kWallX, 2.0}, EdgeKind::kFull));
}

TEST(UnionMapTest, AWallSeenFromFarOrFromNowhereCutsNothing) {
  UnionMap far, nowhere;
  far.Add(FarView(), 1);
  far.Add(CloseView(), 2, Vec2(2.0, 2.0));  // 3.6 m from the wall's ends, beyond carve_range_m
  nowhere.Add(FarView(), 1);
  nowhere.Add(CloseView(), 2);
  EXPECT_NEAR(far.ExploredArea(), 40.0, 1e-9);
  EXPECT_NEAR(nowhere.ExploredArea(), 40.0, 1e-9);
  UnionMap farther(UnionMapOptions{.carve_range_m = 4.0});
  farther.Add(FarView(), 1);
  farther.Add(CloseView(), 2, Vec2(2.0, 2.0));
  EXPECT_LT(farther.ExploredArea(), 40.0 - 0.1);
}

TEST(UnionMapTest, AWallAtTheMapsBorderChangesNothing) {
  // The usual case: the face lies on the union's boundary, nothing of the map is behind it.
  UnionMap carved, plain(UnionMapOptions{.carve_to_m = 0.0});
  for (UnionMap* map : {&carved, &plain}) {
    map->Add(CloseView(), 2, kCloseViewpoint);
    map->Add(Rect(3, 1, kWallX, 3, {EdgeKind::kFree, EdgeKind::kFull, EdgeKind::kFree, EdgeKind::kFree}),
             2, Vec2(4.0, 2.0));
  }
  EXPECT_NEAR(carved.ExploredArea(), plain.ExploredArea(), 1e-12);
  EXPECT_EQ(carved.Labelled()[0].outer.vertices.size(), plain.Labelled()[0].outer.vertices.size());
  EXPECT_NEAR(FullLength(carved), 4.0, 1e-9);
}

TEST(UnionMapTest, AFullEdgeShorterThanTheCarveMinimumCutsNothing) {
  UnionMapOptions options;
  options.carve_min_edge_m = 4.5;  // the close view's face is 4 m long
  UnionMap map(options);
  map.Add(FarView(), 1);
  map.Add(CloseView(), 2, kCloseViewpoint);
  EXPECT_NEAR(map.ExploredArea(), 40.0, 1e-9);
}

TEST(UnionMapTest, ALaterViewOverTheCutClaimsItAgain) {
  // The union takes the latest word: a region integrated after the wall covers the strip.
  UnionMap map;
  map.Add(FarView(), 1);
  map.Add(CloseView(), 2, kCloseViewpoint);
  map.Flush();
  ASSERT_LT(map.ExploredArea(), 40.0 - 0.1);
  map.Add(FarView(), 1);
  EXPECT_NEAR(map.ExploredArea(), 40.0, 1e-9);
  EXPECT_EQ(map.Explored().size(), 1u);
}

TEST(UnionMapTest, BadInputIsRejectedWithAStatus) {
  UnionMap map;
  EXPECT_EQ(map.Add(LabelledPolygon{}, 1), AddStatus::kEmpty);
  LabelledPolygon cw = Rect(0, 0, 1, 1);
  std::reverse(cw.outer.vertices.begin(), cw.outer.vertices.end());
  EXPECT_EQ(map.Add(cw, 1), AddStatus::kInvalidPolygon);
  LabelledPolygon bowtie = Rect(0, 0, 1, 1);
  std::swap(bowtie.outer.vertices[1], bowtie.outer.vertices[2]);
  EXPECT_EQ(map.Add(bowtie, 1), AddStatus::kInvalidPolygon);
  LabelledPolygon nan = Rect(0, 0, 1, 1);
  nan.outer.vertices[0].x() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(map.Add(nan, 1), AddStatus::kInvalidPolygon);
  LabelledPolygon labels = Rect(0, 0, 1, 1);
  labels.outer.kinds.pop_back();
  EXPECT_EQ(map.Add(labels, 1), AddStatus::kInvalidPolygon);
  LabelledPolygon outside_hole = Rect(0, 0, 1, 1);
  outside_hole.holes.push_back({{{5, 5}, {5, 6}, {6, 6}, {6, 5}}, std::vector<EdgeKind>(4)});
  EXPECT_EQ(map.Add(outside_hole, 1), AddStatus::kInvalidPolygon);
  LabelledPolygon huge = Rect(0, 0, 1e9, 1);
  EXPECT_EQ(map.Add(huge, 1), AddStatus::kInvalidPolygon);
  EXPECT_EQ(map.Add(Rect(0, 0, 1, 1), 1, Vec2(std::numeric_limits<double>::infinity(), 0.0)),
            AddStatus::kInvalidPolygon);
  EXPECT_EQ(map.RegionCount(), 0u);
  EXPECT_TRUE(map.Explored().empty());
  EXPECT_TRUE(map.FreeEdges().empty());
  EXPECT_EQ(map.ExploredArea(), 0.0);
  UnionMapOptions bad;
  bad.min_free_edge_m = -1.0;
  EXPECT_THROW(UnionMap{bad}, std::invalid_argument);
  bad = {};
  bad.max_batch = 0;
  EXPECT_THROW(UnionMap{bad}, std::invalid_argument);
  bad = {};
  bad.carve_to_m = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(UnionMap{bad}, std::invalid_argument);
  bad = {};
  bad.carve_from_m = -0.01;
  EXPECT_THROW(UnionMap{bad}, std::invalid_argument);
}

}  // namespace
}  // namespace fleetmap::map
