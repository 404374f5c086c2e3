#pragma once
// The MapUpdate message (ARCHITECTURE.md topic fleetmap/planner/map) built from the three
// parts of the multi-representational map: labelled union polygons, landmarks, roadmap.
#include <cstdint>

#include "shared/map/landmark_map.hpp"
#include "shared/map/roadmap.hpp"
#include "shared/map/union_map.hpp"
#include "shared/messages/messages.hpp"

namespace fleetmap::map {

// One MapPolygon per labelled union polygon (robot_id: UnionMap::PolygonRobots()), the
// landmarks and the roadmap as they are.
messages::MapUpdate BuildMapUpdate(const UnionMap& map, const LandmarkMap& landmarks,
                                   const Roadmap& roadmap, std::uint64_t version, double stamp);

}  // namespace fleetmap::map
