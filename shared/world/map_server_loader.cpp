// ROS map_server maps (http://wiki.ros.org/map_server, "YAML format"): `image` (relative to
// the YAML), `resolution` (m/pixel), `origin` [x, y, yaw] (pose of the lower-left pixel),
// `negate`, `occupied_thresh`, `free_thresh`. A pixel of value v (maxval m) has occupancy
// p = (m - v) / m, or v / m with negate; p > occupied_thresh is occupied, p < free_thresh is
// free, and in between is unknown, which counts as occupied by default (a robot must not plan
// through it). Image row 0 is the top (largest y).
//
// Occupied pixels become polygons: their outlines are traced exactly (raster_contours.hpp),
// simplified by WorldLoadOptions::map_simplify_tolerance_px and assembled by Clipper. (A
// Clipper union of per-row rectangles took 10 s on Willow's 18,786 runs; tracing takes ms.)
#include <cmath>
#include <filesystem>

#include "shared/common/errors.hpp"
#include "shared/geometry/polygon_ops.hpp"
#include "shared/world/load_world.hpp"
#include "shared/world/loader_util.hpp"
#include "shared/world/pgm_image.hpp"
#include "shared/world/raster_contours.hpp"
#include "shared/world/yaml_util.hpp"

namespace fleetmap::world {

namespace {

using detail::YamlReader;

struct MapHeader {
  std::string image_path;
  double resolution = 0.05;
  geometry::Pose2 origin;
  bool negate = false;
  double occupied_thresh = 0.65;
  double free_thresh = 0.196;
};

MapHeader ReadHeader(const YamlReader& r, const std::string& path, const YAML::Node& root) {
  r.ExpectMap(root, "");
  r.ExpectOnlyKeys(
      root, "",
      {"image", "resolution", "origin", "negate", "occupied_thresh", "free_thresh", "mode"});
  MapHeader h;
  const YAML::Node image = r.Required(root, "", "image");
  h.image_path = detail::ResolveBeside(path, r.String(image, "image"));
  h.resolution = r.PositiveDouble(r.Required(root, "", "resolution"), "resolution");
  h.origin = r.Pose(r.Required(root, "", "origin"), "origin");
  if (root["negate"]) {
    const double negate = r.Double(root["negate"], "negate");
    if (negate != 0.0 && negate != 1.0) r.Fail(root["negate"], "negate", "expected 0 or 1");
    h.negate = negate == 1.0;
  }
  if (root["occupied_thresh"])
    h.occupied_thresh = r.Double(root["occupied_thresh"], "occupied_thresh");
  if (root["free_thresh"]) h.free_thresh = r.Double(root["free_thresh"], "free_thresh");
  if (!(0.0 <= h.free_thresh && h.free_thresh <= h.occupied_thresh && h.occupied_thresh <= 1.0))
    r.Fail(root, "occupied_thresh", "need 0 <= free_thresh <= occupied_thresh <= 1");
  std::error_code ec;
  if (!std::filesystem::is_regular_file(h.image_path, ec))
    r.Fail(image, "image", "image file '" + h.image_path + "' not found");
  return h;
}

// Which pixels are obstacles, row-major with row 0 at the top.
std::vector<bool> OccupiedMask(const detail::GrayImage& image, const MapHeader& h,
                               bool unknown_is_occupied) {
  std::vector<bool> mask(image.pixels.size());
  const double m = image.max_value;
  for (std::size_t i = 0; i < mask.size(); ++i) {
    const double v = image.pixels[i];
    const double p = h.negate ? v / m : (m - v) / m;
    mask[i] = p > h.occupied_thresh || (unknown_is_occupied && !(p < h.free_thresh));
  }
  return mask;
}

// Obstacle polygons in the map frame (origin at the image's lower-left corner): the traced
// pixel outlines, each ring simplified unless that would make it non-simple, then assembled
// into polygons with holes by winding.
geometry::MultiPolygon MaskPolygons(const std::vector<bool>& mask, int width, int height,
                                    double resolution, double tolerance_m) {
  std::vector<geometry::Ring> rings = detail::TraceContours(mask, width, height, resolution);
  if (tolerance_m > 0.0) {
    for (geometry::Ring& ring : rings) {
      geometry::Ring simple = geometry::SimplifyRing(ring, tolerance_m);
      if (simple.size() >= 3 && simple.size() < ring.size() && geometry::IsSimple(simple))
        ring.swap(simple);
    }
  }
  return geometry::FromOrientedRings(rings);
}

}  // namespace

World LoadMapServerWorld(const std::string& path, const WorldLoadOptions& options) {
  const YamlReader r(path);
  const MapHeader h = ReadHeader(r, path, r.Load());
  const detail::GrayImage image = detail::ReadPgm(h.image_path);
  const std::vector<bool> mask = OccupiedMask(image, h, options.map_unknown_is_occupied);
  geometry::MultiPolygon local = MaskPolygons(mask, image.width, image.height, h.resolution,
                                              options.map_simplify_tolerance_px * h.resolution);
  World world;
  world.name = detail::FileStem(path);
  for (geometry::Polygon& polygon : local) {
    polygon.outer = geometry::Transform(polygon.outer, h.origin);
    for (geometry::Ring& hole : polygon.holes) hole = geometry::Transform(hole, h.origin);
    world.obstacles.push_back(std::move(polygon));
  }
  const double w = image.width * h.resolution, hgt = image.height * h.resolution;
  for (const geometry::Vec2& corner :
       {geometry::Vec2(0, 0), geometry::Vec2(w, 0), geometry::Vec2(w, hgt), geometry::Vec2(0, hgt)})
    world.bounds.Expand(h.origin.Transform(corner));
  return world;
}

}  // namespace fleetmap::world
