#include "shared/exploration/exploration_json.hpp"

namespace fleetmap::exploration {

namespace {

using nlohmann::json;

json Point(const geometry::Vec2& p) { return json::array({p.x(), p.y()}); }
json PoseJson(const geometry::Pose2& p) { return json::array({p.x, p.y, p.theta}); }

json Points(const std::vector<geometry::Vec2>& pts) {
  json out = json::array();
  for (const geometry::Vec2& p : pts) out.push_back(Point(p));
  return out;
}

json RingJson(const geometry::LabelledRing& ring) {
  json labels = json::array();
  for (const geometry::EdgeKind k : ring.kinds) labels.push_back(geometry::ToString(k));
  return {{"vertices", Points(ring.vertices)}, {"labels", labels}};
}

json FreeEdgesJson(const std::vector<FreeEdgeReport>& report) {
  json out = json::array();
  for (const FreeEdgeReport& e : report)
    out.push_back({{"id", e.id},
                   {"length_m", e.length_m},
                   {"midpoint", Point(e.midpoint)},
                   {"reason", ToString(e.verdict)},
                   {"candidates", e.candidates}});
  return out;
}

json Trajectory(const std::vector<geometry::Pose2>& poses) {
  json out = json::array();
  for (const geometry::Pose2& p : poses) out.push_back(PoseJson(p));
  return out;
}

}  // namespace

json MetricsToJson(const RunMetrics& m) {
  json robots = json::array();
  for (const RobotMetrics& r : m.robots)
    robots.push_back({{"id", r.id},
                      {"distance_m", r.distance_m},
                      {"sensing_operations", r.sensing_operations},
                      {"explored_area_m2", r.explored_area_m2}});
  json curve = json::array();
  for (const CoveragePoint& p : m.coverage_curve)
    curve.push_back({{"distance_m", p.distance_m},
                     {"sensing_operations", p.sensing_operations},
                     {"coverage", p.coverage}});
  return {{"outcome", m.outcome},
          {"reason", m.reason},
          {"coverage", m.coverage},
          {"distance_m", m.distance_m},
          {"distance_to_90_m", m.distance_to_90_m},
          {"distance_to_99_m", m.distance_to_99_m},
          {"sensing_operations", m.sensing_operations},
          {"steps", m.steps},
          {"rotation_rad", m.rotation_rad},
          {"map_iou", m.map_iou},
          {"wall_error_m", m.wall_error_m},
          {"localization_error_m", m.localization_error_m},
          {"decision_ms", {{"median", m.decision_ms.median}, {"p99", m.decision_ms.p99}}},
          {"overlap", m.overlap},
          {"robots", robots},
          {"reachable_area_m2", m.reachable_area_m2},
          {"explored_area_m2", m.explored_area_m2},
          {"safe_region_violations", m.safe_region_violations},
          {"wall_crossings", m.wall_crossings},
          {"glimpses", m.glimpses},
          {"turn_arounds", m.turn_arounds},
          {"glimpse_distance_m", m.glimpse_distance_m},
          {"scan_matches",
           {{"attempted", m.matches_attempted},
            {"accepted", m.matches_accepted},
            {"corrections_improved", m.match_audit.improved},
            {"corrections_worsened", m.match_audit.worsened},
            {"worst_position_increase_m", m.match_audit.worst_position_increase_m},
            {"worst_heading_increase_rad", m.match_audit.worst_heading_increase_rad}}},
          {"coverage_curve", curve},
          {"free_edges", FreeEdgesJson(m.free_edges)}};
}

json MapToJson(const ExplorationMap& map) {
  json polygons = json::array();
  const auto& robots = map.union_map().PolygonRobots();
  const auto& labelled = map.union_map().Labelled();
  for (std::size_t i = 0; i < labelled.size(); ++i) {
    json holes = json::array();
    for (const geometry::LabelledRing& h : labelled[i].holes) holes.push_back(RingJson(h));
    json polygon = {{"outer", RingJson(labelled[i].outer)}, {"holes", holes}};
    if (i < robots.size()) polygon["robot_id"] = robots[i];
    polygons.push_back(polygon);
  }
  json landmarks = json::array();
  for (const messages::MapLandmark& l : map.landmarks())
    landmarks.push_back({{"id", l.landmark_id},
                         {"class", l.class_name},
                         {"probability", l.probability},
                         {"position", Point(l.position)}});
  json edges = json::array();
  for (const RoadmapPath& e : map.roadmap())
    edges.push_back({{"from", e.from}, {"to", e.to}, {"length_m", e.length_m},
                     {"path", Points(e.path)}});
  return {{"explored_area_m2", map.union_map().ExploredArea()},
          {"polygons", polygons},
          {"landmarks", landmarks},
          {"roadmap", {{"milestones", Trajectory(map.milestones())}, {"edges", edges}}}};
}

json MapToJson(const ExplorationRun& run) {
  json out = MapToJson(run.map());
  out["world"] = run.world().name;
  out["trajectory"] = {{"true", Trajectory(run.true_trajectory())},
                       {"estimated", Trajectory(run.estimated_trajectory())}};
  return out;
}

}  // namespace fleetmap::exploration
