// ErosionTiles / ErodeTiled (shared/geometry/tiled_erosion.hpp): the erosion tile by tile
// must be Offset's region (up to the grid's rounding), keep no seams where it crosses a tile
// line, and give with kept tiles exactly what a fresh erosion gives (vertex for vertex, in the
// same order), whatever changed.
#include "shared/geometry/tiled_erosion.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <stdexcept>
#include <vector>

#include "shared/geometry/polygon_ops.hpp"

namespace fleetmap::geometry {
namespace {

constexpr double kRadius = 0.3;

Polygon Box(double x0, double y0, double x1, double y1) {
  return Polygon{{{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}, {}};
}

Polygon Disc(Vec2 c, double r, int n = 40) {
  Polygon p;
  for (int k = 0; k < n; ++k) {
    const double a = 2.0 * std::numbers::pi * k / n;
    p.outer.push_back(c + r * Vec2(std::cos(a), std::sin(a)));
  }
  return p;
}

std::size_t VertexCount(const MultiPolygon& m) {
  std::size_t n = 0;
  for (const Polygon& p : m) {
    n += p.outer.size();
    for (const Ring& h : p.holes) n += h.size();
  }
  return n;
}

std::vector<std::pair<double, double>> SortedVertices(const MultiPolygon& m) {
  std::vector<std::pair<double, double>> v;
  for (const Polygon& p : m) {
    for (const Vec2& q : p.outer) v.emplace_back(q.x(), q.y());
    for (const Ring& h : p.holes)
      for (const Vec2& q : h) v.emplace_back(q.x(), q.y());
  }
  std::sort(v.begin(), v.end());
  return v;
}

// A floor of 50 x 34 m: rooms along a corridor, doors, pillars (holes), a wall with an edge on
// the tile line x = 12 and a corner on the tile corner (24, 12), a ragged border of discs.
MultiPolygon Floor() {
  MultiPolygon parts{Box(0, 10, 50, 14), Box(12, 0, 24, 12), Box(2, 14.5, 10, 30),
                     Box(5, 13.9, 6.5, 14.6), Box(24, 14, 36, 34)};
  for (int k = 0; k < 9; ++k) parts.push_back(Disc({38.0 + 1.3 * k, 20.0 + 0.7 * k}, 3.1));
  MultiPolygon floor = Union(parts);
  MultiPolygon pillars{Box(14, 2, 15, 3), Box(18, 5, 19.5, 6.2), Box(28, 20, 29, 23)};
  pillars.push_back(Disc({30, 28}, 0.6, 12));
  return Difference(floor, pillars);
}

// The region both ways: what one has and the other has not.
double SymmetricDifference(const MultiPolygon& a, const MultiPolygon& b) {
  return Area(Difference(a, b)) + Area(Difference(b, a));
}

TEST(TiledErosionTest, IsOffsetsRegionWithoutSeams) {
  const MultiPolygon floor = Floor();
  const MultiPolygon offset = Offset(floor, -kRadius);
  for (const double tile : {12.0, 5.0, 2.0}) {
    ErosionOptions options;
    options.tile_m = tile;
    ErosionTiles tiles;
    const MultiPolygon tiled = tiles.Erode(floor, kRadius, options);
    EXPECT_TRUE(tiles.LastStitched()) << tile;
    EXPECT_EQ(tiled.size(), offset.size()) << tile;
    EXPECT_NEAR(Area(tiled), Area(offset), 1e-4) << tile;
    EXPECT_LT(SymmetricDifference(tiled, offset), 1e-3) << tile;
    // A seam would add a vertex at every crossing of a tile line (hundreds at 2 m).
    const double extra = std::abs(static_cast<double>(VertexCount(tiled)) -
                                  static_cast<double>(VertexCount(offset)));
    EXPECT_LE(extra, 0.01 * static_cast<double>(VertexCount(offset))) << tile;
  }
}

TEST(TiledErosionTest, RandomScenesMatchOffset) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-30.0, 30.0), size(0.5, 9.0);
  for (int scene = 0; scene < 6; ++scene) {
    MultiPolygon parts;
    for (int k = 0; k < 25; ++k) {
      const Vec2 c(u(rng), u(rng));
      parts.push_back(k % 3 == 0 ? Disc(c, 0.5 * size(rng), 17)
                                 : Box(c.x(), c.y(), c.x() + size(rng), c.y() + size(rng)));
    }
    const MultiPolygon m = Union(parts);
    const MultiPolygon offset = Offset(m, -kRadius);
    const MultiPolygon tiled = ErodeTiled(m, kRadius);
    EXPECT_EQ(tiled.size(), offset.size()) << scene;
    EXPECT_NEAR(Area(tiled), Area(offset), 1e-4) << scene;
    EXPECT_LT(SymmetricDifference(tiled, offset), 1e-3) << scene;
  }
}

// A map grown by discs along a walk, cut back now and then, and once replaced by a far
// building: each erosion from kept tiles must be the fresh one, vertex for vertex.
TEST(TiledErosionTest, KeptTilesGiveTheFreshRegionWhateverChanged) {
  std::mt19937_64 rng(3);
  std::normal_distribution<double> step(0.0, 2.5);
  ErosionTiles tiles;
  MultiPolygon map;
  Vec2 at(0.0, 0.0);
  std::size_t reused = 0;
  for (int k = 0; k < 40; ++k) {
    if (k == 30) {
      map = Union(MultiPolygon{Box(200, 200, 230, 220)});  // the old map gone, a new one
    } else if (k % 7 == 6) {
      map = Difference(map, {Disc(at, 2.0, 16)});
    } else {
      at += Vec2(step(rng), step(rng));
      map = Union(map, {Disc(at, 6.0, 48)});
    }
    const MultiPolygon warm = tiles.Erode(map, kRadius);
    EXPECT_TRUE(tiles.LastStitched()) << "step " << k;
    const MultiPolygon fresh = ErodeTiled(map, kRadius);
    ASSERT_EQ(warm.size(), fresh.size()) << "step " << k;
    for (std::size_t i = 0; i < warm.size(); ++i) {
      ASSERT_EQ(warm[i].outer, fresh[i].outer) << "step " << k;
      ASSERT_EQ(warm[i].holes, fresh[i].holes) << "step " << k;
    }
    reused += tiles.LastBoundaryTiles() - tiles.LastRecomputedTiles();
    if (k > 0 && k != 30) {
      EXPECT_LT(tiles.LastRecomputedTiles(), tiles.LastBoundaryTiles()) << k;
    }
  }
  EXPECT_GT(reused, 100u);
}

// A long diagonal edge visits the tiles along it, not every tile of its bounding box (15,625
// here), and the region is still Offset's.
TEST(TiledErosionTest, LongDiagonalEdgesVisitOnlyTheTilesAlongThem) {
  const MultiPolygon wedge{Polygon{{{0, 0}, {1500, 1500}, {0, 60}}, {}}};
  ErosionTiles tiles;
  const MultiPolygon tiled = tiles.Erode(wedge, kRadius);
  EXPECT_LT(tiles.LastBoundaryTiles(), 3000u);
  EXPECT_NEAR(Area(tiled), Area(Offset(wedge, -kRadius)), 1e-3);
}

TEST(TiledErosionTest, EmptyThinAndBadInput) {
  EXPECT_TRUE(ErodeTiled({}, kRadius).empty());
  EXPECT_TRUE(ErodeTiled({Box(0, 0, 10, 0.5)}, kRadius).empty());  // thinner than 2 r
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(ErodeTiled({Box(0, 0, 1, 1)}, nan), std::invalid_argument);
  EXPECT_THROW(ErodeTiled({Box(0, 0, 1, 1)}, 0.0), std::invalid_argument);
  ErosionOptions bad;
  bad.tile_m = 0.0;
  EXPECT_THROW(ErodeTiled({Box(0, 0, 1, 1)}, kRadius, bad), std::invalid_argument);
  bad = {};
  bad.arc_tolerance_m = -1.0;
  EXPECT_THROW(ErodeTiled({Box(0, 0, 1, 1)}, kRadius, bad), std::invalid_argument);
  // A failed call forgets the kept tiles; the next is a fresh erosion.
  ErosionTiles tiles;
  tiles.Erode(Floor(), kRadius);
  EXPECT_THROW(tiles.Erode(Floor(), nan), std::invalid_argument);
  EXPECT_EQ(SortedVertices(tiles.Erode(Floor(), kRadius)),
            SortedVertices(ErodeTiled(Floor(), kRadius)));
  EXPECT_EQ(tiles.LastRecomputedTiles(), tiles.LastBoundaryTiles());
}

}  // namespace
}  // namespace fleetmap::geometry
