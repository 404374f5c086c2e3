#include "shared/map/map_update.hpp"

namespace fleetmap::map {

messages::MapUpdate BuildMapUpdate(const UnionMap& map, const LandmarkMap& landmarks,
                                   const Roadmap& roadmap, std::uint64_t version, double stamp) {
  messages::MapUpdate out;
  out.version = version;
  out.stamp = stamp;
  const auto& robots = map.PolygonRobots();
  for (std::size_t i = 0; i < map.Labelled().size(); ++i)
    out.polygons.push_back({map.Labelled()[i], robots[i]});
  out.landmarks = landmarks.ToMessages();
  out.milestones = roadmap.MilestonePoses();
  out.roadmap = roadmap.ToMessages();
  return out;
}

}  // namespace fleetmap::map
