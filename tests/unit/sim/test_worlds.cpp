#include "tests/unit/sim/test_worlds.hpp"

#include <algorithm>
#include <cmath>
#include <random>

#include "shared/common/rng.hpp"

namespace fleetmap::sim::testing {

using geometry::Vec2;

geometry::Polygon WallBox(const Vec2& a, const Vec2& b, double thickness) {
  const Vec2 d = (b - a).normalized();
  const Vec2 n(-d.y(), d.x());
  const double h = 0.5 * thickness;
  // Extend along the wall too, so that boxes overlap at corners like KTH's walls.
  const Vec2 a2 = a - h * d, b2 = b + h * d;
  return {{a2 - h * n, b2 - h * n, b2 + h * n, a2 + h * n}, {}};
}

world::World SquareRoom(double side, double thickness) {
  world::World w;
  w.name = "square";
  const double t = thickness;
  geometry::Polygon room;
  room.outer = {{-t, -t}, {side + t, -t}, {side + t, side + t}, {-t, side + t}};
  room.holes.push_back({{0, 0}, {0, side}, {side, side}, {side, 0}});  // clockwise
  w.obstacles.push_back(room);
  w.bounds.Expand(Vec2(-t, -t));
  w.bounds.Expand(Vec2(side + t, side + t));
  return w;
}

namespace {

// Adds the wall a-b (axis-aligned), leaving a door gap of `door` metres at a random place.
void AddWall(world::World& w, const Vec2& a, const Vec2& b, double door, Rng& rng) {
  const double len = (b - a).norm();
  if (door <= 0.0 || len < door + 0.6) {
    w.obstacles.push_back(WallBox(a, b, 0.1));
    return;
  }
  std::uniform_real_distribution<double> where(0.3, len - door - 0.3);
  const double s = where(rng);
  const Vec2 d = (b - a) / len;
  w.obstacles.push_back(WallBox(a, a + s * d, 0.1));
  w.obstacles.push_back(WallBox(a + (s + door) * d, b, 0.1));
}

std::vector<double> Cuts(int n, double lo, double hi, Rng& rng) {
  std::uniform_real_distribution<double> size(lo, hi);
  std::vector<double> cuts{0.0};
  for (int i = 0; i < n; ++i) cuts.push_back(cuts.back() + size(rng));
  return cuts;
}

}  // namespace

world::World RandomFloor(int rows, int cols, std::uint64_t seed) {
  Rng rng = MakeRng(seed);
  world::World w;
  w.name = "random_floor";
  const std::vector<double> xs = Cuts(cols, 2.5, 7.0, rng), ys = Cuts(rows, 2.5, 7.0, rng);
  for (int r = 0; r <= rows; ++r)
    for (int c = 0; c < cols; ++c) {
      const bool outer = r == 0 || r == rows;
      AddWall(w, {xs[c], ys[r]}, {xs[c + 1], ys[r]}, outer ? 0.0 : 0.9, rng);
    }
  for (int c = 0; c <= cols; ++c)
    for (int r = 0; r < rows; ++r) {
      const bool outer = c == 0 || c == cols;
      AddWall(w, {xs[c], ys[r]}, {xs[c], ys[r + 1]}, outer ? 0.0 : 0.9, rng);
    }
  std::uniform_real_distribution<double> ux(0.5, xs.back() - 0.5), uy(0.5, ys.back() - 0.5);
  for (int k = 0; k < rows * cols / 4; ++k) {
    const Vec2 p(ux(rng), uy(rng));
    w.obstacles.push_back({{p + Vec2(-0.15, -0.15), p + Vec2(0.15, -0.15), p + Vec2(0.15, 0.15),
                            p + Vec2(-0.15, 0.15)}, {}});
  }
  w.bounds.Expand(Vec2(-0.2, -0.2));
  w.bounds.Expand(Vec2(xs.back() + 0.2, ys.back() + 0.2));
  return w;
}

double BruteForceCast(const std::vector<geometry::Segment>& segments, const Vec2& origin,
                      double bearing_rad, double max_range) {
  const Vec2 dir(std::cos(bearing_rad), std::sin(bearing_rad));
  double best = max_range;
  for (const geometry::Segment& s : segments) {
    const auto hit = geometry::RayHit(origin, dir, s);
    if (hit && *hit < best) best = *hit;
  }
  return best;
}

}  // namespace fleetmap::sim::testing
