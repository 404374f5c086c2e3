#pragma once
// Text exports of the multi-representational map (issue 3 sec. 1): the whole map as JSON
// (what `fleetmap explore` writes as map.json) and as GeoJSON (RFC 7946 FeatureCollection, for
// GIS viewers). Pure functions returning strings; callers write the files.
#include <string>

#include "shared/map/landmark_map.hpp"
#include "shared/map/roadmap.hpp"
#include "shared/map/union_map.hpp"

namespace fleetmap::map_io {

// {"format": "fleetmap-map", "format_version": 1, "explored_area_m2", "regions_integrated",
//  "polygons": [{"robot_id", "outer": {"vertices": [[x, y], ...], "kinds": ["FULL" | "FREE"]},
//                "holes": [...]}],
//  "free_edges" and "short_free_edges": [{"id", "robot_id", "length_m", "chain": [[x, y]]}],
//  "landmarks": [{"id", "class", "probability", "position": [x, y], "observations"}],
//  "roadmap": {"milestones": [{"id", "robot_id", "pose": [x, y, theta]}],
//              "links": [{"from", "to", "length_m", "path": [[x, y], ...]}]}}
// `indent` < 0 gives one line.
std::string ToJson(const map::UnionMap& map, const map::LandmarkMap& landmarks,
                   const map::Roadmap& roadmap, int indent = 1);

// A FeatureCollection in the map's own frame (metres, not WGS 84 degrees): Polygon features
// (kind "explored", outer counter-clockwise and holes clockwise as RFC 7946 asks, rings
// closed), LineStrings of kind "full_edge" (maximal FULL chains), "free_edge" (with id,
// length_m, robot_id) and "roadmap" (links), Points of kind "landmark" and "milestone".
std::string ToGeoJson(const map::UnionMap& map, const map::LandmarkMap& landmarks,
                      const map::Roadmap& roadmap);

}  // namespace fleetmap::map_io
