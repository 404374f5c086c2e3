#include "shared/map_io/map_export.hpp"

#include <nlohmann/json.hpp>

namespace fleetmap::map_io {

namespace {

using nlohmann::json;
using geometry::EdgeKind;

json Xy(const geometry::Vec2& p) { return json::array({p.x(), p.y()}); }

json Points(const std::vector<geometry::Vec2>& pts) {
  json out = json::array();
  for (const auto& p : pts) out.push_back(Xy(p));
  return out;
}

json RingJson(const geometry::LabelledRing& ring) {
  json kinds = json::array();
  for (EdgeKind k : ring.kinds) kinds.push_back(geometry::ToString(k));
  return {{"vertices", Points(ring.vertices)}, {"kinds", kinds}};
}

json FreeEdgesJson(const std::vector<map::FreeEdge>& edges) {
  json out = json::array();
  for (const auto& e : edges)
    out.push_back({{"id", e.id}, {"robot_id", e.robot_id}, {"length_m", e.length_m},
                   {"chain", Points(e.chain)}});
  return out;
}

json Feature(json geometry_json, json properties) {
  return {{"type", "Feature"}, {"geometry", std::move(geometry_json)},
          {"properties", std::move(properties)}};
}

json LineString(const std::vector<geometry::Vec2>& pts) {
  return {{"type", "LineString"}, {"coordinates", Points(pts)}};
}

json ClosedRing(const geometry::Ring& ring) {
  json out = Points(ring);
  if (!ring.empty()) out.push_back(Xy(ring.front()));
  return out;
}

// Maximal runs of FULL edges of one ring, as polylines.
void FullChains(const geometry::LabelledRing& ring, std::vector<std::vector<geometry::Vec2>>& out) {
  const std::size_t n = ring.vertices.size();
  std::size_t start = 0;
  while (start < n && ring.kinds[(start + n - 1) % n] == EdgeKind::kFull) ++start;
  if (start == n) {  // all FULL: one closed chain
    std::vector<geometry::Vec2> closed = ring.vertices;
    if (n > 0) closed.push_back(ring.vertices.front());
    out.push_back(std::move(closed));
    return;
  }
  std::vector<geometry::Vec2> current;
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t i = (start + k) % n;
    if (ring.kinds[i] != EdgeKind::kFull) {
      if (!current.empty()) out.push_back(std::move(current));
      current.clear();
      continue;
    }
    if (current.empty()) current.push_back(ring.vertices[i]);
    current.push_back(ring.vertices[(i + 1) % n]);
  }
  if (!current.empty()) out.push_back(std::move(current));
}

json RoadmapJson(const map::Roadmap& roadmap) {
  json milestones = json::array(), links = json::array();
  for (const auto& m : roadmap.Milestones())
    milestones.push_back({{"id", m.id}, {"robot_id", m.robot_id},
                          {"pose", json::array({m.pose.x, m.pose.y, m.pose.theta})}});
  for (const auto& l : roadmap.Links())
    links.push_back({{"from", l.from}, {"to", l.to}, {"length_m", l.length_m},
                     {"path", Points(l.path)}});
  return {{"milestones", milestones}, {"links", links}};
}

}  // namespace

std::string ToJson(const map::UnionMap& map, const map::LandmarkMap& landmarks,
                   const map::Roadmap& roadmap, int indent) {
  json polygons = json::array();
  const auto& robots = map.PolygonRobots();
  for (std::size_t i = 0; i < map.Labelled().size(); ++i) {
    const auto& p = map.Labelled()[i];
    json holes = json::array();
    for (const auto& h : p.holes) holes.push_back(RingJson(h));
    polygons.push_back({{"robot_id", robots[i]}, {"outer", RingJson(p.outer)}, {"holes", holes}});
  }
  json marks = json::array();
  for (const auto& l : landmarks.Landmarks())
    marks.push_back({{"id", l.id}, {"class", l.class_name}, {"probability", l.probability},
                     {"position", Xy(l.position)}, {"observations", l.observations}});
  const json doc = {{"format", "fleetmap-map"},
                    {"format_version", 1},
                    {"explored_area_m2", map.ExploredArea()},
                    {"regions_integrated", map.RegionCount()},
                    {"polygons", polygons},
                    {"free_edges", FreeEdgesJson(map.FreeEdges())},
                    {"short_free_edges", FreeEdgesJson(map.ShortFreeEdges())},
                    {"landmarks", marks},
                    {"roadmap", RoadmapJson(roadmap)}};
  return doc.dump(indent);
}

std::string ToGeoJson(const map::UnionMap& map, const map::LandmarkMap& landmarks,
                      const map::Roadmap& roadmap) {
  json features = json::array();
  const auto& robots = map.PolygonRobots();
  std::vector<std::vector<geometry::Vec2>> full;
  for (std::size_t i = 0; i < map.Labelled().size(); ++i) {
    const auto& p = map.Labelled()[i];
    json rings = json::array({ClosedRing(p.outer.vertices)});
    for (const auto& h : p.holes) rings.push_back(ClosedRing(h.vertices));
    features.push_back(Feature({{"type", "Polygon"}, {"coordinates", rings}},
                               {{"kind", "explored"}, {"robot_id", robots[i]}}));
    FullChains(p.outer, full);
    for (const auto& h : p.holes) FullChains(h, full);
  }
  for (const auto& chain : full) features.push_back(Feature(LineString(chain), {{"kind", "full_edge"}}));
  for (const auto& e : map.FreeEdges())
    features.push_back(Feature(LineString(e.chain), {{"kind", "free_edge"}, {"id", e.id},
                                                     {"length_m", e.length_m},
                                                     {"robot_id", e.robot_id}}));
  for (const auto& l : landmarks.Landmarks())
    features.push_back(Feature({{"type", "Point"}, {"coordinates", Xy(l.position)}},
                               {{"kind", "landmark"}, {"id", l.id}, {"class", l.class_name},
                                {"probability", l.probability}}));
  for (const auto& m : roadmap.Milestones())
    features.push_back(Feature({{"type", "Point"}, {"coordinates", Xy(m.pose.Translation())}},
                               {{"kind", "milestone"}, {"id", m.id}, {"robot_id", m.robot_id},
                                {"theta", m.pose.theta}}));
  for (const auto& l : roadmap.Links())
    features.push_back(Feature(LineString(l.path), {{"kind", "roadmap"}, {"from", l.from},
                                                    {"to", l.to}, {"length_m", l.length_m}}));
  return json({{"type", "FeatureCollection"}, {"features", features}}).dump();
}

}  // namespace fleetmap::map_io
