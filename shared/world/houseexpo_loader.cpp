// HouseExpo layouts (Li, Ho, Li, Liu, Meng, "HouseExpo: A Large-scale 2D Indoor Layout
// Dataset for Learning-based Algorithms on Mobile Robots", 2019): a JSON object whose `verts`
// is the outline of the free space in metres ([[x, y], ...]). The world is one obstacle, the
// outline's bounding box grown by a margin, with the outline cut out as its hole; the bounds
// are the grown box, so the free space is exactly the outline's interior.
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

#include "shared/common/errors.hpp"
#include "shared/geometry/polygon_ops.hpp"
#include "shared/world/load_world.hpp"
#include "shared/world/loader_util.hpp"

namespace fleetmap::world {

namespace {

using nlohmann::json;

geometry::Ring ReadOutline(const std::string& path, const json& root) {
  if (!root.is_object()) throw InputError(path, "top level", "expected a JSON object");
  if (!root.contains("verts")) throw InputError(path, "key 'verts'", "missing");
  const json& verts = root.at("verts");
  if (!verts.is_array()) throw InputError(path, "key 'verts'", "expected an array");
  geometry::Ring ring;
  for (std::size_t i = 0; i < verts.size(); ++i) {
    const json& v = verts[i];
    const std::string key = "key 'verts[" + std::to_string(i) + "]'";
    if (!v.is_array() || v.size() != 2 || !v[0].is_number() || !v[1].is_number())
      throw InputError(path, key, "expected [x, y] with two numbers");
    const double x = v[0].get<double>();
    const double y = v[1].get<double>();
    if (!std::isfinite(x) || !std::isfinite(y)) throw InputError(path, key, "not finite");
    ring.emplace_back(x, y);
  }
  if (ring.size() < 3) throw InputError(path, "key 'verts'", "fewer than 3 vertices");
  if (!(std::abs(geometry::SignedArea(ring)) > 0.0))
    throw InputError(path, "key 'verts'", "outline has no area");
  return ring;
}

}  // namespace

World LoadHouseExpoWorld(const std::string& path, const WorldLoadOptions& options) {
  detail::RequireReadableFile(path);
  std::ifstream in(path);
  json root;
  try {
    root = json::parse(in);
  } catch (const json::parse_error& e) {
    throw InputError(path, "byte " + std::to_string(e.byte),
                     std::string("JSON error: ") + e.what());
  }
  const geometry::Ring outline = ReadOutline(path, root);
  if (!(options.houseexpo_margin_m > 0.0))
    throw std::invalid_argument("WorldLoadOptions::houseexpo_margin_m must be positive");
  geometry::Box2 box = geometry::BoundingBox(outline);
  const geometry::Vec2 margin(options.houseexpo_margin_m, options.houseexpo_margin_m);
  box = geometry::Box2{box.min - margin, box.max + margin};
  const geometry::Polygon solid{
      {box.min, {box.max.x(), box.min.y()}, box.max, {box.min.x(), box.max.y()}}, {}};
  World world;
  world.name = detail::FileStem(path);
  // Clipper cleans outlines that touch themselves; the hole is whatever the outline encloses.
  world.obstacles = geometry::Difference({solid}, {geometry::Polygon{outline, {}}});
  world.bounds = box;
  return world;
}

}  // namespace fleetmap::world
