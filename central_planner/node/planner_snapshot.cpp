#include "central_planner/node/planner_snapshot.hpp"

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "central_planner/node/durable_file.hpp"
#include "shared/common/errors.hpp"

namespace fleetmap::planner {
namespace {

using nlohmann::json;
constexpr const char* kFormat = "fleetmap-planner-snapshot";
constexpr int kVersion = 2;  // 2: attempts carry their edge's length_m

json Point(const geometry::Vec2& p) {
  return {p.x(), p.y()};
}
geometry::Vec2 Point(const json& j) {
  return {j.at(0).get<double>(), j.at(1).get<double>()};
}
json PoseJson(const geometry::Pose2& p) {
  return {p.x, p.y, p.theta};
}
geometry::Pose2 Pose(const json& j) {
  return {j.at(0).get<double>(), j.at(1).get<double>(), j.at(2).get<double>()};
}

json Points(const std::vector<geometry::Vec2>& points) {
  json out = json::array();
  for (const geometry::Vec2& p : points) out.push_back(Point(p));
  return out;
}
std::vector<geometry::Vec2> Points(const json& j) {
  std::vector<geometry::Vec2> out;
  for (const json& p : j) out.push_back(Point(p));
  return out;
}

template <typename Enum>
Enum EnumFrom(const json& j, Enum last, const char* what) {
  const int v = j.get<int>();
  if (v < 0 || v > static_cast<int>(last))
    throw std::invalid_argument(std::string(what) + " " + std::to_string(v) + " out of range");
  return static_cast<Enum>(v);
}

json RingJson(const geometry::LabelledRing& r) {
  json kinds = json::array();
  for (geometry::EdgeKind k : r.kinds) kinds.push_back(static_cast<int>(k));
  return {{"vertices", Points(r.vertices)}, {"kinds", kinds}};
}
geometry::LabelledRing Ring(const json& j) {
  geometry::LabelledRing out;
  out.vertices = Points(j.at("vertices"));
  for (const json& k : j.at("kinds"))
    out.kinds.push_back(EnumFrom(k, geometry::EdgeKind::kFree, "edge kind"));
  return out;
}
json PolygonJson(const geometry::LabelledPolygon& p) {
  json holes = json::array();
  for (const auto& h : p.holes) holes.push_back(RingJson(h));
  return {{"outer", RingJson(p.outer)}, {"holes", holes}};
}
geometry::LabelledPolygon Polygon(const json& j) {
  geometry::LabelledPolygon out{Ring(j.at("outer")), {}};
  for (const json& h : j.at("holes")) out.holes.push_back(Ring(h));
  return out;
}

json EdgesJson(const std::vector<map::FreeEdge>& edges) {
  json out = json::array();
  for (const map::FreeEdge& e : edges)
    out.push_back({{"id", e.id},
                   {"chain", Points(e.chain)},
                   {"length_m", e.length_m},
                   {"robot_id", e.robot_id}});
  return out;
}
std::vector<map::FreeEdge> Edges(const json& j) {
  std::vector<map::FreeEdge> out;
  for (const json& e : j)
    out.push_back({e.at("id").get<std::uint64_t>(), Points(e.at("chain")),
                   e.at("length_m").get<double>(), e.at("robot_id").get<std::uint32_t>()});
  return out;
}

json UnionJson(const map::UnionMapState& s) {
  json polygons = json::array();
  for (const auto& p : s.polygons) polygons.push_back(PolygonJson(p));
  return {{"polygons", polygons},
          {"edge_robots", s.edge_robots},
          {"free_edges", EdgesJson(s.free_edges)},
          {"short_free_edges", EdgesJson(s.short_free_edges)},
          {"next_id", s.next_id},
          {"regions", s.regions}};
}
map::UnionMapState Union(const json& j) {
  map::UnionMapState s;
  for (const json& p : j.at("polygons")) s.polygons.push_back(Polygon(p));
  s.edge_robots = j.at("edge_robots").get<std::vector<std::vector<std::vector<std::uint32_t>>>>();
  s.free_edges = Edges(j.at("free_edges"));
  s.short_free_edges = Edges(j.at("short_free_edges"));
  s.next_id = j.at("next_id").get<std::uint64_t>();
  s.regions = j.at("regions").get<std::size_t>();
  return s;
}

json MapJson(const exploration::ExplorationMapState& s) {
  json landmarks = json::array();
  for (const messages::MapLandmark& l : s.landmarks)
    landmarks.push_back({{"id", l.landmark_id},
                         {"class", l.class_name},
                         {"probability", l.probability},
                         {"position", Point(l.position)}});
  json milestones = json::array();
  for (const geometry::Pose2& m : s.milestones) milestones.push_back(PoseJson(m));
  json roadmap = json::array();
  for (const exploration::RoadmapPath& e : s.roadmap)
    roadmap.push_back(
        {{"from", e.from}, {"to", e.to}, {"length_m", e.length_m}, {"path", Points(e.path)}});
  return {{"union", UnionJson(s.union_map)},
          {"landmarks", landmarks},
          {"landmark_counts", s.landmark_counts},
          {"milestones", milestones},
          {"roadmap", roadmap}};
}
exploration::ExplorationMapState Map(const json& j) {
  exploration::ExplorationMapState s;
  s.union_map = Union(j.at("union"));
  for (const json& l : j.at("landmarks"))
    s.landmarks.push_back({l.at("id").get<std::uint32_t>(), l.at("class").get<std::string>(),
                           l.at("probability").get<double>(), Point(l.at("position"))});
  s.landmark_counts = j.at("landmark_counts").get<std::vector<std::size_t>>();
  for (const json& m : j.at("milestones")) s.milestones.push_back(Pose(m));
  for (const json& e : j.at("roadmap"))
    s.roadmap.push_back({e.at("from").get<std::uint32_t>(), e.at("to").get<std::uint32_t>(),
                         e.at("length_m").get<double>(), Points(e.at("path"))});
  return s;
}

json UnexploredJson(const exploration::UnexploredEdgesState& s) {
  json attempts = json::array();
  for (const exploration::EdgeAttempts& a : s.attempts)
    attempts.push_back({{"midpoint", Point(a.edge.midpoint)},
                        {"length_m", a.edge.length_m},
                        {"count", a.count}});
  return {{"attempts", attempts},
          {"unobservable", Points(s.unobservable)},
          {"unexplored", EdgesJson(s.unexplored)}};
}
exploration::UnexploredEdgesState Unexplored(const json& j) {
  exploration::UnexploredEdgesState s;
  for (const json& a : j.at("attempts"))
    s.attempts.push_back({{Point(a.at("midpoint")), a.at("length_m").get<double>()},
                          a.at("count").get<std::size_t>()});
  s.unobservable = Points(j.at("unobservable"));
  s.unexplored = Edges(j.at("unexplored"));
  return s;
}

json RobotJson(const FleetRobot& r) {
  return {{"id", r.id},
          {"pose", PoseJson(r.pose)},
          {"gamma", r.gamma},
          {"last_sequence", r.last_sequence},
          {"has_region", r.has_region},
          {"has_state", r.has_state},
          {"last_region", PolygonJson(r.last_region)},
          {"milestone", r.milestone},
          {"has_milestone", r.has_milestone},
          {"regions", r.regions},
          {"odometry_distance_m", r.odometry_distance_m},
          {"mode", static_cast<int>(r.mode)},
          {"lost", r.lost}};
}
FleetRobot Robot(const json& j) {
  FleetRobot r;
  r.id = j.at("id").get<std::uint32_t>();
  r.pose = Pose(j.at("pose"));
  r.gamma = j.at("gamma").get<double>();
  r.last_sequence = j.at("last_sequence").get<std::uint64_t>();
  r.has_region = j.at("has_region").get<bool>();
  r.has_state = j.at("has_state").get<bool>();
  r.last_region = Polygon(j.at("last_region"));
  r.milestone = j.at("milestone").get<std::uint32_t>();
  r.has_milestone = j.at("has_milestone").get<bool>();
  r.regions = j.at("regions").get<std::size_t>();
  r.odometry_distance_m = j.at("odometry_distance_m").get<double>();
  r.mode = EnumFrom(j.at("mode"), messages::RobotMode::kDone, "robot mode");
  r.lost = j.at("lost").get<bool>();
  return r;
}

json GoalJson(const messages::GoalAssignment& g) {
  return {{"robot_id", g.robot_id},         {"goal_id", g.goal_id},
          {"goal", PoseJson(g.goal)},       {"path", Points(g.path)},
          {"free_edge_id", g.free_edge_id}, {"kind", static_cast<int>(g.kind)}};
}
messages::GoalAssignment Goal(const json& j) {
  messages::GoalAssignment g;
  g.robot_id = j.at("robot_id").get<std::uint32_t>();
  g.goal_id = j.at("goal_id").get<std::uint64_t>();
  g.goal = Pose(j.at("goal"));
  g.path = Points(j.at("path"));
  g.free_edge_id = j.at("free_edge_id").get<std::uint64_t>();
  g.kind = EnumFrom(j.at("kind"), messages::GoalKind::kStop, "goal kind");
  return g;
}

json MoveJson(const std::optional<PlannerMove>& m) {
  if (!m) return nullptr;
  return {{"robot_id", m->robot_id},
          {"goal_id", m->goal_id},
          {"sequence_at_assignment", m->sequence_at_assignment},
          {"path", Points(m->path)},
          {"arrived", m->arrived},
          {"region_seen", m->region_seen},
          {"assignment", GoalJson(m->assignment)}};
}
std::optional<PlannerMove> Move(const json& j) {
  if (j.is_null()) return std::nullopt;
  return PlannerMove{j.at("robot_id").get<std::uint32_t>(),
                     j.at("goal_id").get<std::uint64_t>(),
                     j.at("sequence_at_assignment").get<std::uint64_t>(),
                     Points(j.at("path")),
                     j.at("arrived").get<bool>(),
                     j.at("region_seen").get<bool>(),
                     Goal(j.at("assignment"))};
}

json DecisionJson(const DecisionRecord& d) {
  return {{"robot_id", d.robot_id},       {"goal_id", d.goal_id},
          {"regions", d.regions},         {"free_edges", d.free_edges},
          {"decision_ms", d.decision_ms}, {"own_region", d.own_region},
          {"selection", d.selection}};
}
DecisionRecord Decision(const json& j) {
  DecisionRecord d;
  d.robot_id = j.at("robot_id").get<std::uint32_t>();
  d.goal_id = j.at("goal_id").get<std::uint64_t>();
  d.regions = j.at("regions").get<std::size_t>();
  d.free_edges = j.at("free_edges").get<std::size_t>();
  d.decision_ms = j.at("decision_ms").get<double>();
  d.own_region = j.at("own_region").get<bool>();
  d.selection = j.at("selection").get<std::string>();
  return d;
}

json RegionJson(const IntegratedRegion& r) {
  return {{"robot_id", r.robot_id},
          {"sequence", r.sequence},
          {"pose", PoseJson(r.pose)},
          {"polygon", PolygonJson(r.polygon)},
          {"fleet_distance_m", r.fleet_distance_m}};
}
IntegratedRegion Region(const json& j) {
  return {j.at("robot_id").get<std::uint32_t>(), j.at("sequence").get<std::uint64_t>(),
          Pose(j.at("pose")), Polygon(j.at("polygon")), j.at("fleet_distance_m").get<double>()};
}

json StateJson(const PlannerServiceState& s) {
  json robots = json::array(), decisions = json::array(), regions = json::array(),
       sources = json::array();
  for (const FleetRobot& r : s.robots) robots.push_back(RobotJson(r));
  for (const DecisionRecord& d : s.decisions) decisions.push_back(DecisionJson(d));
  for (const IntegratedRegion& r : s.regions) regions.push_back(RegionJson(r));
  for (const SourceSequence& q : s.sources)
    sources.push_back({{"robot_id", q.robot_id}, {"source", q.source}, {"sequence", q.sequence}});
  return {{"map", MapJson(s.map)},
          {"unexplored", UnexploredJson(s.unexplored)},
          {"robots", robots},
          {"move", MoveJson(s.move)},
          {"last_mover", s.last_mover},
          {"next_goal_id", s.next_goal_id},
          {"regions_integrated", s.regions_integrated},
          {"map_version", s.map_version},
          {"safe_region_violations", s.safe_region_violations},
          {"robots_lost", s.robots_lost},
          {"robots_returned", s.robots_returned},
          {"decisions", decisions},
          {"regions", regions},
          {"sources", sources},
          {"outcome", static_cast<int>(s.outcome)},
          {"reason", s.reason}};
}
PlannerServiceState State(const json& j) {
  PlannerServiceState s;
  s.map = Map(j.at("map"));
  s.unexplored = Unexplored(j.at("unexplored"));
  for (const json& r : j.at("robots")) s.robots.push_back(Robot(r));
  s.move = Move(j.at("move"));
  s.last_mover = j.at("last_mover").get<std::uint32_t>();
  s.next_goal_id = j.at("next_goal_id").get<std::uint64_t>();
  s.regions_integrated = j.at("regions_integrated").get<std::size_t>();
  s.map_version = j.at("map_version").get<std::uint64_t>();
  s.safe_region_violations = j.at("safe_region_violations").get<std::size_t>();
  s.robots_lost = j.at("robots_lost").get<std::size_t>();
  s.robots_returned = j.at("robots_returned").get<std::size_t>();
  for (const json& d : j.at("decisions")) s.decisions.push_back(Decision(d));
  for (const json& r : j.at("regions")) s.regions.push_back(Region(r));
  for (const json& q : j.at("sources"))
    s.sources.push_back({q.at("robot_id").get<std::uint32_t>(), q.at("source").get<std::uint64_t>(),
                         q.at("sequence").get<std::uint64_t>()});
  s.outcome = EnumFrom(j.at("outcome"), exploration::Outcome::kNok, "outcome");
  s.reason = j.at("reason").get<std::string>();
  return s;
}

}  // namespace

void WriteSnapshot(const std::string& path, const Snapshot& snapshot) {
  const std::string text = json{{"format", kFormat},
                                {"version", kVersion},
                                {"generation", snapshot.generation},
                                {"state", StateJson(snapshot.state)}}
                               .dump();
  ReplaceFile(path, text.data(), text.size(), "planner snapshot");
}

std::optional<Snapshot> ReadSnapshot(const std::string& path) {
  if (!std::filesystem::exists(path)) return std::nullopt;
  std::ifstream in(path);
  if (!in) throw InputError(path, "cannot read the planner snapshot: " + ErrnoText());
  try {
    const json j = json::parse(in);
    if (j.at("format").get<std::string>() != kFormat)
      throw InputError(path, "not a fleetmap planner snapshot (format '" +
                                 j.at("format").get<std::string>() + "')");
    if (j.at("version").get<int>() != kVersion)
      throw InputError(path, "planner snapshot version " +
                                 std::to_string(j.at("version").get<int>()) + ", expected " +
                                 std::to_string(kVersion));
    return Snapshot{j.at("generation").get<std::uint64_t>(), State(j.at("state"))};
  } catch (const json::exception& e) {
    throw InputError(path, std::string("corrupt planner snapshot: ") + e.what());
  } catch (const std::invalid_argument& e) {
    throw InputError(path, std::string("corrupt planner snapshot: ") + e.what());
  }
}

}  // namespace fleetmap::planner
