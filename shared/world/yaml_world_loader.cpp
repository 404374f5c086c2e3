// Native fleetmap world files (YAML). Keys, all optional except that the world must end up
// with obstacles or bounds:
//   name: two_rooms
//   base: kth/50041193.world          # another world file (any format), loaded first
//   bounds: [xmin, ymin, xmax, ymax]
//   walls: [{from: [x, y], to: [x, y], thickness: 0.1}, ...]
//   obstacles: [[[x, y], [x, y], [x, y], ...], ...]
//   landmarks: [{id: 1, class: poster, pose: [x, y, theta], size: 0.6, features: [...]}, ...]
//   starts: [[x, y, theta], ...]
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>

#include "shared/common/errors.hpp"
#include "shared/world/load_world.hpp"
#include "shared/world/loader_util.hpp"
#include "shared/world/yaml_util.hpp"

namespace fleetmap::world {

namespace {

using detail::YamlReader;

void ReadBounds(const YamlReader& r, const YAML::Node& node, World& world) {
  const std::vector<double> v = r.Doubles(node, "bounds", 4);
  if (!(v[0] < v[2]) || !(v[1] < v[3]))
    r.Fail(node, "bounds", "expected [xmin, ymin, xmax, ymax] with xmin < xmax, ymin < ymax");
  world.bounds = geometry::Box2{{v[0], v[1]}, {v[2], v[3]}};
}

void ReadWalls(const YamlReader& r, const YAML::Node& node, World& world) {
  r.ExpectSequence(node, "walls");
  for (std::size_t i = 0; i < node.size(); ++i) {
    const std::string key = YamlReader::Index("walls", i);
    const YAML::Node wall = node[i];
    r.ExpectMap(wall, key);
    r.ExpectOnlyKeys(wall, key, {"from", "to", "thickness"});
    const geometry::Vec2 a = r.Point(r.Required(wall, key, "from"), key + ".from");
    const geometry::Vec2 b = r.Point(r.Required(wall, key, "to"), key + ".to");
    const double thickness =
        r.PositiveDouble(r.Required(wall, key, "thickness"), key + ".thickness");
    if ((b - a).norm() <= 0.0) r.Fail(wall, key, "'from' and 'to' are the same point");
    world.obstacles.push_back(detail::WallRectangle(a, b, thickness));
  }
}

void ReadObstacles(const YamlReader& r, const YAML::Node& node, World& world) {
  r.ExpectSequence(node, "obstacles");
  for (std::size_t i = 0; i < node.size(); ++i) {
    const std::string key = YamlReader::Index("obstacles", i);
    r.ExpectSequence(node[i], key);
    geometry::Ring ring;
    for (std::size_t j = 0; j < node[i].size(); ++j)
      ring.push_back(r.Point(node[i][j], YamlReader::Index(key, j)));
    if (ring.size() < 3) r.Fail(node[i], key, "a polygon needs at least 3 points");
    if (!geometry::IsSimple(ring)) r.Fail(node[i], key, "polygon is not simple (or has no area)");
    if (!geometry::IsCounterClockwise(ring)) std::reverse(ring.begin(), ring.end());
    world.obstacles.push_back(geometry::Polygon{ring, {}});
  }
}

void ReadLandmarks(const YamlReader& r, const YAML::Node& node, World& world) {
  r.ExpectSequence(node, "landmarks");
  std::set<std::uint32_t> ids;
  for (const WorldLandmark& l : world.landmarks) ids.insert(l.id);
  for (std::size_t i = 0; i < node.size(); ++i) {
    const std::string key = YamlReader::Index("landmarks", i);
    const YAML::Node item = node[i];
    r.ExpectMap(item, key);
    r.ExpectOnlyKeys(item, key, {"id", "class", "pose", "size", "features"});
    WorldLandmark landmark;
    const YAML::Node id = r.Required(item, key, "id");
    const double id_value = r.Double(id, key + ".id");
    if (id_value < 0 || id_value > 4294967295.0 || std::floor(id_value) != id_value)
      r.Fail(id, key + ".id", "expected a non-negative integer");
    landmark.id = static_cast<std::uint32_t>(id_value);
    if (!ids.insert(landmark.id).second) r.Fail(id, key + ".id", "duplicate landmark id");
    landmark.class_name = r.String(r.Required(item, key, "class"), key + ".class");
    landmark.pose = r.Pose(r.Required(item, key, "pose"), key + ".pose");
    if (item["size"]) landmark.size_m = r.PositiveDouble(item["size"], key + ".size");
    if (item["features"]) landmark.features = r.Doubles(item["features"], key + ".features");
    world.landmarks.push_back(std::move(landmark));
  }
}

void ReadStarts(const YamlReader& r, const YAML::Node& node, World& world) {
  r.ExpectSequence(node, "starts");
  for (std::size_t i = 0; i < node.size(); ++i)
    world.start_poses.push_back(r.Pose(node[i], YamlReader::Index("starts", i)));
}

// Loads `base:` (relative to this file) with the dispatcher, so any format may be a base.
World LoadBase(const YamlReader& r, const std::string& path, const YAML::Node& node,
               const WorldLoadOptions& options, int depth) {
  const std::string base = detail::ResolveBeside(path, r.String(node, "base"));
  if (depth + 1 > options.max_base_depth)
    r.Fail(node, "base", "too many nested 'base:' files (a cycle?)");
  std::error_code ec;
  if (!std::filesystem::is_regular_file(base, ec))
    r.Fail(node, "base", "file '" + base + "' not found");
  if (detail::LowerExtension(base) == ".yaml" || detail::LowerExtension(base) == ".yml") {
    const YAML::Node probe = YamlReader(base).Load();
    if (!(probe.IsMap() && probe["image"])) return LoadNativeYamlWorld(base, options, depth + 1);
  }
  return LoadWorld(base, options);
}

}  // namespace

World LoadNativeYamlWorld(const std::string& path, const WorldLoadOptions& options, int depth) {
  const YamlReader r(path);
  const YAML::Node root = r.Load();
  r.ExpectMap(root, "");
  r.ExpectOnlyKeys(root, "",
                   {"name", "base", "bounds", "walls", "obstacles", "landmarks", "starts"});
  World world;
  if (root["base"]) world = LoadBase(r, path, root["base"], options, depth);
  world.name = root["name"] ? r.String(root["name"], "name") : detail::FileStem(path);
  if (root["walls"]) ReadWalls(r, root["walls"], world);
  if (root["obstacles"]) ReadObstacles(r, root["obstacles"], world);
  if (root["landmarks"]) ReadLandmarks(r, root["landmarks"], world);
  if (root["starts"]) ReadStarts(r, root["starts"], world);
  if (root["bounds"]) {
    ReadBounds(r, root["bounds"], world);
  } else {
    world.bounds.Expand(detail::ObstacleBounds(world));  // a base's bounds grow, never shrink
  }
  if (world.bounds.IsEmpty()) r.Fail(root, "", "world has neither obstacles nor bounds");
  return world;
}

}  // namespace fleetmap::world
