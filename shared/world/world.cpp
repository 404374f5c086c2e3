#include "shared/world/world.hpp"

namespace fleetmap::world {

namespace {
void AppendRing(const geometry::Ring& ring, std::vector<geometry::Segment>& out) {
  if (ring.size() < 2) return;
  for (std::size_t i = 0; i < ring.size(); ++i) out.push_back(geometry::Edge(ring, i));
}
}  // namespace

std::vector<geometry::Segment> World::Segments() const {
  std::vector<geometry::Segment> segments;
  for (const geometry::Polygon& polygon : obstacles) {
    AppendRing(polygon.outer, segments);
    for (const geometry::Ring& hole : polygon.holes) AppendRing(hole, segments);
  }
  return segments;
}

}  // namespace fleetmap::world
